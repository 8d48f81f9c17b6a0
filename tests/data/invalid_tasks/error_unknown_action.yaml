# expect: unknown-action 9:13 no action 'put_onto'
# fault: a step names an action that does not exist
name: misspelt
scene:
  objects:
    cup: {shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, mass: 0.15, capabilities: [graspable]}
    bucket: {shape: cylinder, size: [0.10, 0.05], pose: {pos: [0.55, 0.12]}, mass: 0.8, capabilities: [support]}
steps:
  - action: put_onto
    bind: {tool: hand, obj1: cup, obj2: bucket, place: table}
