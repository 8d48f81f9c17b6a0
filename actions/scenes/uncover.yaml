# yaml-language-server: $schema=../../schemas/scene.schema.json
# Default scene of uncover: a small block hidden under an upturned bucket; the goal is a free spot.
action: uncover
description: A 3 cm block under a 6.5 cm cover, which is to be put down at the goal.
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    name: cover
    shape: cover
    size: [0.065, 0.06]
    wall: 0.004
    pose: {rests_on: obj2}          # a cover resting on an object stands over it, on the table
    mass: 0.12
    rgba: [0.2, 0.45, 0.8, 1]
    capabilities: [graspable, cover]
  obj2:
    name: block
    shape: box
    size: [0.03, 0.03, 0.03]
    pose: {pos: [0.55, 0.10]}
    mass: 0.05
    rgba: [0.9, 0.2, 0.2, 1]
    capabilities: [object]
  place: {name: table, shape: table}
goal: [0.50, -0.14]
randomize:
  obj2: {x: [-0.03, 0.03], y: [-0.03, 0.03], yaw: [-30, 30]}
  goal: {x: [-0.03, 0.03], y: [-0.03, 0.03]}
