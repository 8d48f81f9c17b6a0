# yaml-language-server: $schema=../../../schemas/scene.schema.json
# hide of a 1.2 cm block under the 6.5 cm cover: a small object, which the cover carried over it hides
# from any camera above it.
action: hide
description: A 6.5 cm wide, 6 cm high cover and a 1.2 cm block.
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
    size: [0.012, 0.012, 0.012]
    pose: {pos: [0.55, 0.12]}
    mass: 0.02
    rgba: [0.9, 0.2, 0.2, 1]
    capabilities: [object]
  place: {name: table, shape: table}
randomize:
  obj2: {x: [-0.02, 0.02], y: [-0.02, 0.02], yaw: [-20, 20]}
