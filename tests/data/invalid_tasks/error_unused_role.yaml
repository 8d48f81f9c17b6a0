# expect: unused-role 10:35 pick_place leaves obj2 unused
# fault: an object bound to a role the action does not use
name: extra
scene:
  objects:
    cup: {shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, mass: 0.15, capabilities: [graspable]}
    bucket: {shape: cylinder, size: [0.10, 0.05], pose: {pos: [0.55, 0.12]}, mass: 0.8, capabilities: [support]}
steps:
  - action: pick_place
    bind: {tool: hand, obj1: cup, obj2: bucket, place: table}
    goal: [0.48, 0.0]
