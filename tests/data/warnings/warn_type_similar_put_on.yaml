# expect: type-similar 13:1 type-similar to warn_type_similar_put_in (100 %): role by role
# fault: puts obj1 on obj2 with the very chain of warn_type_similar_put_in beside it, and says nothing of it
name: warn_type_similar_put_on
description: Lift obj1 off the place and put it on top of obj2, which rests on the place.
roles: {tool: hand, obj1: graspable, obj2: support, place: surface}
relations:
  tool-obj1:  [variable,  tactile]
  tool-obj2:  [dont_care, vision]
  tool-place: [dont_care, force]
  obj1-obj2:  [variable,  vision]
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
  above_obj2: {onto: obj2, height: 0.06}
states:
  S1: [open, {move: {over: obj1, height: 0.10}}, {move: {at: obj1}}, grasp]
  S2: [{move: lifted}]
  S3: [{move: above_obj2}, {move: {onto: obj2}}]
  S4: [ungrasp, {move: lifted}, {move: home}]
