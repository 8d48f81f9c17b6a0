# expect: too-wide 6:31 m across the fingers; the kuka_lwr4 hand opens
# fault: a held tool wider across the fingers than the gripper opens (found as the world is built)
name: wide_knife
scene:
  objects:
    knife: {shape: box, size: [0.10, 0.12, 0.10], held: true, capabilities: [held_tool]}
    cucumber: {shape: box, size: [0.04, 0.16, 0.04], pose: {pos: [0.54, 0.0]}, capabilities: [cuttable]}
steps:
  - action: cut
    bind: {tool: knife, obj1: cucumber, place: table}
