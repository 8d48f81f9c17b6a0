# yaml-language-server: $schema=../../../schemas/hand.schema.json
# What secrun needs to know about the tactile gripper beside its model (README.md gives the source of
# every number; tests/robots checks each name and number below against gripper.xml on every arm).
name: tactile_gripper
description: >-
  Two-finger parallel-jaw gripper on slides (0.10 m stroke, 30 N per pad), one touch sensor per pad and a
  six-axis force/torque sensor at its mount plane.
model: gripper.xml
kind: parallel
body: gripper
tcp: tcp
fingers: [left_finger_joint, right_finger_joint]
actuator: gripper
left: {geom: left_pad, touch: left_touch, bodies: [left_finger, left_pad]}
right: {geom: right_pad, touch: right_touch, bodies: [right_finger, right_pad]}
max_opening: 0.10      # both finger joints at their 0.05 m limit
home_opening: 0.09     # 0.045 m each: open for a grasp, 5 mm short of the stops
pad_below_tcp: 0.02    # pads 4 cm tall, centred on the TCP plane
palm_above_tcp: 0.07   # the palm ends 6 cm out from the flange, the TCP is at 13 cm
pad_half_width: 0.01
pad_thickness: 0.006
footprint: [0.04, 0.08]  # the palm's half length; the open fingers' half span with their pads
bounds: [0.03, 0.075, 0.075]
wrist: {site: wrist_ft, force: wrist_force, torque: wrist_torque}
