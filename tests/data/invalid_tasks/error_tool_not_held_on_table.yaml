# expect: tool-not-held 10:18 but knife stands on the table
# fault: cut's tool is held from the start, but the task's knife lies on the table: no object is held
name: knife_on_the_table
scene:
  objects:
    knife: {shape: box, size: [0.10, 0.015, 0.10], pose: {pos: [0.5, 0.15]}, capabilities: [held_tool]}
    cucumber: {shape: box, size: [0.04, 0.16, 0.04], pose: {pos: [0.54, 0.0]}, capabilities: [cuttable]}
steps:
  - action: cut
    bind: {tool: knife, obj1: cucumber, place: table}
