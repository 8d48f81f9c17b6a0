# expect: unbound-role 4:1 needs obj2 (support)
# fault: put_on needs a support for obj2, but the scene binds none
action: put_on
objects:
  tool:  {name: hand, shape: hand}
  obj1:  {name: cup, shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, capabilities: [graspable]}
  place: {name: table, shape: table}
