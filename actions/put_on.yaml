# yaml-language-server: $schema=../schemas/action.schema.json
# Put on (seed 002, Table II #2): the hand lifts a cup off the table and puts it on a bucket
# that stands on the table. The bucket must stay on the table throughout (the constant row).
name: put_on
description: Lift obj1 off the place and put it on top of obj2, which rests on the place.
grammar: the hand puts the cup on the bucket on the table
roles: {tool: hand, obj1: graspable, obj2: support, place: surface}
relations:            # [type, sensor], as in seed 002 Table I
  tool-obj1:  [variable,  tactile]
  tool-obj2:  [dont_care, vision]
  tool-place: [dont_care, force]
  obj1-obj2:  [variable,  vision]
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
  above_obj2: {onto: obj2, height: 0.06}
  onto_obj2:  {onto: obj2}
states:               # Moore outputs Y(i); the last state S5 has none
  S1: [open, {move: above_obj1}, {move: grasp_obj1}, grasp]
  S2: [{move: lifted}]
  S3: [{move: above_obj2}, {move: onto_obj2}]
  S4: [ungrasp, {move: lifted}, {move: home}]
