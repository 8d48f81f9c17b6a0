# yaml-language-server: $schema=../../../../schemas/scene.schema.json
# A 4 cm cube standing in a 12 x 12 x 6 cm open box; the goal is on the table beside it.
action: take_out
description: A 4 cm cube of 100 g in a 12 x 12 x 6 cm open box (4 mm walls, 6 mm floor); the goal 24 cm away.
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    name: cube
    shape: box
    size: [0.04, 0.04, 0.04]
    pose: {pos: [0.0, 0.0], rests_on: obj2}   # on the box's floor, centred
    mass: 0.1
    friction: 0.8
    rgba: [0.9, 0.3, 0.2, 1]
    capabilities: [graspable]
  obj2:
    name: bin
    shape: open_box
    size: [0.12, 0.12, 0.06]
    wall: 0.004
    floor: 0.006
    pose: {pos: [0.55, 0.12]}
    mass: 0.4
    friction: 0.9
    rgba: [0.3, 0.5, 0.8, 1]
    capabilities: [container, support]
  place: {name: table, shape: table}
goal: [0.50, -0.12]
randomize:
  obj2: {x: [-0.03, 0.03], y: [-0.02, 0.02], yaw: [-20, 20], size: [0.95, 1.05]}
  goal: {x: [-0.03, 0.03], y: [-0.03, 0.03]}
