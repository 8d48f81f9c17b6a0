# yaml-language-server: $schema=../../schemas/task.schema.json
# A block hidden under a cover is uncovered, carried across the table and hidden again where it now stands.
name: move_the_hidden_block
description: >-
  uncover, pick_place and hide: the block starts absent (A) under the cover, is seen, moved, and is
  absent again at the end; the cover is obj1 of the first and last step, the block obj2 of them and obj1
  of the middle one.
scene:
  objects:
    cover:
      shape: cover
      size: [0.065, 0.06]
      wall: 0.004
      pose: {rests_on: block}       # standing over the block, on the table: the block is hidden
      mass: 0.12
      rgba: [0.3, 0.6, 0.9, 1]
      capabilities: [graspable, cover]
    block:
      shape: box
      size: [0.03, 0.03, 0.03]
      pose: {pos: [0.55, 0.10]}
      mass: 0.05
      rgba: [0.9, 0.2, 0.2, 1]
      capabilities: [graspable, object]
  randomize:
    block: {x: [-0.02, 0.02], y: [-0.02, 0.02], yaw: [-30, 30]}
steps:
  - action: uncover
    bind: {tool: hand, obj1: cover, obj2: block, place: table}
    goal: [0.47, 0.18]
  - action: pick_place
    bind: {tool: hand, obj1: block, place: table}
    goal: [0.52, -0.12]
  - action: hide
    bind: {tool: hand, obj1: cover, obj2: block, place: table}
