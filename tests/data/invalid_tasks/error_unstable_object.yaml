# expect: unstable-object 7:11 ball: still moves at
# fault: a ball put on the bucket half over its rim: it falls off and rolls away, and never comes to rest
name: rolling
scene:
  objects:
    bucket: {shape: cylinder, size: [0.10, 0.07], pose: {pos: [0.55, 0.12]}, capabilities: [support]}
    ball: {shape: sphere, size: [0.05], pose: {rests_on: bucket, pos: [0.06, 0.0]}, capabilities: [graspable]}
steps:
  - action: take_down
    bind: {tool: hand, obj1: ball, obj2: bucket, place: table}
    goal: [0.48, 0.0]
