# expect: too-wide 10:11 the kuka_lwr4 hand opens 0.1 m
# fault: a held tool 12 cm across the fingers, wider than the 10 cm stroke
action: cut
objects:
  tool:
    name: knife
    shape: box
    held: true
    capabilities: [held_tool]
    size: [0.10, 0.12, 0.10]
  obj1:  {name: cucumber, shape: box, size: [0.04, 0.16, 0.04], pose: {pos: [0.54, 0.0]}, capabilities: [cuttable]}
  place: {name: table, shape: table}
