# expect: bad-length 6:34 a cylinder takes 2 value(s) [diameter, height], got 3
# fault: a cylinder sized like a box
name: odd_cup
scene:
  objects:
    cup: {shape: cylinder, size: [0.05, 0.05, 0.08], pose: {pos: [0.52, -0.12]}, capabilities: [graspable]}
steps:
  - action: pick_place
    bind: {tool: hand, obj1: cup, place: table}
    goal: [0.48, 0.0]
