# yaml-language-server: $schema=../../../schemas/action.schema.json
# Take out: the hand lifts a cube out of an open box and puts it down on the table at the goal.
name: take_out
description: Lift obj1 out of obj2, an open box on the place, and put it down on the place at the goal.
grammar: the hand takes the cube out of the box onto the table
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
  obj1-obj2:  T T N N N
  obj1-place: N N N T T
  obj2-place: T T T T T
positions:
  above_obj1: {over: obj1, height: 0.10}
  grasp_obj1: {at: obj1}
  lifted:     {at: obj1, height: 0.15}   # well clear of the box's rim
  above_goal: {onto: goal, height: 0.06}
  onto_goal:  {onto: goal}
states:               # Moore outputs Y(i); the last state S5 has none
  S1: [{open: {width: 0.07}}, {move: above_obj1}, {move: grasp_obj1}, grasp]
  S2: [{move: lifted}]
  S3: [{move: above_goal}, {move: onto_goal}]
  S4: [ungrasp, {move: lifted}, {move: home}]
retry: 1
