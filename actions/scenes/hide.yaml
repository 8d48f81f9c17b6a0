# yaml-language-server: $schema=../../schemas/scene.schema.json
# Default scene of hide: an upturned bucket (the cover) on the table and a small block to hide under it.
action: hide
description: A 6.5 cm wide, 6 cm high cover and a 3 cm block 24 cm away on the table.
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    name: cover
    shape: cover
    size: [0.065, 0.06]             # outer diameter, height; inside 5.7 cm wide, 5.6 cm high
    wall: 0.004
    pose: {pos: [0.50, -0.12]}
    mass: 0.12
    rgba: [0.2, 0.45, 0.8, 1]
    capabilities: [graspable, cover]
  obj2:
    name: block
    shape: box
    size: [0.03, 0.03, 0.03]
    pose: {pos: [0.55, 0.12]}
    mass: 0.05
    rgba: [0.9, 0.2, 0.2, 1]
    capabilities: [object]
  place: {name: table, shape: table}
randomize:
  obj1: {x: [-0.03, 0.03], y: [-0.03, 0.03]}
  obj2: {x: [-0.03, 0.03], y: [-0.03, 0.03], yaw: [-30, 30]}
