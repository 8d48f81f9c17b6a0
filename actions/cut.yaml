# yaml-language-server: $schema=../schemas/action.schema.json
# Cutting (seeds 000 and 001): the hand holds a knife throughout, sets its edge on a cucumber lying on the
# table, saws back and forth while pressing down, and lifts the knife away. The cucumber stays on the table.
name: cut
description: Set the held tool's edge on obj1, saw back and forth pressing down, then lift the tool away.
grammar: the knife cuts the cucumber on the table
roles: {tool: held_tool, obj1: cuttable, obj2: unused, place: surface}
relations:            # [type, sensor]; the pads always touch the held knife, so vision sees knife-cucumber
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
  on_obj1:    {at: obj1}                  # the knife's edge resting on the cucumber's top
states:               # Moore outputs Y(i); the last state S3 has none
  S1: [{move: above_obj1}, {move: {to: on_obj1, speed: 0.05}}]
  # 8 N down while sawing four 3 cm strokes along world x in the free directions.
  S2:
    - exert: {force: 8.0, direction: down, duration: 4.0,
              motion: {shape: saw, amplitude: 0.03, repetitions: 4}}
    - move: above_obj1
    - move: home
retry: 1
# push and poke have this chain too: the knife's stroke and force tell cutting apart (lint: type-similar).
type_similar: [push, poke]
