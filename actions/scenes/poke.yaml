# yaml-language-server: $schema=../../schemas/scene.schema.json
# Default scene of poke: a heavy box straight in front of the robot, pressed down from above.
action: poke
description: A 6 cm box of 400 g on the table that the closed hand presses from above.
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    name: box
    shape: box
    size: [0.06, 0.06, 0.06]
    pose: {pos: [0.55, 0.0]}
    mass: 0.4
    friction: 0.9
    rgba: [0.3, 0.7, 0.3, 1]
    capabilities: [pushable]
  place: {name: table, shape: table}
randomize:
  obj1: {x: [-0.04, 0.04], y: [-0.05, 0.05], yaw: [-30, 30], size: [0.9, 1.1]}
