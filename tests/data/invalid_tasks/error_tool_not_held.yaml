# expect: tool-not-held 12:18 the hand holds knife through the whole task
# fault: a step binds the hand as its tool while the hand holds a knife for the whole task
name: holding
scene:
  objects:
    knife: {shape: box, size: [0.10, 0.015, 0.10], held: true, capabilities: [held_tool, graspable]}
    cucumber: {shape: box, size: [0.04, 0.16, 0.04], pose: {pos: [0.54, 0.0]}, capabilities: [cuttable, graspable]}
steps:
  - action: cut
    bind: {tool: knife, obj1: cucumber, place: table}
  - action: pick_place
    bind: {tool: hand, obj1: cucumber, place: table}
    goal: [0.48, 0.1]
