<!-- A tactile parallel-jaw gripper: two fingers on slides, a pad with a touch sensor on each, a wrist
     force/torque sensor at its mount plane. Every number and its source: README.md. An arm carries it by
     attaching the body "gripper" at its flange (the arm's description names the flange body); secrun does
     that for MuJoCo (MjSpec attach) and for Pinocchio (appendModel), so this file never uses <include>. -->
<mujoco model="tactile_gripper">
  <compiler angle="radian" autolimits="true"/>

  <option timestep="0.001" integrator="implicitfast" cone="elliptic" impratio="10"/>

  <default>
    <default class="tactile_gripper">
      <default class="gripper_visual">
        <geom contype="0" conaffinity="0" group="2" density="0"/>
      </default>
      <default class="gripper_collision">
        <geom group="3" density="0" rgba="0.3 0.6 0.9 0.4"/>
      </default>
      <default class="finger">
        <joint type="slide" range="0 0.05" armature="0.01" damping="5" actuatorfrcrange="-60 60"/>
        <default class="pad">
          <!-- priority 1: the pad's friction wins over the object's (element-wise max otherwise). -->
          <geom type="box" group="3" priority="1" condim="4" friction="1.0 0.02 0.0001"
                solref="0.004 1" solimp="0.95 0.99 0.001" density="0" rgba="0.15 0.15 0.15 1"/>
        </default>
      </default>
    </default>
  </default>

  <worldbody>
    <!-- Its body origin is the flange face; the wrist F/T site is the mount plane, so the force/torque
         sensors measure what the flange applies to the whole gripper. -->
    <body name="gripper" childclass="tactile_gripper">
      <inertial pos="0 0 0.04" mass="0.6" diaginertia="0.0012 0.0005 0.0011"/>
      <site name="wrist_ft" size="0.01" group="4" rgba="0 1 0 1"/>
      <geom name="adapter_visual" class="gripper_visual" type="cylinder" size="0.04 0.01" pos="0 0 0.01"
            rgba="0.3 0.3 0.3 1"/>
      <geom name="adapter_collision" class="gripper_collision" type="cylinder" size="0.04 0.01"
            pos="0 0 0.01"/>
      <geom name="palm_visual" class="gripper_visual" type="box" size="0.03 0.075 0.02" pos="0 0 0.04"
            rgba="0.2 0.2 0.2 1"/>
      <geom name="palm_collision" class="gripper_collision" type="box" size="0.03 0.075 0.02"
            pos="0 0 0.04"/>
      <!-- The point between the pad centres, z along the approach direction. -->
      <site name="tcp" pos="0 0 0.13" size="0.005" rgba="1 1 0 1" group="4"/>
      <!-- Fingers slide along +y (left) and -y (right); joint value = pad face distance from the tcp
           plane, so the opening between the pads is the sum of both. -->
      <body name="left_finger" pos="0 0 0.06">
        <inertial pos="0 0.012 0.045" mass="0.05" diaginertia="2e-5 2e-5 5e-6"/>
        <joint name="left_finger_joint" class="finger" axis="0 1 0"/>
        <geom name="left_finger_visual" class="gripper_visual" type="box" size="0.01 0.006 0.045"
              pos="0 0.012 0.045" rgba="0.6 0.6 0.6 1"/>
        <geom name="left_finger_collision" class="gripper_collision" type="box" size="0.01 0.006 0.045"
              pos="0 0.012 0.045"/>
        <body name="left_pad" pos="0 0.003 0.07">
          <geom name="left_pad" class="pad" size="0.01 0.003 0.02"/>
          <site name="left_touch" type="box" size="0.011 0.0045 0.021" group="4" rgba="1 0 0 0.3"/>
        </body>
      </body>
      <body name="right_finger" pos="0 0 0.06">
        <inertial pos="0 -0.012 0.045" mass="0.05" diaginertia="2e-5 2e-5 5e-6"/>
        <joint name="right_finger_joint" class="finger" axis="0 -1 0"/>
        <geom name="right_finger_visual" class="gripper_visual" type="box" size="0.01 0.006 0.045"
              pos="0 -0.012 0.045" rgba="0.6 0.6 0.6 1"/>
        <geom name="right_finger_collision" class="gripper_collision" type="box" size="0.01 0.006 0.045"
              pos="0 -0.012 0.045"/>
        <body name="right_pad" pos="0 -0.003 0.07">
          <geom name="right_pad" class="pad" size="0.01 0.003 0.02"/>
          <site name="right_touch" type="box" size="0.011 0.0045 0.021" group="4" rgba="1 0 0 0.3"/>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <!-- The fingers and the pads meet when the gripper closes on nothing (it must read 0 N then). -->
    <exclude body1="left_finger" body2="right_finger"/>
    <exclude body1="left_pad" body2="right_pad"/>
  </contact>

  <tendon>
    <!-- Length = opening between the pads [m]. -->
    <fixed name="opening">
      <joint joint="left_finger_joint" coef="1"/>
      <joint joint="right_finger_joint" coef="1"/>
    </fixed>
  </tendon>

  <equality>
    <!-- The coupling: the right finger mirrors the left, so one actuator drives both. -->
    <joint name="finger_coupling" joint1="left_finger_joint" joint2="right_finger_joint" polycoef="0 1 0 0 0"
           solref="0.005 1"/>
  </equality>

  <actuator>
    <!-- ctrl = commanded opening [m]; the force limit on the tendon is the grip force on each pad [N]. -->
    <general name="gripper" tendon="opening" ctrlrange="0 0.1" forcerange="-30 30"
             gaintype="fixed" gainprm="1000" biastype="affine" biasprm="0 -1000 -20"/>
  </actuator>

  <sensor>
    <touch name="left_touch" site="left_touch"/>
    <touch name="right_touch" site="right_touch"/>
    <force name="wrist_force" site="wrist_ft"/>
    <torque name="wrist_torque" site="wrist_ft"/>
  </sensor>
</mujoco>
