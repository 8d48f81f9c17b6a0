# expect: out-of-reach 9:30 cup (obj1) at (0.850, -0.120, 0.080) m from the robot base is outside the workspace
# fault: the cup stands beyond the arm's reach (found when the world is built, at the step that binds it)
name: too_far
scene:
  objects:
    cup: {shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.85, -0.12]}, mass: 0.15, capabilities: [graspable]}
steps:
  - action: pick_place
    bind: {tool: hand, obj1: cup, place: table}
    goal: [0.48, 0.0]
