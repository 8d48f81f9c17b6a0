# expect: reserved-name 6:17 'gripper' is already the robot scene's body 'gripper'
# fault: the cup is named like the robot's gripper body (MjSpec would raise "repeated name")
action: put_on
objects:
  tool:  {name: hand, shape: hand}
  obj1:  {name: gripper, shape: cylinder, size: [0.05, 0.08], pose: {pos: [0.52, -0.12]}, capabilities: [graspable]}
  obj2:  {name: bucket, shape: cylinder, size: [0.10, 0.07], pose: {pos: [0.55, 0.12]}, capabilities: [support]}
  place: {name: table, shape: table}
