# expect: no-grasp-for-touch 24:3 R1 r(tool,obj1) is tactile and becomes T in S2, but S1's outputs
# fault: a closed hand pressing down on a box, its touch sensed by the pads, which a closed hand keeps away
name: warn_no_grasp_for_touch
description: Press down on obj1 with the closed hand, then withdraw; the touch is sensed by the pads.
roles: {tool: hand, obj1: pushable, obj2: unused, place: surface}
relations:
  tool-obj1:  [variable,  tactile]
  tool-obj2:  [dont_care, vision]
  tool-place: [dont_care, force]
  obj1-obj2:  [dont_care, vision]
  obj1-place: [constant,  vision]
  obj2-place: [dont_care, vision]
sec:
  tool-obj1:  N T N
  tool-obj2:  A A A
  tool-place: N N N
  obj1-obj2:  A A A
  obj1-place: T T T
  obj2-place: A A A
positions:
  above_obj1: {over: obj1, height: 0.06}
states:
  # The pads face each other inside the closed hand: pressing down with it, they touch nothing.
  S1: [close, {move: above_obj1}, {exert: {force: 4.0, direction: down, duration: 0.2}}]
  S2: [{move: above_obj1}, {move: home}]
# warn_no_retreat has this chain too: the two fixtures differ in their outputs (lint: type-similar).
type_similar: [warn_no_retreat]
