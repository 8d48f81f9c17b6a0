# yaml-language-server: $schema=../../schemas/scene.schema.json
# Default scene of take_down: a cup stands on a bucket; the goal is a free spot on the table to its right.
action: take_down
description: A 5 cm cup on top of a 10 cm bucket, to be put down on the table at the goal.
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    name: cup
    shape: cylinder
    size: [0.05, 0.08]
    pose: {rests_on: obj2}          # centred on the bucket's top
    mass: 0.15
    rgba: [0.85, 0.25, 0.2, 1]
    capabilities: [graspable]
  obj2:
    name: bucket
    shape: cylinder
    size: [0.10, 0.05]              # lower than the 6 cm at which the cup travels to the goal
    pose: {pos: [0.55, 0.10]}
    mass: 0.8
    friction: 0.9
    rgba: [0.2, 0.45, 0.8, 1]
    capabilities: [support]
  place: {name: table, shape: table}
goal: [0.50, -0.14]
randomize:
  obj2: {x: [-0.03, 0.03], y: [-0.03, 0.03], size: [0.95, 1.05]}
  obj1: {yaw: [-30, 30], size: [0.9, 1.1]}
  goal: {x: [-0.03, 0.03], y: [-0.03, 0.03]}
