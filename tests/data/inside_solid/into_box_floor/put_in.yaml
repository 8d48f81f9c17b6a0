# yaml-language-server: $schema=../../../../schemas/action.schema.json
# Put in: the hand lifts a cube off the table and puts it down inside an open box that stands on the table.
# Inside, not on the rim: the cube-box relation reads T only with the cube down in the box (`inside`).
name: put_in
description: Lift obj1 off the place and put it down inside obj2, an open container that rests on the place.
grammar: the hand puts the cube into the box on the table
roles: {tool: hand, obj1: graspable, obj2: container, place: surface}
relations:            # [type, sensor(, what T means)]
  tool-obj1:  [variable,  tactile]
  tool-obj2:  [dont_care, vision]
  tool-place: [dont_care, force]
  obj1-obj2:  [variable,  vision, inside]
  obj1-place: [variable,  vision]
  obj2-place: [constant,  vision]
sec:                  # columns are the states S1..S5
  tool-obj1:  N T T T N
  tool-obj2:  N N N N N
  tool-place: N N N N N
  obj1-obj2:  N N N T T
  obj1-place: T T N N N
  obj2-place: T T T T T
positions:
  above_obj1: {over: obj1, height: 0.10}
  grasp_obj1: {at: obj1}
  lifted:     {at: obj1, height: 0.15}
  above_obj2: {onto: obj2, height: 0.05}   # the cube 5 cm over the box's rim
  in_obj2:    {inside: obj2, height: -0.01}  # 1 cm below its floor: into it
states:               # Moore outputs Y(i); the last state S5 has none
  S1: [open, {move: above_obj1}, {move: grasp_obj1}, grasp]
  S2: [{move: lifted}]
  S3: [{move: above_obj2}, {move: {to: in_obj2, speed: 0.05}}]
  S4: [ungrasp, {move: lifted}, {move: home}]
retry: 1
# put_on has this chain: that T means inside is no N/T/A value (lint: type-similar).
type_similar: [put_on]
