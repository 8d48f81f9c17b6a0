# yaml-language-server: $schema=../../schemas/robot.schema.json
# What secrun needs to know about the KUKA LWR IV and its tactile gripper beside the model (README.md
# gives the source of every number; tests/robots checks each name and number below against lwr4.xml).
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
  tcp: tcp
  home: home
  home_yaw: 0.0        # TCP pointing down, the finger stroke along world y
  # A2, A3 and A5 pitch; negating them (A1 turned half round) mirrors the arm through the A1 axis.
  mirror: [1, 3, 5]
  reach:
    shoulder: link_2   # its origin lies on A2
    elbow: joint_a3    # 120 deg: the wrist stays 0.395 m from the shoulder
    wrist: link_6      # its origin lies on A5
hand:
  kind: parallel
  body: gripper
  fingers: [left_finger, right_finger]
  actuator: gripper
  left: {geom: left_pad, touch: left_touch, bodies: [left_finger, left_pad]}
  right: {geom: right_pad, touch: right_touch, bodies: [right_finger, right_pad]}
  max_opening: 0.10      # both finger joints at their 0.05 m limit
  home_opening: 0.09     # the home keyframe's fingers, 0.045 m each
  pad_below_tcp: 0.02    # pads 4 cm tall, centred on the TCP plane
  pad_half_width: 0.01
  pad_thickness: 0.006
  footprint: [0.04, 0.08]  # the palm's half length; the open fingers' half span with their pads
  bounds: [0.03, 0.075, 0.075]
wrist:
  site: wrist_ft
  force: wrist_force
  torque: wrist_torque
# x starts at 0.40: a top grasp nearer the base folds the elbow (A3, 120 deg) past its limit. Above the
# far corners the stretched arm (0.79 m) ends the reach at about 0.2 m height; tests/test_ik.py measures it.
workspace:
  x: [0.40, 0.70]
  y: [-0.35, 0.35]
  max_height: 0.25
