# yaml-language-server: $schema=../../schemas/robot.schema.json
# What secrun needs to know about the Panda and the Franka hand it carries beside the models (README.md
# gives the source of every number; tests/robots checks each name and number below against the model).
name: panda
description: >-
  Franka Emika Panda seven-axis arm (franka_description kinematics, masses and inertias; FCI limits)
  carrying the Franka hand, its pads' rubber tips fitted with touch sensors.
model: panda.xml
scene: scene.xml
camera: scene_camera
arm:
  base: panda_link0
  joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
  actuators: [actuator1, actuator2, actuator3, actuator4, actuator5, actuator6, actuator7]
  # franka_description and FCI: 2.175 rad/s for joints 1-4, 2.61 rad/s for 5-7.
  velocity_limits: [2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61]
  # The TCP 0.25 m over the table at (0.5, 0, 0), pointing down (FCI's "ready" pose, (0, -45, 0, -135, 0,
  # 90, 45) deg, holds it at (0.307, 0, 0.487)). Joint 7 at -45 deg, mid-range: a grasp may turn the hand
  # 120 deg either way; the finger stroke then runs along world x.
  home: [0.0, -0.0418, 0.0, -2.3343, 0.0, 2.2925, -0.7854]
  home_yaw: -1.5708    # TCP pointing down, the finger stroke along world -x
mount:
  hand: ../hands/franka_hand/hand.yaml
  body: flange
  excludes: [panda_link6]
workspace:
  x: [0.40, 0.70]
  y: [-0.35, 0.35]
  max_height: 0.25
