# expect: no-retreat 28:43 move(home) leaves obj1 straight from touching it
# fault: the hand goes home from the side of the box it pushed, with no move away first
name: warn_no_retreat
description: Push obj1 along the place to the goal with the closed hand, then go home from where it ended.
roles: {tool: hand, obj1: pushable, obj2: unused, place: surface}
relations:
  tool-obj1:  [variable,  vision]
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
  approach: {behind: obj1, toward: goal, gap: 0.05, height: 0.10}
  pre_push: {behind: obj1, toward: goal, gap: 0.05}
  contact:  {behind: obj1, toward: goal, gap: 0.0}
  pushed:   {behind: obj1, toward: goal, gap: 0.0, arrived: true}
states:
  S1: [close, {move: approach}, {move: pre_push}, {move: {to: contact, speed: 0.05}}]
  # From the box's side straight home: the hand can drag the box back along with it.
  S2: [{move: {to: pushed, speed: 0.05}}, {move: home}]
