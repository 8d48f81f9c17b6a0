# yaml-language-server: $schema=../schemas/action.schema.json
# Chopping (seeds 000 and 001): the hand holds a cleaver throughout and strikes a carrot on the table twice,
# straight down, lifting the cleaver between the strikes. Same event pattern as cutting, repeated; the
# trajectory (straight strikes, not sawing) is what tells the two apart (seed 000).
name: chop
description: Strike obj1 twice straight down with the held tool, lifting it between and after the strikes.
grammar: the cleaver chops the carrot on the table
roles: {tool: held_tool, obj1: cuttable, obj2: unused, place: surface}
relations:            # [type, sensor]; the pads always touch the held cleaver, so vision sees cleaver-carrot
  tool-obj1:  [variable,  vision]
  tool-obj2:  [dont_care, vision]
  tool-place: [dont_care, force]
  obj1-obj2:  [dont_care, vision]
  obj1-place: [constant,  vision]
  obj2-place: [dont_care, vision]
sec:                  # columns are the states S1..S5: two strikes
  tool-obj1:  N T N T N
  tool-obj2:  A A A A A
  tool-place: N N N N N
  obj1-obj2:  A A A A A
  obj1-place: T T T T T
  obj2-place: A A A A A
positions:
  above_obj1: {over: obj1, height: 0.08}
states:               # Moore outputs Y(i); the last state S5 has none
  # A strike: a fast guarded approach (10 cm/s) until contact, then 15 N for 0.2 s.
  S1: [{move: above_obj1}, {exert: {force: 15.0, direction: down, duration: 0.2, approach_speed: 0.1}}]
  S2: [{move: above_obj1}]
  # Back above the carrot first: the lift that ended S2 stops as soon as the cleaver leaves the carrot,
  # and a strike (or a retry of one) must come from above it.
  S3: [{move: above_obj1}, {exert: {force: 15.0, direction: down, duration: 0.2, approach_speed: 0.1}}]
  S4: [{move: above_obj1}, {move: home}]
retry: 1
# cut, push and poke touch obj1 once with this row's events; chop repeats them (lint: type-similar).
type_similar: [cut, push, poke]
