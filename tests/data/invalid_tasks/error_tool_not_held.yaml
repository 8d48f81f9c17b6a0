# expect: not-applicable 6:82 so no tool starts in it
# fault: a tool held from the start: a task's steps share the one hand
name: holding
scene:
  objects:
    spoon: {shape: cylinder, size: [0.012, 0.16], pose: {pos: [0.5, 0.1]}, held: true, capabilities: [held_tool]}
    cup: {shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, capabilities: [graspable]}
steps:
  - action: pick_place
    bind: {tool: hand, obj1: cup, place: table}
    goal: [0.48, 0.0]
