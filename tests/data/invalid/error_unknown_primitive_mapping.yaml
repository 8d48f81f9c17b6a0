# expect: unknown-primitive 27:8 is not a primitive; valid: close, exert, grasp
# fault: a mapping whose key is not a primitive
name: error_unknown_primitive_mapping
description: A valid action with one fault.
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
  above_obj1: {over: obj1, height: 0.10}
  grasp_obj1: {at: obj1}
  lifted:     {at: obj1, height: 0.15}
  onto_obj2:  {onto: obj2}
states:
  S1: [open, {move: above_obj1}, {move: grasp_obj1}, grasp]
  S2: [{lift: {height: 0.1}}]
  S3: [{move: onto_obj2}]
  S4: [ungrasp, {move: home}]
