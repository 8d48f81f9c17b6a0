# yaml-language-server: $schema=../../schemas/task.schema.json
# Six different actions in one world: a cup up onto a bucket and back down, a box pushed and poked, a block
# hidden under a cover and uncovered again.
name: tidy_table
description: >-
  put_on, take_down, push, hide, uncover and poke, one after another on one table; each object plays
  obj1 or obj2 of the steps that use it and stays where the step before left it.
scene:
  objects:
    cup:                            # the lane at y = -0.2: up onto the bucket and back to where it stood
      shape: cylinder
      size: [0.05, 0.08]
      pose: {pos: [0.45, -0.20]}
      mass: 0.15
      rgba: [0.85, 0.25, 0.2, 1]
      capabilities: [graspable]
    bucket:
      shape: cylinder
      size: [0.10, 0.05]
      pose: {pos: [0.62, -0.19]}     # clear of the hand behind the box as the push begins
      mass: 0.8
      friction: 0.9
      rgba: [0.2, 0.45, 0.8, 1]
      capabilities: [support]
    box:                            # the middle lane: pushed 12 cm to the left, then poked
      shape: box
      size: [0.05, 0.05, 0.05]
      pose: {pos: [0.50, -0.05]}
      mass: 0.2
      friction: 0.5
      rgba: [0.9, 0.7, 0.1, 1]
      capabilities: [pushable]
    cover:                          # the lane at y = +0.2: over the block and back
      shape: cover
      size: [0.065, 0.06]
      wall: 0.004
      pose: {pos: [0.45, 0.20]}
      mass: 0.12
      rgba: [0.3, 0.6, 0.9, 1]
      capabilities: [graspable, cover]
    block:
      shape: box
      size: [0.03, 0.03, 0.03]
      pose: {pos: [0.60, 0.18]}
      mass: 0.05
      rgba: [0.9, 0.2, 0.2, 1]
      capabilities: [object]
  randomize:
    cup: {x: [-0.02, 0.02], y: [-0.02, 0.02], yaw: [-30, 30]}
    bucket: {x: [-0.01, 0.01], y: [-0.01, 0.01]}
    box: {x: [-0.01, 0.01], y: [-0.01, 0.01], yaw: [-15, 15]}
    cover: {x: [-0.02, 0.02], y: [-0.02, 0.02]}
    block: {x: [-0.02, 0.02], y: [-0.02, 0.02], yaw: [-30, 30]}
steps:
  - action: put_on
    bind: {tool: hand, obj1: cup, obj2: bucket, place: table}
  - action: take_down
    bind: {tool: hand, obj1: cup, obj2: bucket, place: table}
    goal: [0.45, -0.20]
  - action: push
    bind: {tool: hand, obj1: box, place: table}
    goal: [0.50, 0.07]
  - action: hide
    bind: {tool: hand, obj1: cover, obj2: block, place: table}
  - action: uncover
    bind: {tool: hand, obj1: cover, obj2: block, place: table}
    goal: [0.45, 0.20]
  - action: poke
    bind: {tool: hand, obj1: box, place: table}
