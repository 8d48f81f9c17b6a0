# expect: no-goal 9:5 the scene defines no goal, but pick_place moves to above_goal
# fault: a step whose action moves to the goal gives none
name: nowhere
scene:
  objects:
    cup: {shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, mass: 0.15, capabilities: [graspable]}
    bucket: {shape: cylinder, size: [0.10, 0.05], pose: {pos: [0.55, 0.12]}, mass: 0.8, capabilities: [support]}
steps:
  - action: pick_place
    bind: {tool: hand, obj1: cup, place: table}
