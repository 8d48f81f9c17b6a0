# yaml-language-server: $schema=../../../schemas/scene.schema.json
# put_on with a 5 cm box put on a box of its own size: seen from above, the box carried over the lower one,
# and then set down on it, covers all of it; from the side it is plainly there (not absent).
action: put_on
description: A 5 cm box on the table and another 5 cm box beside it, to stack the first on.
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    name: top_box
    shape: box
    size: [0.05, 0.05, 0.05]
    pose: {pos: [0.52, -0.12]}
    mass: 0.12
    friction: 0.8
    rgba: [0.85, 0.25, 0.2, 1]
    capabilities: [graspable]
  obj2:
    name: bottom_box
    shape: box
    size: [0.05, 0.05, 0.05]
    pose: {pos: [0.55, 0.12]}
    mass: 0.5
    friction: 0.9
    rgba: [0.2, 0.45, 0.8, 1]
    capabilities: [support]
  place: {name: table, shape: table}
randomize:
  obj1: {x: [-0.02, 0.02], y: [-0.02, 0.02], yaw: [-20, 20]}
  obj2: {x: [-0.02, 0.02], y: [-0.02, 0.02]}
