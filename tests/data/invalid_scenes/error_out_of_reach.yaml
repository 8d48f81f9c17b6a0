# expect: out-of-reach 7:17 outside the workspace
# fault: the cup stands 0.9 m in front of the robot, beyond the table workspace
action: put_on
objects:
  tool:  {name: hand, shape: hand}
  obj1:  {name: cup, shape: cylinder, size: [0.05, 0.08], capabilities: [graspable],
          pose: {pos: [0.90, -0.12]}}
  obj2:  {name: bucket, shape: cylinder, size: [0.10, 0.07], pose: {pos: [0.55, 0.12]}, capabilities: [support]}
  place: {name: table, shape: table}
