# expect: inside-solid 13:13 the TCP between the pads would be 1.0 cm inside cup
# fault: step 0 sets the cup down at (0.52, 0.0), right where the push of step 1 leaves the hand behind the
# box: its end position lies in the cup, where step 0 put it (at its own pose the cup is out of the way)
name: push_into_the_cup
scene:
  objects:
    cup: {shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.45, -0.20]}, mass: 0.15, capabilities: [graspable]}
    box: {shape: box, size: [0.05, 0.05, 0.05], pose: {pos: [0.52, 0.10]}, mass: 0.2, friction: 0.5, capabilities: [pushable]}
steps:
  - action: pick_place
    bind: {tool: hand, obj1: cup, place: table}
    goal: [0.52, 0.0]
  - action: push
    bind: {tool: hand, obj1: box, place: table}
    goal: [0.52, -0.05]
