# yaml-language-server: $schema=../../../../schemas/action.schema.json
# Pushing (seed 002, Table II #1): the closed hand pushes a box along the table to the goal. The box
# must stay on the table all the way (the constant row); the hand's touch is the only event.
name: push
description: Push obj1 along the place with the closed hand until it stands at the goal, then withdraw.
grammar: the hand pushes the box across the table
roles: {tool: hand, obj1: pushable, obj2: unused, place: surface}
relations:            # [type, sensor]; a closed hand pushes with its knuckles, so vision, not the pads, sees it
  tool-obj1:  [variable,  vision]
  tool-obj2:  [dont_care, vision]
  tool-place: [dont_care, force]
  obj1-obj2:  [dont_care, vision]
  obj1-place: [constant,  vision]
  obj2-place: [dont_care, vision]
sec:                  # columns are the states S1..S3; sliding to the goal changes no relation
  tool-obj1:  N T N
  tool-obj2:  A A A
  tool-place: N N N
  obj1-obj2:  A A A
  obj1-place: T T T
  obj2-place: A A A
positions:
  # Down onto the table from straight above the start: a diagonal from home would pass the box's corner.
  approach: {behind: obj1, toward: goal, gap: 0.05, height: 0.10}
  pre_push: {behind: obj1, toward: goal, gap: 0.05, height: -0.05}  # 5 cm short of the box's far side from the goal
  contact:  {behind: obj1, toward: goal, gap: 0.0}      # touching it
  pushed:   {behind: obj1, toward: goal, gap: 0.0, arrived: true}  # where the hand is once the box is at the goal
states:               # Moore outputs Y(i); the last state S3 has none
  S1: [close, {move: approach}, {move: pre_push}, {move: {to: contact, speed: 0.05}}]
  # Up off the box before going home: a move home straight from the box's side could drag it back.
  S2: [{move: {to: pushed, speed: 0.05}}, {move: {over: obj1, height: 0.06}}, {move: home}]
retry: 1
