# yaml-language-server: $schema=../../schemas/robot.schema.json
# What secrun needs to know about the UR5 and the tactile gripper it carries beside the models (README.md
# gives the source of every number; tests/robots checks each name and number below against the model).
name: ur5
description: >-
  Universal Robots UR5 (CB3) six-axis arm (ROS-Industrial universal_robot kinematics and masses, DH as in
  UR's manual) carrying the tactile parallel gripper at its tool flange.
model: ur5.xml
scene: scene.xml
camera: scene_camera
arm:
  base: base_link
  joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
  actuators: [shoulder_pan, shoulder_lift, elbow, wrist_1, wrist_2, wrist_3]
  # ROS-Industrial ur5.urdf.xacro: 3.15 rad/s for the shoulder and elbow, 3.2 rad/s for the wrists.
  velocity_limits: [3.15, 3.15, 3.15, 3.2, 3.2, 3.2]
  # Elbow up, the tool pointing down: the TCP 0.30 m over the table at (0.499, 0, 0), the shoulder turned
  # by -0.2204 rad to bring the wrist's 0.109 m offset onto the centre line, wrist_3 turning it back.
  home: [-0.2204, -1.5708, 1.5708, -1.5708, -1.5708, 1.3504]
  home_yaw: 0.0        # TCP pointing down, the finger stroke along world y
mount:
  hand: ../hands/tactile_gripper/hand.yaml
  body: flange
  excludes: [wrist_2_link]
workspace:
  x: [0.40, 0.70]
  y: [-0.35, 0.35]
  max_height: 0.25
