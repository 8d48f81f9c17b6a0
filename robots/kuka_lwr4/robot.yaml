# yaml-language-server: $schema=../../schemas/robot.schema.json
# What secrun needs to know about the KUKA LWR IV and its tactile gripper beside the model (README.md
# gives the source of every number; tests/robots checks each name and number below against the model).
name: kuka_lwr4
description: >-
  KUKA LWR IV / LWR 4+ seven-axis arm (CentroEPiaggio/kuka-lwr kinematics, kuka-isir/rtt_lwr inertials)
  with a two-finger parallel-jaw gripper whose pads carry one touch sensor each.
model: lwr4.xml
scene: scene.xml
camera: scene_camera
arm:
  base: base
  joints: [joint_a1, joint_a2, joint_e1, joint_a3, joint_a4, joint_a5, joint_a6]
  actuators: [motor_a1, motor_a2, motor_e1, motor_a3, motor_a4, motor_a5, motor_a6]
  # CentroEPiaggio/kuka-lwr joint_limits.yaml (110, 110, 128, 128, 204, 184, 184 deg/s).
  velocity_limits: [1.9199, 1.9199, 2.2340, 2.2340, 3.5605, 3.2114, 3.2114]
  # (0, -30, 0, 90, 0, -60, 0) deg: a table-top pick pose, every joint at least 30 deg from its limit.
  home: [0.0, -0.5236, 0.0, 1.5708, 0.0, -1.0472, 0.0]
  home_yaw: 0.0        # TCP pointing down, the finger stroke along world y
  # A2, A3 and A5 pitch; negating them (A1 turned half round) mirrors the arm through the A1 axis.
  mirror: [1, 3, 5]
  reach:
    shoulder: link_2   # its origin lies on A2
    elbow: joint_a3    # 120 deg: the wrist stays 0.395 m from the shoulder
    wrist: link_6      # its origin lies on A5
# The tactile gripper, at the flange face; the last wrist link's neighbour link_6 touches its adapter.
mount:
  hand: ../hands/tactile_gripper/hand.yaml
  body: flange
  excludes: [link_6]
# x starts at 0.40: a top grasp nearer the base folds the elbow (A3, 120 deg) past its limit. Above the
# far corners the stretched arm (0.79 m) ends the reach at about 0.2 m height; tests/sim/test_ik.py
# measures it.
workspace:
  x: [0.40, 0.70]
  y: [-0.35, 0.35]
  max_height: 0.25
