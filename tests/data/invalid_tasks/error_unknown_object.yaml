# expect: unknown-object 10:30 no object 'mug'; the task's objects: hand, table, cup, bucket
# fault: a binding names an object the scene does not have
name: no_mug
scene:
  objects:
    cup: {shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, mass: 0.15, capabilities: [graspable]}
    bucket: {shape: cylinder, size: [0.10, 0.05], pose: {pos: [0.55, 0.12]}, mass: 0.8, capabilities: [support]}
steps:
  - action: put_on
    bind: {tool: hand, obj1: mug, obj2: bucket, place: table}
