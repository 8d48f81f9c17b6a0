# expect: bad-container 7:32 cup is a cylinder; content fills a container
# fault: a liquid in a cup that is a solid cylinder
name: spill
scene:
  objects:
    cup: {shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, capabilities: [graspable]}
    milk: {shape: content, in: cup}
steps:
  - action: pick_place
    bind: {tool: hand, obj1: cup, place: table}
    goal: [0.48, 0.0]
