# yaml-language-server: $schema=../../schemas/scene.schema.json
# Default scene of push_to: a light box, pushed 15 cm along +y until it touches a heavy block.
action: push_to
description: A 5 cm box of 200 g that slides on the table, and a 6 cm block of 1.5 kg that holds its place.
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    name: box
    shape: box
    size: [0.05, 0.05, 0.05]
    pose: {pos: [0.52, -0.10]}
    mass: 0.2
    friction: 0.5                   # slides under the hand's push (0.2 kg × 9.81 × 0.5 ≈ 1 N)
    rgba: [0.9, 0.7, 0.1, 1]
    capabilities: [pushable]
  obj2:
    name: block
    shape: box
    size: [0.06, 0.06, 0.06]
    pose: {pos: [0.52, 0.11]}
    mass: 1.5
    friction: 1.0                   # the push's last millimetres do not move it (1.5 kg × 9.81 ≈ 15 N)
    rgba: [0.4, 0.4, 0.45, 1]
    capabilities: [object]
  place: {name: table, shape: table}
randomize:
  obj1: {x: [-0.03, 0.03], y: [-0.02, 0.02], yaw: [-20, 20], size: [0.9, 1.1]}
  obj2: {x: [-0.02, 0.02], y: [-0.02, 0.02], yaw: [-20, 20]}
