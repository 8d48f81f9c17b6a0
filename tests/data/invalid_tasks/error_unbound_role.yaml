# expect: unbound-role 10:5 put_on needs obj2 (support)
# fault: a role the action uses is left unbound
name: half_bound
scene:
  objects:
    cup: {shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, mass: 0.15, capabilities: [graspable]}
    bucket: {shape: cylinder, size: [0.10, 0.05], pose: {pos: [0.55, 0.12]}, mass: 0.8, capabilities: [support]}
steps:
  - action: put_on
    bind: {tool: hand, obj1: cup, place: table}
