# yaml-language-server: $schema=../../schemas/scene.schema.json
# Default scene of cut: the hand holds a knife from the start; a cucumber lies across its blade's path.
action: cut
description: A knife gripped by its spine, blade along world x; a 4 cm thick cucumber lying along y.
objects:
  tool:
    name: knife
    shape: box
    size: [0.10, 0.015, 0.10]       # blade 10 cm long (x), 1.5 cm across the pads, 10 cm high
    held: true
    mass: 0.12
    friction: 0.3                   # a smooth blade: sawing does not drag the cucumber along
    rgba: [0.7, 0.7, 0.75, 1]
    capabilities: [held_tool]
  obj1:
    name: cucumber
    shape: box
    size: [0.04, 0.16, 0.04]
    pose: {pos: [0.54, 0.0]}
    mass: 0.25
    friction: 0.9
    rgba: [0.2, 0.6, 0.2, 1]
    capabilities: [cuttable]
  place: {name: table, shape: table}
randomize:
  obj1: {x: [-0.03, 0.03], y: [-0.03, 0.03], yaw: [-10, 10], size: [0.9, 1.1]}
