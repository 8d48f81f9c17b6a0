# expect: second-held-tool 7:58 the one hand already holds knife
# fault: two held tools: the one hand holds one
name: two_in_hand
scene:
  objects:
    knife: {shape: box, size: [0.10, 0.015, 0.10], held: true, capabilities: [held_tool]}
    spoon: {shape: box, size: [0.012, 0.02, 0.16], held: true, capabilities: [held_tool]}
    cucumber: {shape: box, size: [0.04, 0.16, 0.04], pose: {pos: [0.54, 0.0]}, capabilities: [cuttable]}
steps:
  - action: cut
    bind: {tool: knife, obj1: cucumber, place: table}
