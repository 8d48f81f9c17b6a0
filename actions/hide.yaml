# yaml-language-server: $schema=../schemas/action.schema.json
# Hiding (seed 002, Table II #7): the hand lifts a cover (an upturned cup or bucket) off the table and
# puts it down over a small object on the table, so the camera can no longer see the object (A).
name: hide
description: Lift obj1 (a cover) off the place and put it down over obj2, hiding obj2 from view.
grammar: the hand puts the bucket over the apple on the table
roles: {tool: hand, obj1: [graspable, cover], obj2: object, place: surface}
relations:            # [type, sensor]
  tool-obj1:  [variable,  tactile]
  tool-obj2:  [dont_care, vision]
  tool-place: [dont_care, force]
  obj1-obj2:  [variable,  vision]
  obj1-place: [variable,  vision]
  obj2-place: [variable,  vision]
sec:                  # columns are the states S1..S5; once covered, obj2's relations are absent (A)
  tool-obj1:  N T T T N
  tool-obj2:  N N N A A
  tool-place: N N N N N
  obj1-obj2:  N N N A A
  obj1-place: T T N T T
  obj2-place: T T T A A
positions:
  above_obj1: {over: obj1, height: 0.10}
  grasp_obj1: {at: obj1}
  lifted:     {at: obj1, height: 0.15}
  above_obj2: {covering: obj2, height: 0.06}
  cover_obj2: {covering: obj2}
states:               # Moore outputs Y(i); the last state S5 has none
  S1: [open, {move: above_obj1}, {move: grasp_obj1}, grasp]
  S2: [{move: lifted}]
  # Up first: S2's lift ends as soon as the cover leaves the table, and a retry of S3 starts wherever the
  # cover was left; either way it must rise before it travels, or it sweeps into the object.
  S3: [{move: lifted}, {move: above_obj2}, {move: {to: cover_obj2, speed: 0.05}}]
  S4: [ungrasp, {move: above_obj1}, {move: home}]
retry: 1
