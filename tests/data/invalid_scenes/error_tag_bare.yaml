# expect: bad-tag 9:15 tag !!float asks for a number, but the value is empty
# fault: a bare !!float tag with no value after it
action: put_on
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    name: cup
    shape: cylinder
    friction: !!float
    size: [0.05, 0.08]
    pose: {pos: [0.52, -0.12]}
    capabilities: [graspable]
  obj2:  {name: bucket, shape: cylinder, size: [0.10, 0.07], pose: {pos: [0.55, 0.12]}, capabilities: [support]}
  place: {name: table, shape: table}
