# expect: bad-action 9:13 does not load
# fault: a step runs an action file that has errors of its own
name: broken_action
scene:
  objects:
    cup: {shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, mass: 0.15, capabilities: [graspable]}
    bucket: {shape: cylinder, size: [0.10, 0.05], pose: {pos: [0.55, 0.12]}, mass: 0.8, capabilities: [support]}
steps:
  - action: ../invalid/error_bad_row.yaml
    bind: {tool: hand, obj1: cup, obj2: bucket, place: table}
