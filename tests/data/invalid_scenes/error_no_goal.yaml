# expect: no-goal 3:1 pick_place moves to above_goal (states.S3[0]
# fault: pick & place brings the cup to the goal, but the scene defines no goal point
action: pick_place
objects:
  tool:  {name: hand, shape: hand}
  obj1:  {name: cup, shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, capabilities: [graspable]}
  place: {name: table, shape: table}
