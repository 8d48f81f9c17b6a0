# yaml-language-server: $schema=../../schemas/scene.schema.json
# Default scene of chop: the hand holds a cleaver from the start; a carrot lies across its edge.
action: chop
description: A heavy cleaver gripped by its spine, edge along world x; a 3 cm thick carrot lying along y.
objects:
  tool:
    name: cleaver
    shape: box
    size: [0.09, 0.015, 0.10]
    held: true
    mass: 0.2
    friction: 0.3
    rgba: [0.5, 0.5, 0.55, 1]
    capabilities: [held_tool]
  obj1:
    name: carrot
    shape: box
    size: [0.03, 0.14, 0.03]
    pose: {pos: [0.54, 0.0]}
    mass: 0.15
    friction: 0.9
    rgba: [0.95, 0.5, 0.1, 1]
    capabilities: [cuttable]
  place: {name: table, shape: table}
randomize:
  obj1: {x: [-0.03, 0.03], y: [-0.03, 0.03], yaw: [-10, 10], size: [0.9, 1.1]}
