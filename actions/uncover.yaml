# yaml-language-server: $schema=../schemas/action.schema.json
# Uncovering (seeds 000/001, MANIAC's "uncover"; the reverse of hide): the hand lifts a cover off the
# table, revealing the object hidden under it, and puts the cover down on the table at the goal.
name: uncover
description: Lift obj1 (a cover) off the place, revealing obj2 beneath it, and put obj1 down at the goal.
grammar: the hand lifts the bucket off the apple and puts it on the table
roles: {tool: hand, obj1: [graspable, cover], obj2: object, place: surface}
relations:            # [type, sensor]
  tool-obj1:  [variable,  tactile]
  tool-obj2:  [dont_care, vision]
  tool-place: [dont_care, force]
  obj1-obj2:  [variable,  vision]
  obj1-place: [variable,  vision]
  obj2-place: [variable,  vision]
sec:                  # columns are the states S1..S5; obj2 is absent (hidden) until the cover is lifted
  tool-obj1:  N T T T N
  tool-obj2:  A A N N N
  tool-place: N N N N N
  obj1-obj2:  A A N N N
  obj1-place: T T N T T
  obj2-place: A A T T T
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
