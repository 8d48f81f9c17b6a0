# expect: unstable-object 6:10 ball still moves at
# fault: a ball put on the bucket half over its rim: it falls off and rolls away, and never comes to rest
action: put_on
objects:
  tool:  {name: hand, shape: hand}
  obj1:  {name: ball, shape: sphere, size: [0.05], pose: {rests_on: obj2, pos: [0.06, 0.0]},
          capabilities: [graspable]}
  obj2:  {name: bucket, shape: cylinder, size: [0.10, 0.07], pose: {pos: [0.55, 0.12]}, capabilities: [support]}
  place: {name: table, shape: table}
