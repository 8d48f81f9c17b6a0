# expect: missing-capability 10:30 box offers pushable; put_on needs its obj1 to be graspable
# fault: put_on asked to grasp a box that can only be pushed
name: heavy_box
scene:
  objects:
    box: {shape: box, size: [0.05, 0.05, 0.05], pose: {pos: [0.52, -0.10]}, mass: 0.2, capabilities: [pushable]}
    bucket: {shape: cylinder, size: [0.10, 0.05], pose: {pos: [0.55, 0.12]}, mass: 0.8, capabilities: [support]}
steps:
  - action: put_on
    bind: {tool: hand, obj1: box, obj2: bucket, place: table}
