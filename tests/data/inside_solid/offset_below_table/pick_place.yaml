# yaml-language-server: $schema=../../../../schemas/action.schema.json
# Pick and place (seed 002, Table II #6): the hand lifts a cup off the table and puts it back on the
# table at the goal, 20 cm away in the seed's experiment. There is no second object: obj2 is unused.
name: pick_place
description: Lift obj1 off the place and put it down on the same place at the goal.
grammar: the hand moves the cup to another spot on the table
roles: {tool: hand, obj1: graspable, obj2: unused, place: surface}
relations:            # [type, sensor]; every relation of the unused obj2 is dont_care
  tool-obj1:  [variable,  tactile]
  tool-obj2:  [dont_care, vision]
  tool-place: [dont_care, force]
  obj1-obj2:  [dont_care, vision]
  obj1-place: [variable,  vision]
  obj2-place: [dont_care, vision]
sec:                  # columns are the states S1..S5; an absent object's rows are A throughout
  tool-obj1:  N T T T N
  tool-obj2:  A A A A A
  tool-place: N N N N N
  obj1-obj2:  A A A A A
  obj1-place: T T N T T
  obj2-place: A A A A A
positions:
  above_obj1: {over: obj1, height: 0.10}
  grasp_obj1: {at: obj1}
  lifted:     {at: obj1, height: 0.15}
  above_goal: {onto: goal, height: 0.06}
  onto_goal:  {onto: goal, offset: [0.0, 0.0, -0.03]}
states:               # Moore outputs Y(i); the last state S5 has none
  S1: [open, {move: above_obj1}, {move: grasp_obj1}, grasp]
  S2: [{move: lifted}]
  S3: [{move: above_goal}, {move: onto_goal}]
  S4: [ungrasp, {move: above_obj1}, {move: home}]
retry: 1
