# yaml-language-server: $schema=../../../schemas/scene.schema.json
# hide of a 4.5 cm tall block under a cover 5.6 cm high inside: the cover only just goes over it, so its
# rim is below the block's top (the block enclosed) a long way before the cover is put down.
action: hide
description: A 6.5 cm wide, 6 cm high cover and a 3.2 cm wide, 4.5 cm tall block.
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    name: cover
    shape: cover
    size: [0.065, 0.06]
    wall: 0.004
    pose: {pos: [0.50, -0.12]}
    mass: 0.12
    rgba: [0.2, 0.45, 0.8, 1]
    capabilities: [graspable, cover]
  obj2:
    name: block
    shape: box
    size: [0.032, 0.032, 0.045]
    pose: {pos: [0.55, 0.12]}
    mass: 0.05
    rgba: [0.9, 0.2, 0.2, 1]
    capabilities: [object]
  place: {name: table, shape: table}
randomize:
  obj2: {x: [-0.02, 0.02], y: [-0.02, 0.02], yaw: [-10, 10]}
