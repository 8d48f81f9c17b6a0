# yaml-language-server: $schema=../schemas/action.schema.json
# Push until it touches (the variant of push that ends on a contact): the closed hand pushes a box along
# the table until it touches a second object, then withdraws. Both stay on the table throughout.
name: push_to
description: Push obj1 along the place with the closed hand until it touches obj2, then withdraw.
grammar: the hand pushes the box against the block on the table
roles: {tool: hand, obj1: pushable, obj2: object, place: surface}
relations:            # [type, sensor]; a closed hand pushes with its knuckles, so vision, not the pads, sees it
  tool-obj1:  [variable,  vision]
  tool-obj2:  [dont_care, vision]
  tool-place: [dont_care, force]
  obj1-obj2:  [variable,  vision]
  obj1-place: [constant,  vision]
  obj2-place: [constant,  vision]
sec:                  # columns are the states S1..S4; the push ends when the box touches the block
  tool-obj1:  N T T N
  tool-obj2:  N N N N
  tool-place: N N N N
  obj1-obj2:  N N T T
  obj1-place: T T T T
  obj2-place: T T T T
positions:
  approach: {behind: obj1, toward: obj2, gap: 0.05, height: 0.10}
  pre_push: {behind: obj1, toward: obj2, gap: 0.05}
  contact:  {behind: obj1, toward: obj2, gap: 0.0}
  # Aimed as far as obj2's centre: the touch ends the push there (S2 -> S3 cuts the move short).
  through:  {behind: obj1, toward: obj2, gap: 0.0, arrived: true}
  back:     {behind: obj1, toward: obj2, gap: 0.05}
  back_up:  {behind: obj1, toward: obj2, gap: 0.05, height: 0.10}
states:               # Moore outputs Y(i); the last state S4 has none
  S1: [close, {move: approach}, {move: pre_push}, {move: {to: contact, speed: 0.05}}]
  S2: [{move: {to: through, speed: 0.05}}]
  # Straight back from the box first: going home from where the push stopped would drag it along.
  S3: [{move: {to: back, speed: 0.05}}, {move: back_up}, {move: home}]
retry: 1
