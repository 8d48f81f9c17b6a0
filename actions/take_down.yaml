# yaml-language-server: $schema=../schemas/action.schema.json
# Take down (seed 002, Table II #3): the hand lifts a cup off a bucket that stands on the table and
# puts it down on the table at the goal. The bucket must stay on the table throughout (the constant row).
name: take_down
description: Lift obj1 off obj2 and put it down on the place at the goal; obj2 stays on the place.
grammar: the hand takes the cup down from the bucket onto the table
roles: {tool: hand, obj1: graspable, obj2: support, place: surface}
relations:            # [type, sensor]
  tool-obj1:  [variable,  tactile]
  tool-obj2:  [dont_care, vision]
  tool-place: [dont_care, force]
  obj1-obj2:  [variable,  vision]
  obj1-place: [variable,  vision]
  obj2-place: [constant,  vision]
sec:                  # columns are the states S1..S5; the mirror image of put_on (rows 4 and 5 swapped)
  tool-obj1:  N T T T N
  tool-obj2:  N N N N N
  tool-place: N N N N N
  obj1-obj2:  T T N N N
  obj1-place: N N N T T
  obj2-place: T T T T T
positions:
  above_obj1: {over: obj1, height: 0.10}
  grasp_obj1: {at: obj1}
  lifted:     {at: obj1, height: 0.15}
  above_goal: {onto: goal, height: 0.06}
  onto_goal:  {onto: goal}
states:               # Moore outputs Y(i); the last state S5 has none
  S1: [open, {move: above_obj1}, {move: grasp_obj1}, grasp]
  S2: [{move: lifted}]
  S3: [{move: above_goal}, {move: onto_goal}]
  S4: [ungrasp, {move: above_obj1}, {move: home}]
retry: 1
