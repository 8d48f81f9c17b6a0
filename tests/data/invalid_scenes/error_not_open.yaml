# expect: not-open 18:12 make it a container or an open_box
# fault: put_in puts the cube inside obj2, but the scene binds a closed box to it
action: put_in
description: A 4 cm cube and a closed 12 cm box where put_in needs an open one.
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
    shape: box
    size: [0.12, 0.12, 0.06]
    pose: {pos: [0.55, 0.12]}
    mass: 0.4
    friction: 0.9
    rgba: [0.3, 0.5, 0.8, 1]
    capabilities: [container, support]
  place: {name: table, shape: table}
randomize:
  obj1: {x: [-0.03, 0.03], y: [-0.03, 0.03], yaw: [-30, 30], size: [0.9, 1.1]}
  obj2: {x: [-0.03, 0.03], y: [-0.02, 0.02], yaw: [-20, 20], size: [0.95, 1.05]}
