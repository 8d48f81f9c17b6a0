# expect: inside-solid poke.yaml:23:3 the TCP between the pads would be 10.0 cm below the top of box (obj1), inside the table top
# fault: poke.yaml (beside this folder) goes 10 cm below the 6 cm box's top, through it into the table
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
