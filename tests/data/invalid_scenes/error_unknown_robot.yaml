# expect: unknown-robot 9:15 no robot named 'kuka_lwr5'
# fault: the scene names a robot that has no folder (and description) under robots/
action: push
objects:
  tool:  {name: hand, shape: hand}
  obj1:  {name: box, shape: box, size: [0.05, 0.05, 0.05], pose: {pos: [0.55, 0.0]}, capabilities: [pushable]}
  place: {name: table, shape: table}
goal: [0.55, 0.15]
robot: {name: kuka_lwr5}
