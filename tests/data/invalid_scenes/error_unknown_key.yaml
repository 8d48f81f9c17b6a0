# expect: unknown-key 7:5 unknown key 'colour'
# fault: a misspelt key (colour for rgba)
action: put_on
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    colour: [1, 0, 0, 1]
    name: cup
    shape: cylinder
    size: [0.05, 0.08]
    pose: {pos: [0.52, -0.12]}
    capabilities: [graspable]
  obj2:  {name: bucket, shape: cylinder, size: [0.10, 0.07], pose: {pos: [0.55, 0.12]}, capabilities: [support]}
  place: {name: table, shape: table}
