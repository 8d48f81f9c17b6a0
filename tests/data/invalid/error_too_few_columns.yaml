# expect: too-few-columns 13:1 at least 2
# fault: a SEC of one column
name: error_too_few_columns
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
  tool-obj1:  N
  tool-obj2:  N
  tool-place: N
  obj1-obj2:  N
  obj1-place: T
  obj2-place: T
positions:
  above_obj1: {over: obj1, height: 0.10}
  grasp_obj1: {at: obj1}
  lifted:     {at: obj1, height: 0.15}
  onto_obj2:  {onto: obj2}
states:
  S1: [open, {move: above_obj1}, {move: grasp_obj1}, grasp]
  S2: [{move: lifted}]
  S3: [{move: onto_obj2}]
  S4: [ungrasp, {move: home}]
