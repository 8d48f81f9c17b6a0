# expect: type-similar 13:1 type-similar to warn_type_similar_put_on (100 %): role by role
# fault: puts obj1 into obj2: inside is no N/T/A value, so its chain is that of warn_type_similar_put_on
name: warn_type_similar_put_in
description: Lift obj1 off the place and put it down inside obj2, an open container that rests on the place.
roles: {tool: hand, obj1: graspable, obj2: container, place: surface}
relations:
  tool-obj1:  [variable,  tactile]
  tool-obj2:  [dont_care, vision]
  tool-place: [dont_care, force]
  obj1-obj2:  [variable,  vision, inside]
  obj1-place: [variable,  vision]
  obj2-place: [constant,  vision]
sec:
  tool-obj1:  N T T T N
  tool-obj2:  N N N N N
  tool-place: N N N N N
  obj1-obj2:  N N N T T
  obj1-place: T T N N N
  obj2-place: T T T T T
positions:
  lifted:     {at: obj1, height: 0.15}
  above_obj2: {over: obj2, height: 0.06}
states:
  S1: [open, {move: {over: obj1, height: 0.10}}, {move: {at: obj1}}, grasp]
  S2: [{move: lifted}]
  S3: [{move: above_obj2}, {move: {to: {inside: obj2}, speed: 0.05}}]
  S4: [ungrasp, {move: lifted}, {move: home}]
