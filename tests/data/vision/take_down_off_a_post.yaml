# yaml-language-server: $schema=../../../schemas/scene.schema.json
# take_down of a 5 cm cup off a 4 cm post, narrower than the cup: from above, the cup covers the whole post
# while it stands on it and as it is lifted off.
action: take_down
description: A 5 cm cup on a 4 cm wide, 5 cm high post, to be put down on the table at the goal.
objects:
  tool:  {name: hand, shape: hand}
  obj1:
    name: cup
    shape: cylinder
    size: [0.05, 0.08]
    pose: {rests_on: obj2}
    mass: 0.15
    rgba: [0.85, 0.25, 0.2, 1]
    capabilities: [graspable]
  obj2:
    name: post
    shape: cylinder
    size: [0.04, 0.05]
    pose: {pos: [0.55, 0.10]}
    mass: 0.8
    friction: 0.9
    rgba: [0.2, 0.45, 0.8, 1]
    capabilities: [support]
  place: {name: table, shape: table}
goal: [0.50, -0.14]
randomize:
  obj2: {x: [-0.02, 0.02], y: [-0.02, 0.02]}
  goal: {x: [-0.02, 0.02], y: [-0.02, 0.02]}
