# expect: bad-role 7:11 only the tool can start in the hand
# fault: obj1 cannot be held from the start; only a tool can
action: put_on
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    held: true
    name: cup
    shape: cylinder
    size: [0.05, 0.08]
    capabilities: [graspable]
  obj2:  {name: bucket, shape: cylinder, size: [0.10, 0.07], pose: {pos: [0.55, 0.12]}, capabilities: [support]}
  place: {name: table, shape: table}
