# expect: unused-role 15:15 sec.tool-obj2 involves the unused role obj2
# fault: an unused role whose row is not all A
name: error_unused_role_row
description: A valid action with one fault.
roles: {tool: hand, obj1: graspable, obj2: unused, place: surface}
relations:
  tool-obj1:  [variable,  tactile]
  tool-obj2:  [dont_care, vision]
  tool-place: [dont_care, force]
  obj1-obj2:  [dont_care, vision]
  obj1-place: [variable,  vision]
  obj2-place: [dont_care, vision]
sec:
  tool-obj1:  N T T T N
  tool-obj2:  N N N N N
  tool-place: N N N N N
  obj1-obj2:  A A A A A
  obj1-place: T T N T T
  obj2-place: A A A A A
positions:
  above_obj1: {over: obj1, height: 0.10}
  grasp_obj1: {at: obj1}
  lifted:     {at: obj1, height: 0.15}
  onto_obj2:  {onto: goal}
states:
  S1: [open, {move: above_obj1}, {move: grasp_obj1}, grasp]
  S2: [{move: lifted}]
  S3: [{move: onto_obj2}]
  S4: [ungrasp, {move: home}]
