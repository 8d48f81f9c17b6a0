# expect: precondition 6:10 R4 r(obj1,obj2) reads T, S1 expects N
# fault: put_on starts with the cup on the table, but this scene stands it on the bucket already
action: put_on
objects:
  tool:  {name: hand, shape: hand}
  obj1:  {name: cup, shape: cylinder, size: [0.05, 0.08], pose: {rests_on: obj2}, capabilities: [graspable]}
  obj2:  {name: bucket, shape: cylinder, size: [0.10, 0.07], pose: {pos: [0.55, 0.12]}, capabilities: [support]}
  place: {name: table, shape: table}
