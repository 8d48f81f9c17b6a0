# expect: out-of-range 10:12 is out of range
# fault: a cup 0.5 mm across
action: put_on
description: A 5 cm cup on the table and a 10 cm bucket beside it, both within easy reach.
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    name: cup
    shape: cylinder
    size: [0.0005, 0.08]              # diameter, height [m]: fits the 10 cm gripper stroke
    pose: {pos: [0.52, -0.12]}
    mass: 0.15
    friction: 0.8
    rgba: [0.85, 0.25, 0.2, 1]
    capabilities: [graspable]
  obj2:
    name: bucket
    shape: cylinder
    size: [0.10, 0.07]
    pose: {pos: [0.55, 0.12]}
    mass: 0.8
    friction: 0.9
    rgba: [0.2, 0.45, 0.8, 1]
    capabilities: [support]
  place: {name: table, shape: table}
randomize:
  obj1: {x: [-0.03, 0.03], y: [-0.03, 0.03], yaw: [-30, 30], size: [0.9, 1.1]}
  obj2: {x: [-0.03, 0.03], y: [-0.02, 0.02], size: [0.95, 1.05]}
