<!-- The Franka hand (Franka Emika), with a touch sensor on each finger's rubber tip and a six-axis
     force/torque sensor at its mount plane, as secrun's tactile gripper has. Every number and its source:
     README.md. An arm carries it by attaching the body "panda_hand" at its flange; secrun does that for
     MuJoCo (MjSpec attach) and for Pinocchio (appendModel), so this file never uses <include>. -->
<mujoco model="franka_hand">
  <compiler angle="radian" autolimits="true"/>

  <option timestep="0.001" integrator="implicitfast" cone="elliptic" impratio="10"/>

  <default>
    <default class="franka_hand">
      <default class="franka_visual">
        <geom contype="0" conaffinity="0" group="2" density="0" rgba="0.95 0.95 0.95 1"/>
      </default>
      <default class="franka_collision">
        <geom group="3" density="0" rgba="0.3 0.6 0.9 0.4"/>
      </default>
      <default class="franka_finger">
        <joint type="slide" range="0 0.04" armature="0.01" damping="5" actuatorfrcrange="-100 100"/>
        <default class="franka_tip">
          <!-- priority 1: the tip's friction wins over the object's (element-wise max otherwise). -->
          <geom type="box" group="3" priority="1" condim="4" friction="1.0 0.02 0.0001"
                solref="0.004 1" solimp="0.95 0.99 0.001" density="0" rgba="0.15 0.15 0.15 1"/>
        </default>
      </default>
    </default>
  </default>

  <worldbody>
    <!-- Its origin is the flange face (panda_hand of franka_description); z out, the fingers along y. -->
    <body name="panda_hand" childclass="franka_hand">
      <inertial pos="-0.01 0 0.03" mass="0.73" diaginertia="0.001 0.0025 0.0017"/>
      <site name="hand_ft" size="0.01" group="4" rgba="0 1 0 1"/>
      <geom name="hand_visual" class="franka_visual" type="box" size="0.02 0.1025 0.0328" pos="0 0 0.0328"/>
      <geom name="hand_collision" class="franka_collision" type="box" size="0.02 0.1025 0.0328"
            pos="0 0 0.0328"/>
      <!-- The point between the rubber tips' centres, z along the approach direction (panda_hand_tcp). -->
      <site name="hand_tcp" pos="0 0 0.1034" size="0.005" rgba="1 1 0 1" group="4"/>
      <!-- Each finger slides along +y (left) or -y (right) from the centre plane; at 0 the tips meet, so
           the joint value is the tip face's distance from the TCP plane and the opening is the sum. -->
      <body name="panda_leftfinger" pos="0 0 0.0584">
        <inertial pos="0 0.0076 0.0307" mass="0.015" diaginertia="2.375e-6 2.375e-6 7.5e-7"/>
        <joint name="panda_finger_joint1" class="franka_finger" axis="0 1 0"/>
        <geom name="left_sledge_visual" class="franka_visual" type="box" size="0.011 0.0075 0.01"
              pos="0 0.0185 0.011"/>
        <geom name="left_sledge" class="franka_collision" type="box" size="0.011 0.0075 0.01"
              pos="0 0.0185 0.011"/>
        <geom name="left_diagonal" class="franka_collision" type="box" size="0.00875 0.0035 0.01175"
              pos="0 0.0159 0.02835" euler="0.5235987755982988 0 0"/>
        <geom name="left_tip" class="franka_tip" size="0.00875 0.0076 0.00925" pos="0 0.00758 0.04525"/>
        <site name="left_tip_touch" type="box" size="0.01 0.009 0.0105" pos="0 0.00758 0.04525" group="4"
              rgba="1 0 0 0.3"/>
      </body>
      <body name="panda_rightfinger" pos="0 0 0.0584">
        <inertial pos="0 -0.0076 0.0307" mass="0.015" diaginertia="2.375e-6 2.375e-6 7.5e-7"/>
        <joint name="panda_finger_joint2" class="franka_finger" axis="0 -1 0"/>
        <geom name="right_sledge_visual" class="franka_visual" type="box" size="0.011 0.0075 0.01"
              pos="0 -0.0185 0.011"/>
        <geom name="right_sledge" class="franka_collision" type="box" size="0.011 0.0075 0.01"
              pos="0 -0.0185 0.011"/>
        <geom name="right_diagonal" class="franka_collision" type="box" size="0.00875 0.0035 0.01175"
              pos="0 -0.0159 0.02835" euler="-0.5235987755982988 0 0"/>
        <geom name="right_tip" class="franka_tip" size="0.00875 0.0076 0.00925" pos="0 -0.00758 0.04525"/>
        <site name="right_tip_touch" type="box" size="0.01 0.009 0.0105" pos="0 -0.00758 0.04525" group="4"
              rgba="1 0 0 0.3"/>
      </body>
    </body>
  </worldbody>

  <contact>
    <!-- The fingers meet when the hand closes on nothing (it must read 0 N then). -->
    <exclude body1="panda_leftfinger" body2="panda_rightfinger"/>
  </contact>

  <tendon>
    <!-- Length = opening between the tips [m]. -->
    <fixed name="hand_opening">
      <joint joint="panda_finger_joint1" coef="1"/>
      <joint joint="panda_finger_joint2" coef="1"/>
    </fixed>
  </tendon>

  <equality>
    <!-- The coupling: the right finger mirrors the left (the URDF's mimic), one actuator drives both. -->
    <joint name="hand_coupling" joint1="panda_finger_joint1" joint2="panda_finger_joint2" polycoef="0 1 0 0 0"
           solref="0.005 1"/>
  </equality>

  <actuator>
    <!-- ctrl = commanded opening [m]; the force limit on the tendon is the grip force on each tip [N]. -->
    <general name="hand_grip" tendon="hand_opening" ctrlrange="0 0.08" forcerange="-70 70"
             gaintype="fixed" gainprm="1000" biastype="affine" biasprm="0 -1000 -20"/>
  </actuator>

  <sensor>
    <touch name="left_tip_touch" site="left_tip_touch"/>
    <touch name="right_tip_touch" site="right_tip_touch"/>
    <force name="hand_force" site="hand_ft"/>
    <torque name="hand_torque" site="hand_ft"/>
  </sensor>
</mujoco>
