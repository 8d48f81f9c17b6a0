# expect: inside-solid put_in.yaml:27:3 block (obj1) (7.5 cm by 7.5 cm) does not fit the opening of bin (obj2) (7.2 cm by 7.2 cm)
# fault: the block is 7.5 cm wide, the box's opening 7.2 cm: set down on the box's floor, it would stand in
# its walls (the shipped put_in; in MuJoCo the guarded put-down leaves it on the rim, and S3 fails)
action: put_in
description: A 7.5 cm wide block and an open box only 7.2 cm wide inside.
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    name: block
    shape: box
    size: [0.075, 0.075, 0.04]
    pose: {pos: [0.50, -0.12]}
    mass: 0.1
    friction: 0.8
    rgba: [0.9, 0.3, 0.2, 1]
    capabilities: [graspable]
  obj2:
    name: bin
    shape: open_box
    size: [0.08, 0.08, 0.06]         # x, y, z: inside 7.2 cm square, 5.4 cm deep
    wall: 0.004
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
