# expect: not-randomisable 8:5 table is built in and has no pose of its own
# fault: randomize names the table
name: shaky
scene:
  objects:
    cup: {shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, capabilities: [graspable]}
  randomize:
    table: {x: [-0.01, 0.01]}
steps:
  - action: pick_place
    bind: {tool: hand, obj1: cup, place: table}
    goal: [0.48, 0.0]
