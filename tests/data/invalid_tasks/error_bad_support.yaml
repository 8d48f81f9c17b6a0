# expect: bad-support 6:65 rests_on: crate is no object with a top
# fault: an object rests on one the task does not have
name: floating
scene:
  objects:
    cup: {shape: cylinder, size: [0.05, 0.08], pose: {rests_on: crate}, capabilities: [graspable]}
steps:
  - action: pick_place
    bind: {tool: hand, obj1: cup, place: table}
    goal: [0.48, 0.0]
