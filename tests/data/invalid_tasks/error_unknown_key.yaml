# expect: unknown-key 10:5 unknown key 'gaol'; valid keys: action, bind, goal
# fault: a misspelt key of a step
name: typo
scene:
  objects:
    cup: {shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, mass: 0.15, capabilities: [graspable]}
steps:
  - action: pick_place
    bind: {tool: hand, obj1: cup, place: table}
    gaol: [0.48, 0.0]
