# expect: chain-mismatch 11:5 its first column expects cup-table (obj1-place) T, but steps[0] (put_on) leaves it N
# fault: the cup is moved across the table after it was put on the bucket: it no longer stands on the table
name: off_the_bucket
scene:
  objects:
    cup: {shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, mass: 0.15, capabilities: [graspable]}
    bucket: {shape: cylinder, size: [0.10, 0.05], pose: {pos: [0.55, 0.12]}, mass: 0.8, capabilities: [support]}
steps:
  - action: put_on
    bind: {tool: hand, obj1: cup, obj2: bucket, place: table}
  - action: pick_place
    bind: {tool: hand, obj1: cup, place: table}
    goal: [0.48, 0.0]
