# expect: inside-solid dip.yaml:25:40 the spoon's tip would be 3.0 cm inside block (obj1)
# fault: dip.yaml (beside this folder) sends the spoon's tip 5 cm below the top of a solid 6 cm block
action: dip
description: The hand holds a spoon from the start; a 6 cm wooden block stands on the table beside it.
objects:
  tool:
    name: spoon
    shape: box
    size: [0.012, 0.02, 0.16]
    held: true
    grip: 0.025
    mass: 0.05
    friction: 0.3
    capabilities: [held_tool]
  obj1:
    name: block
    shape: box
    size: [0.06, 0.06, 0.06]
    pose: {pos: [0.52, 0.05]}
    mass: 0.2
    capabilities: [object]
  place: {name: table, shape: table}
