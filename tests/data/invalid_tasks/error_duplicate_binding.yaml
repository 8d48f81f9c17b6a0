# expect: duplicate-binding 10:41 cup already plays obj1
# fault: one object bound to two roles
name: twice_bound
scene:
  objects:
    cup: {shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, mass: 0.15, capabilities: [graspable]}
    bucket: {shape: cylinder, size: [0.10, 0.05], pose: {pos: [0.55, 0.12]}, mass: 0.8, capabilities: [support]}
steps:
  - action: put_on
    bind: {tool: hand, obj1: cup, obj2: cup, place: table}
