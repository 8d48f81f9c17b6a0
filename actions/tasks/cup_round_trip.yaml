# yaml-language-server: $schema=../../schemas/task.schema.json
# The hand puts a cup on a bucket, takes it down beside the bucket, and moves it back where it began.
name: cup_round_trip
description: put_on, take_down and pick_place in one world, the cup and the bucket bound anew each step.
scene:
  objects:
    cup:
      shape: cylinder
      size: [0.05, 0.08]
      pose: {pos: [0.52, -0.12]}
      mass: 0.15
      rgba: [0.85, 0.25, 0.2, 1]
      capabilities: [graspable]
    bucket:
      shape: cylinder
      size: [0.10, 0.05]
      pose: {pos: [0.55, 0.12]}
      mass: 0.8
      friction: 0.9
      rgba: [0.2, 0.45, 0.8, 1]
      capabilities: [support]
  randomize:
    cup: {x: [-0.02, 0.02], y: [-0.02, 0.02], yaw: [-30, 30]}
    bucket: {x: [-0.02, 0.02], y: [-0.02, 0.02]}
steps:
  - action: put_on
    bind: {tool: hand, obj1: cup, obj2: bucket, place: table}
  - action: take_down
    bind: {tool: hand, obj1: cup, obj2: bucket, place: table}
    goal: [0.48, 0.0]
  - action: pick_place
    bind: {tool: hand, obj1: cup, place: table}
    goal: [0.52, -0.12]
