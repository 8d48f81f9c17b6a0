# expect: out-of-reach 14:30 box (obj1) at (0.850, 0.100, 0.050) m from the robot base is outside the workspace
# fault: the box no step has moved stands beyond the arm's reach; only the second step binds it, and it is
# found before the first step runs (where an object an earlier step moved is now is the run's doing)
name: too_far_later
scene:
  objects:
    cup: {shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, mass: 0.15, capabilities: [graspable]}
    box: {shape: box, size: [0.05, 0.05, 0.05], pose: {pos: [0.85, 0.10]}, mass: 0.2, capabilities: [pushable]}
steps:
  - action: pick_place
    bind: {tool: hand, obj1: cup, place: table}
    goal: [0.48, -0.05]
  - action: push
    bind: {tool: hand, obj1: box, place: table}
    goal: [0.60, 0.10]
