# expect: cover-too-small 6:33 cannot stand over block
# fault: a 4 cm cover cannot stand over a 3 cm block (its inside is narrower than the block's diagonal)
name: small_cover
scene:
  objects:
    cover: {shape: cover, size: [0.04, 0.06], pose: {rests_on: block}, mass: 0.12, capabilities: [graspable, cover]}
    block: {shape: box, size: [0.03, 0.03, 0.03], pose: {pos: [0.55, 0.10]}, mass: 0.05, capabilities: [object]}
steps:
  - action: uncover
    bind: {tool: hand, obj1: cover, obj2: block, place: table}
    goal: [0.48, 0.0]
