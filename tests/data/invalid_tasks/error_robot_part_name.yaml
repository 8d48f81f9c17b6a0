# expect: reserved-name 6:5 'gripper' is already a name of the robot scene
# fault: an object named like a part of the robot scene (found when the world is built)
name: two_grippers
scene:
  objects:
    gripper: {shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, capabilities: [graspable]}
steps:
  - action: pick_place
    bind: {tool: hand, obj1: gripper, place: table}
    goal: [0.48, 0.0]
