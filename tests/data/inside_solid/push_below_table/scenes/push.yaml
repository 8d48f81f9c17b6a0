# expect: inside-solid push.yaml:25:3 the TCP between the pads would be 2.5 cm below the table top
# fault: push.yaml (beside this folder) starts the push 5 cm below half the box's height: the hand's TCP
# 2.5 cm below the table top
action: push
description: A 5 cm box of 200 g that slides on the table; the goal lies 20 cm to its left.
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    name: box
    shape: box
    size: [0.05, 0.05, 0.05]
    pose: {pos: [0.52, -0.10]}
    mass: 0.2
    friction: 0.5                   # slides under the hand's push (0.2 kg × 9.81 × 0.5 ≈ 1 N)
    rgba: [0.9, 0.7, 0.1, 1]
    capabilities: [pushable]
  place: {name: table, shape: table}
goal: [0.52, 0.10]
randomize:
  obj1: {x: [-0.03, 0.03], y: [-0.02, 0.02], yaw: [-20, 20], size: [0.9, 1.1]}
  goal: {x: [-0.02, 0.02], y: [-0.02, 0.02]}
