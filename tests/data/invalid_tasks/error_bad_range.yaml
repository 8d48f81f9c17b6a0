# expect: bad-range 8:14 randomize.cup.x: [0.02, -0.02] has low > high
# fault: a range written high to low
name: backwards
scene:
  objects:
    cup: {shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, capabilities: [graspable]}
  randomize:
    cup: {x: [0.02, -0.02]}
steps:
  - action: pick_place
    bind: {tool: hand, obj1: cup, place: table}
    goal: [0.48, 0.0]
