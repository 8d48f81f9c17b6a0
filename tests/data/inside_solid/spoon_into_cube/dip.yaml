# yaml-language-server: $schema=../../../../schemas/action.schema.json
# Dip: the hand holds a spoon throughout, lowers its tip onto obj1 and lifts it away again.
name: dip
description: Touch obj1 with the held tool's tip from above, then lift the tool away.
grammar: the spoon dips into the block on the table
roles: {tool: held_tool, obj1: object, obj2: unused, place: surface}
relations:            # [type, sensor]
  tool-obj1:  [variable,  vision]
  tool-obj2:  [dont_care, vision]
  tool-place: [dont_care, force]
  obj1-obj2:  [dont_care, vision]
  obj1-place: [constant,  vision]
  obj2-place: [dont_care, vision]
sec:                  # columns are the states S1..S3
  tool-obj1:  N T N
  tool-obj2:  A A A
  tool-place: N N N
  obj1-obj2:  A A A
  obj1-place: T T T
  obj2-place: A A A
positions:
  above_obj1: {over: obj1, height: 0.08}
states:               # Moore outputs Y(i); the last state S3 has none
  # 5 cm below the block's top: into it.
  S1: [{move: above_obj1}, {move: {to: {at: obj1, height: -0.05}, speed: 0.05}}]
  S2: [{move: above_obj1}, {move: home}]
