# expect: missing-key 6:10 required key 'pose' is missing
# fault: a cup with no pose: where does it stand?
action: put_on
objects:
  tool:  {name: hand, shape: hand}
  obj1:  {name: cup, shape: cylinder, size: [0.05, 0.08], capabilities: [graspable]}
  obj2:  {name: bucket, shape: cylinder, size: [0.10, 0.07], pose: {pos: [0.55, 0.12]}, capabilities: [support]}
  place: {name: table, shape: table}
