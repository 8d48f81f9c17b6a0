# expect: inside-solid take_out.yaml:23:3 the pads would be 2 mm inside the wall of tray (obj2)
# fault: take_out.yaml (beside this folder) opens the hand 6.2 cm, and the pads come down in the 6 mm walls
# of a tray 6 cm wide inside
action: take_out
description: A 4 cm cube stands in a small open box, 6 cm square inside, 3 cm deep.
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    name: cube
    shape: box
    size: [0.04, 0.04, 0.04]
    pose: {rests_on: obj2}
    mass: 0.1
    capabilities: [graspable]
  obj2:
    name: tray
    shape: open_box
    size: [0.072, 0.072, 0.03]
    wall: 0.006
    floor: 0.004
    pose: {pos: [0.52, 0.05]}
    mass: 0.4
    capabilities: [container]
  place: {name: table, shape: table}
