# yaml-language-server: $schema=../../../schemas/hand.schema.json
# What secrun needs to know about the Franka hand beside its model (README.md gives the source of every
# number; tests/robots checks each name and number below against hand.xml on every arm that carries it).
name: franka_hand
description: >-
  Franka Emika's parallel hand (franka_description kinematics and masses): two fingers of 0.04 m stroke
  each, with a touch sensor on each rubber tip and a six-axis force/torque sensor at its mount plane.
model: hand.xml
kind: parallel
body: panda_hand
tcp: hand_tcp
fingers: [panda_finger_joint1, panda_finger_joint2]
actuator: hand_grip
left: {geom: left_tip, touch: left_tip_touch, bodies: [panda_leftfinger]}
right: {geom: right_tip, touch: right_tip_touch, bodies: [panda_rightfinger]}
max_opening: 0.08      # both finger joints at their 0.04 m limit
home_opening: 0.07     # 0.035 m each: open for a grasp, 5 mm short of the stops
pad_below_tcp: 0.0095  # the tip's lower end: its centre 0.25 mm past the TCP plane, 18.5 mm tall
palm_above_tcp: 0.0378 # the palm box ends 65.6 mm out from the flange, the TCP is at 103.4 mm
pad_half_width: 0.00875
pad_thickness: 0.0152
footprint: [0.02, 0.1025]  # the hand's half depth and half width
bounds: [0.02, 0.1025, 0.06]
wrist: {site: hand_ft, force: hand_force, torque: hand_torque}
