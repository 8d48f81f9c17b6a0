# yaml-language-server: $schema=../schemas/action.schema.json
# Stirring (seed 002, Table II #4): the hand holds a spoon throughout, dips it into the liquid in a bowl,
# stirs three circles inside the bowl and lifts it out. The liquid stays in the bowl and the bowl on the
# table (the two constant rows); the spoon may brush the bowl's wall (dont_care).
name: stir
description: Dip the held tool into obj1 (the content of obj2), stir three circles inside obj2, lift it out.
grammar: the spoon stirs the liquid in the bowl on the table
roles: {tool: held_tool, obj1: content, obj2: container, place: surface}
relations:            # [type, sensor]; the liquid never collides: the spoon is in it while its tip is inside
  tool-obj1:  [variable,  vision]
  tool-obj2:  [dont_care, vision]
  tool-place: [dont_care, force]
  obj1-obj2:  [constant,  vision]
  obj1-place: [dont_care, vision]
  obj2-place: [constant,  vision]
sec:                  # columns are the states S1..S3
  tool-obj1:  N T N
  tool-obj2:  N N N
  tool-place: N N N
  obj1-obj2:  T T T
  obj1-place: N N N
  obj2-place: T T T
positions:
  above_obj2: {over: obj2, height: 0.08}
  in_liquid:  {at: obj1, height: -0.02}   # the spoon's tip 2 cm below the liquid's surface
states:               # Moore outputs Y(i); the last state S3 has none
  S1: [{move: above_obj2}, {move: in_liquid}]
  # The circle's radius defaults to the bowl's inner radius minus a margin (seed 002 §II-B.1).
  S2: [{move: {to: in_liquid, shape: circle, duration: 2.0, repetitions: 3}}, {move: above_obj2}, {move: home}]
retry: 1
