# expect: bad-type 9:12 expected true or false, got 1
# fault: 1 is a number, not true
action: put_on
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    name: cup
    shape: cylinder
    fixed: 1
    size: [0.05, 0.08]
    pose: {pos: [0.52, -0.12]}
    capabilities: [graspable]
  obj2:  {name: bucket, shape: cylinder, size: [0.10, 0.07], pose: {pos: [0.55, 0.12]}, capabilities: [support]}
  place: {name: table, shape: table}
