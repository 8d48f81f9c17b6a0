# yaml-language-server: $schema=../../../../schemas/action.schema.json
# Take out: the hand grasps a cube standing in an open box and lifts it out.
name: take_out
description: Grasp obj1 inside obj2 and lift it out; the action ends with obj1 held.
grammar: the hand takes the cube out of the box
roles: {tool: hand, obj1: graspable, obj2: container, place: surface}
relations:            # [type, sensor]
  tool-obj1:  [variable,  tactile]
  tool-obj2:  [dont_care, vision]
  tool-place: [dont_care, force]
  obj1-obj2:  [variable,  vision, inside]
  obj1-place: [dont_care, vision]
  obj2-place: [constant,  vision]
sec:                  # columns are the states S1..S3
  tool-obj1:  N T T
  tool-obj2:  N N N
  tool-place: N N N
  obj1-obj2:  T T N
  obj1-place: N N N
  obj2-place: T T T
positions:
  above_obj1: {over: obj1, height: 0.10}
  grasp_obj1: {at: obj1}
  lifted:     {at: obj1, height: 0.15}
states:               # Moore outputs Y(i); the last state S3 has none
  # Opened 6.2 cm for a 4 cm cube: the pads come down 1.1 cm beside it, in the walls of a 6 cm wide box.
  S1: [{open: {width: 0.062}}, {move: above_obj1}, {move: grasp_obj1}, grasp]
  S2: [{move: lifted}]
