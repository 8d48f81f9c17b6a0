# expect: bad-tag 9:11 tag !!float asks for a number, but the value is 'x'
# fault: an explicit !!float tag on a word: PyYAML's float() fails on it
action: put_on
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    name: cup
    shape: cylinder
    mass: !!float x
    size: [0.05, 0.08]
    pose: {pos: [0.52, -0.12]}
    capabilities: [graspable]
  obj2:  {name: bucket, shape: cylinder, size: [0.10, 0.07], pose: {pos: [0.55, 0.12]}, capabilities: [support]}
  place: {name: table, shape: table}
