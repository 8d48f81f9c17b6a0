# expect: missing-capability 6:10 needs its obj1 to be graspable
# fault: the cup is not declared graspable, which put_on's obj1 must be
action: put_on
objects:
  tool:  {name: hand, shape: hand}
  obj1:  {name: cup, shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, capabilities: [support]}
  obj2:  {name: bucket, shape: cylinder, size: [0.10, 0.07], pose: {pos: [0.55, 0.12]}, capabilities: [support]}
  place: {name: table, shape: table}
