# yaml-language-server: $schema=../../../schemas/scene.schema.json
# put_in of a 4 cm wide, 8 cm tall block into a bin 5.6 cm square inside: the block fills most of the
# opening, so seen from above it covers most of the bin as it comes down into it (and stands out of it,
# above the rim, where the fingers hold it).
action: put_in
description: A 4 x 4 x 8 cm block and a 6.4 cm square, 3 cm high open box (4 mm walls, 6 mm floor).
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    name: block
    shape: box
    size: [0.04, 0.04, 0.08]
    pose: {pos: [0.50, -0.12]}
    mass: 0.1
    friction: 0.8
    rgba: [0.9, 0.3, 0.2, 1]
    capabilities: [graspable]
  obj2:
    name: bin
    shape: open_box
    size: [0.064, 0.064, 0.03]
    wall: 0.004
    floor: 0.006
    pose: {pos: [0.55, 0.12]}
    mass: 0.4
    friction: 0.9
    rgba: [0.3, 0.5, 0.8, 1]
    capabilities: [container, support]
  place: {name: table, shape: table}
randomize:
  obj2: {x: [-0.02, 0.02], y: [-0.02, 0.02]}
