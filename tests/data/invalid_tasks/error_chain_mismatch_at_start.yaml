# expect: chain-mismatch 9:5 expects block-table (obj2-place) A, but the scene leaves it T
# fault: uncover first, while the block stands in view beside the cover
name: nothing_hidden
scene:
  objects:
    cover: {shape: cover, size: [0.065, 0.06], pose: {pos: [0.50, -0.12]}, mass: 0.12, capabilities: [graspable, cover]}
    block: {shape: box, size: [0.03, 0.03, 0.03], pose: {pos: [0.55, 0.12]}, mass: 0.05, capabilities: [object]}
steps:
  - action: uncover
    bind: {tool: hand, obj1: cover, obj2: block, place: table}
    goal: [0.48, 0.0]
