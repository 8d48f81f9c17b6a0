# expect: bad-type 10:18 got the string '0.52' (a number in quotes is text
# fault: a number in quotes is a string, not a position
action: put_on
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    name: cup
    shape: cylinder
    size: [0.05, 0.08]
    pose: {pos: ['0.52', -0.12]}
    capabilities: [graspable]
  obj2:  {name: bucket, shape: cylinder, size: [0.10, 0.07], pose: {pos: [0.55, 0.12]}, capabilities: [support]}
  place: {name: table, shape: table}
