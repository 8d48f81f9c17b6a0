# yaml-language-server: $schema=../../../../schemas/action.schema.json
# Poking (seed 002, Table II #5): the closed hand presses briefly down on a box on the table and lets go.
# Same SEC as pushing; only the motion and the force differ. The wrist force sensor sees the touch.
name: poke
description: Press down on obj1 with the closed hand for a moment, then withdraw; obj1 stays on the place.
grammar: the hand pokes the box on the table
roles: {tool: hand, obj1: pushable, obj2: unused, place: surface}
relations:            # [type, sensor]
  tool-obj1:  [variable,  force]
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
  above_obj1: {over: obj1, height: -0.1}
states:               # Moore outputs Y(i); the last state S3 has none
  # A guarded approach: down at 2 cm/s until the wrist feels the box, then a light 4 N touch.
  S1: [close, {move: above_obj1}, {exert: {force: 4.0, direction: down, duration: 0.2}}]
  # The poke itself: 10 N for half a second, then away.
  S2: [{exert: {force: 10.0, direction: down, duration: 0.5}}, {move: above_obj1}, {move: home}]
retry: 1
# push has this chain too: only the motion and the force tell a poke from a push (lint: type-similar).
type_similar: [push]
