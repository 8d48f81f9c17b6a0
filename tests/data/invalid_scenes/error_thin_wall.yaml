# expect: out-of-range 20:11 is out of range: allowed 0.001 to 0.05
# fault: 4 micrometre walls
action: put_in
description: A 4 cm cube of 100 g and a 12 x 12 x 6 cm open box (4 mm walls, 6 mm floor), both within reach.
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    name: cube
    shape: box
    size: [0.04, 0.04, 0.04]
    pose: {pos: [0.50, -0.12]}
    mass: 0.1
    friction: 0.8
    rgba: [0.9, 0.3, 0.2, 1]
    capabilities: [graspable]
  obj2:
    name: bin
    shape: open_box
    size: [0.12, 0.12, 0.06]         # x, y, z: inside 11.2 cm square, 5.4 cm deep
    wall: 0.000004
    floor: 0.006
    pose: {pos: [0.55, 0.12]}
    mass: 0.4
    friction: 0.9
    rgba: [0.3, 0.5, 0.8, 1]
    capabilities: [container, support]
  place: {name: table, shape: table}
randomize:
  obj1: {x: [-0.03, 0.03], y: [-0.03, 0.03], yaw: [-30, 30], size: [0.9, 1.1]}
  obj2: {x: [-0.03, 0.03], y: [-0.02, 0.02], yaw: [-20, 20], size: [0.95, 1.05]}
