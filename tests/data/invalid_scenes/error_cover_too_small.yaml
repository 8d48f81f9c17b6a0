# expect: cover-too-small 9:11 cannot stand over block
# fault: a 4 cm cover cannot stand over a 3 cm block (its inside is narrower than the block's diagonal)
action: uncover
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    name: cover
    shape: cover
    size: [0.04, 0.06]
    pose: {rests_on: obj2}
    capabilities: [graspable, cover]
  obj2:  {name: block, shape: box, size: [0.03, 0.03, 0.03], pose: {pos: [0.55, 0.10]}, capabilities: [object]}
  place: {name: table, shape: table}
goal: [0.50, -0.14]
