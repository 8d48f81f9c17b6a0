# yaml-language-server: $schema=../../schemas/task.schema.json
# The hand holds a knife throughout: it cuts a cucumber, then chops a carrot beside it with the same knife.
name: slice_and_chop
description: cut, then chop, with the one knife the hand holds from the start (a held tool in every step).
scene:
  objects:
    knife:
      shape: box
      size: [0.10, 0.015, 0.10]     # blade 10 cm long (x), 1.5 cm across the pads, 10 cm high
      held: true                    # between the pads at home, gripped as the world settles
      mass: 0.12
      friction: 0.3                 # a smooth blade: sawing does not drag the cucumber along
      rgba: [0.7, 0.7, 0.75, 1]
      capabilities: [held_tool]
    cucumber:
      shape: box
      size: [0.04, 0.16, 0.04]
      pose: {pos: [0.54, -0.12]}
      mass: 0.25
      friction: 0.9
      rgba: [0.2, 0.6, 0.2, 1]
      capabilities: [cuttable]
    carrot:
      shape: box
      size: [0.03, 0.14, 0.03]
      pose: {pos: [0.54, 0.13]}
      mass: 0.15
      friction: 0.9
      rgba: [0.95, 0.5, 0.1, 1]
      capabilities: [cuttable]
  randomize:
    cucumber: {x: [-0.03, 0.03], y: [-0.02, 0.02], yaw: [-10, 10], size: [0.9, 1.1]}
    carrot: {x: [-0.03, 0.03], y: [-0.02, 0.02], yaw: [-10, 10], size: [0.9, 1.1]}
steps:
  - action: cut                     # every step's tool is the held knife: the hand holds it throughout
    bind: {tool: knife, obj1: cucumber, place: table}
  - action: chop
    bind: {tool: knife, obj1: carrot, place: table}
