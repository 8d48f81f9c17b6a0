# expect: reserved-name 6:5 the hand and the table are in every task
# fault: the hand listed as an object: it is always there
name: two_hands
scene:
  objects:
    hand: {shape: hand}
    cup: {shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, capabilities: [graspable]}
steps:
  - action: pick_place
    bind: {tool: hand, obj1: cup, place: table}
    goal: [0.48, 0.0]
