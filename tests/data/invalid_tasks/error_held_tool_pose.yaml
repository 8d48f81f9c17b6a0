# expect: not-applicable 6:64 a held tool starts in the hand; it has no pose
# fault: a pose for the held tool, which starts in the hand
name: posed_knife
scene:
  objects:
    knife: {shape: box, size: [0.10, 0.015, 0.10], held: true, pose: {pos: [0.5, 0.1]}, capabilities: [held_tool]}
    cucumber: {shape: box, size: [0.04, 0.16, 0.04], pose: {pos: [0.54, 0.0]}, capabilities: [cuttable]}
steps:
  - action: cut
    bind: {tool: knife, obj1: cucumber, place: table}
