# expect: inside-solid pick_place.yaml:27:3 the cup it carries would be 3.0 cm below the table top
# fault: pick_place.yaml (beside this folder) sets the cup down 3 cm into the table at the goal (an offset)
action: pick_place
description: A 5 cm cup to be moved across the table to the goal; there is no second object.
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    name: cup
    shape: cylinder
    size: [0.05, 0.08]
    pose: {pos: [0.52, -0.12]}
    mass: 0.15
    rgba: [0.85, 0.25, 0.2, 1]
    capabilities: [graspable]
  place: {name: table, shape: table}
goal: [0.55, 0.12]
randomize:
  obj1: {x: [-0.03, 0.03], y: [-0.03, 0.03], yaw: [-30, 30], size: [0.9, 1.1]}
  goal: {x: [-0.03, 0.03], y: [-0.03, 0.03]}
