# expect: bad-value 6:29 'cone' is not one of
# fault: a shape the scene builder does not know
action: put_on
objects:
  tool:  {name: hand, shape: hand}
  obj1:  {name: cup, shape: cone, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, capabilities: [graspable]}
  obj2:  {name: bucket, shape: cylinder, size: [0.10, 0.07], pose: {pos: [0.55, 0.12]}, capabilities: [support]}
  place: {name: table, shape: table}
