<!-- KUKA LWR IV (LWR 4+) with a tactile parallel-jaw gripper. Every number and its source: README.md.
     This file is the one source of truth for the robot: MuJoCo loads it (through scene.xml) and
     Pinocchio's buildModelFromMJCF reads it directly, so it must never use <include>. -->
<mujoco model="kuka_lwr4">
  <compiler angle="radian" autolimits="true"/>

  <option timestep="0.001" integrator="implicitfast" cone="elliptic" impratio="10"/>

  <default>
    <default class="lwr4">
      <!-- armature and damping: menagerie Panda values (MENAG), they stabilise the light wrist. -->
      <joint armature="0.1" damping="1"/>
      <!-- Joint impedance in C: force = K*ctrl - K*q - D*qdot; the controller puts q_ref + g(q)/K in ctrl. -->
      <general gaintype="fixed" biastype="affine" ctrllimited="false"/>
      <default class="visual">
        <geom type="capsule" contype="0" conaffinity="0" group="2" density="0" rgba="0.95 0.55 0.1 1"/>
      </default>
      <default class="collision">
        <geom type="capsule" group="3" density="0" rgba="0.3 0.6 0.9 0.4"/>
      </default>
      <default class="a1a2">
        <joint range="-2.9671 2.9671" actuatorfrcrange="-176 176"/>
        <general gainprm="2000" biasprm="0 -2000 -200" forcerange="-176 176"/>
      </default>
      <default class="e1a3">
        <joint range="-2.9671 2.9671" actuatorfrcrange="-100 100"/>
        <general gainprm="1500" biasprm="0 -1500 -120" forcerange="-100 100"/>
      </default>
      <default class="a4">
        <joint range="-2.9671 2.9671" actuatorfrcrange="-100 100"/>
        <general gainprm="1000" biasprm="0 -1000 -60" forcerange="-100 100"/>
      </default>
      <default class="a5a6">
        <joint range="-2.9671 2.9671" actuatorfrcrange="-38 38"/>
        <general gainprm="500" biasprm="0 -500 -30" forcerange="-38 38"/>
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
    <body name="base" childclass="lwr4">
      <inertial pos="0 0 0.048" mass="1.21" diaginertia="0.0035 0.0035 0.0039"/>
      <geom name="base_visual" class="visual" type="cylinder" size="0.081 0.051" pos="0 0 0.051"/>
      <geom name="base_collision" class="collision" type="cylinder" size="0.081 0.051" pos="0 0 0.051"/>
      <body name="link_1" pos="0 0 0.11">
        <inertial pos="0 0.0233 0.1102" mass="2.3034" fullinertia="0.01561 0.01535 0.00441 0 0 0.00319"/>
        <joint name="joint_a1" class="a1a2" axis="0 0 1"/>
        <geom name="link_1_visual" class="visual" size="0.06" fromto="0 -0.01 -0.01 0 0.04 0.22"/>
        <geom name="link_1_collision" class="collision" size="0.066" fromto="0 -0.01 -0.01 0 0.04 0.22"/>
        <body name="link_2" pos="0 0 0.2005">
          <inertial pos="0 -0.0327 0.0737" mass="2.3034" fullinertia="0.01423 0.01413 0.00425 0 0 0.00228"/>
          <joint name="joint_a2" class="a1a2" axis="0 -1 0" range="-2.0944 2.0944"/>
          <geom name="link_2_visual" class="visual" size="0.06" fromto="0 -0.03 0 0 0 0.18"
                rgba="0.9 0.9 0.9 1"/>
          <geom name="link_2_collision" class="collision" size="0.066" fromto="0 -0.03 0 0 0 0.18"/>
          <body name="link_3" pos="0 0 0.2">
            <inertial pos="0 -0.0233 0.1097" mass="2.3034" fullinertia="0.01561 0.01535 0.00441 0 0 -0.00319"/>
            <joint name="joint_e1" class="e1a3" axis="0 0 1"/>
            <geom name="link_3_visual" class="visual" size="0.06" fromto="0 0.01 -0.01 0 -0.04 0.22"/>
            <geom name="link_3_collision" class="collision" size="0.066" fromto="0 0.01 -0.01 0 -0.04 0.22"/>
            <body name="link_4" pos="0 0 0.2">
              <inertial pos="0 0.0327 0.0737" mass="2.3034" fullinertia="0.01423 0.01413 0.00425 0 0 -0.00228"/>
              <joint name="joint_a3" class="e1a3" axis="0 1 0" range="-2.0944 2.0944"/>
              <geom name="link_4_visual" class="visual" size="0.06" fromto="0 0.03 0 0 0 0.18"
                    rgba="0.9 0.9 0.9 1"/>
              <geom name="link_4_collision" class="collision" size="0.066" fromto="0 0.03 0 0 0 0.18"/>
              <body name="link_5" pos="0 0 0.2">
                <inertial pos="0 0.0208 0.0777" mass="1.6006" fullinertia="0.00881 0.00814 0.0036 0 0 0.00261"/>
                <joint name="joint_a4" class="a4" axis="0 0 1"/>
                <geom name="link_5_visual" class="visual" size="0.057" fromto="0 -0.01 -0.01 0 0.05 0.19"/>
                <geom name="link_5_collision" class="collision" size="0.063" fromto="0 -0.01 -0.01 0 0.05 0.19"/>
                <body name="link_6" pos="0 0 0.19">
                  <inertial pos="0 -0.0045 -0.003" mass="1.493" diaginertia="0.00299 0.003 0.00324"/>
                  <joint name="joint_a5" class="a5a6" axis="0 -1 0" range="-2.0944 2.0944"/>
                  <geom name="link_6_visual" class="visual" type="sphere" size="0.071" pos="0 -0.005 0"
                        rgba="0.9 0.9 0.9 1"/>
                  <geom name="link_6_collision" class="collision" type="sphere" size="0.078" pos="0 -0.005 0"/>
                  <body name="link_7" pos="0 0 0.078">
                    <inertial pos="0 0 -0.0158" mass="0.1087" diaginertia="4.2e-5 4.2e-5 7e-5"/>
                    <joint name="joint_a6" class="a5a6" axis="0 0 1"/>
                    <geom name="link_7_visual" class="visual" type="cylinder" size="0.04 0.0155"
                          pos="0 0 -0.0155" rgba="0.3 0.3 0.3 1"/>
                    <geom name="link_7_collision" class="collision" type="cylinder" size="0.04 0.0155"
                          pos="0 0 -0.0155"/>
                    <!-- The flange face (z = 0 of link_7); menagerie's attachment convention. -->
                    <site name="attachment_site" size="0.005" rgba="1 0 0 1" group="4"/>

                    <!-- Gripper: its body origin is the flange face; the wrist F/T site is the mount plane, so
                         the force/torque sensors measure what the flange applies to the whole gripper. -->
                    <body name="gripper">
                      <inertial pos="0 0 0.04" mass="0.6" diaginertia="0.0012 0.0005 0.0011"/>
                      <site name="wrist_ft" size="0.01" group="4" rgba="0 1 0 1"/>
                      <geom name="adapter_visual" class="visual" type="cylinder" size="0.04 0.01" pos="0 0 0.01"
                            rgba="0.3 0.3 0.3 1"/>
                      <geom name="adapter_collision" class="collision" type="cylinder" size="0.04 0.01"
                            pos="0 0 0.01"/>
                      <geom name="palm_visual" class="visual" type="box" size="0.03 0.075 0.02" pos="0 0 0.04"
                            rgba="0.2 0.2 0.2 1"/>
                      <geom name="palm_collision" class="collision" type="box" size="0.03 0.075 0.02"
                            pos="0 0 0.04"/>
                      <!-- The point between the pad centres, z along the approach direction. -->
                      <site name="tcp" pos="0 0 0.13" size="0.005" rgba="1 1 0 1" group="4"/>
                      <!-- Fingers slide along +y (left) and -y (right); joint value = pad face distance from
                           the tcp plane, so the opening between the pads is the sum of both. -->
                      <body name="left_finger" pos="0 0 0.06">
                        <inertial pos="0 0.012 0.045" mass="0.05" diaginertia="2e-5 2e-5 5e-6"/>
                        <joint name="left_finger" class="finger" axis="0 1 0"/>
                        <geom name="left_finger_visual" class="visual" type="box" size="0.01 0.006 0.045"
                              pos="0 0.012 0.045" rgba="0.6 0.6 0.6 1"/>
                        <geom name="left_finger_collision" class="collision" type="box" size="0.01 0.006 0.045"
                              pos="0 0.012 0.045"/>
                        <body name="left_pad" pos="0 0.003 0.07">
                          <geom name="left_pad" class="pad" size="0.01 0.003 0.02"/>
                          <site name="left_touch" type="box" size="0.011 0.0045 0.021" group="4"
                                rgba="1 0 0 0.3"/>
                        </body>
                      </body>
                      <body name="right_finger" pos="0 0 0.06">
                        <inertial pos="0 -0.012 0.045" mass="0.05" diaginertia="2e-5 2e-5 5e-6"/>
                        <joint name="right_finger" class="finger" axis="0 -1 0"/>
                        <geom name="right_finger_visual" class="visual" type="box" size="0.01 0.006 0.045"
                              pos="0 -0.012 0.045" rgba="0.6 0.6 0.6 1"/>
                        <geom name="right_finger_collision" class="collision" type="box" size="0.01 0.006 0.045"
                              pos="0 -0.012 0.045"/>
                        <body name="right_pad" pos="0 -0.003 0.07">
                          <geom name="right_pad" class="pad" size="0.01 0.003 0.02"/>
                          <site name="right_touch" type="box" size="0.011 0.0045 0.021" group="4"
                                rgba="1 0 0 0.3"/>
                        </body>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <!-- Neighbours that touch by construction, and the two pads (closing on nothing must read 0 N). -->
    <!-- base is welded to the world, so MuJoCo's parent-child filter does not cover base-link_1. -->
    <exclude body1="base" body2="link_1"/>
    <exclude body1="base" body2="link_2"/>
    <exclude body1="link_5" body2="link_7"/>
    <exclude body1="link_6" body2="gripper"/>
    <exclude body1="left_finger" body2="right_finger"/>
    <exclude body1="left_pad" body2="right_pad"/>
  </contact>

  <tendon>
    <!-- Length = opening between the pads [m]. -->
    <fixed name="opening">
      <joint joint="left_finger" coef="1"/>
      <joint joint="right_finger" coef="1"/>
    </fixed>
  </tendon>

  <equality>
    <!-- The coupling: the right finger mirrors the left, so one actuator drives both. -->
    <joint name="finger_coupling" joint1="left_finger" joint2="right_finger" polycoef="0 1 0 0 0"
           solref="0.005 1"/>
  </equality>

  <actuator>
    <general name="motor_a1" class="a1a2" joint="joint_a1"/>
    <general name="motor_a2" class="a1a2" joint="joint_a2"/>
    <general name="motor_e1" class="e1a3" joint="joint_e1"/>
    <general name="motor_a3" class="e1a3" joint="joint_a3"/>
    <general name="motor_a4" class="a4" joint="joint_a4"/>
    <general name="motor_a5" class="a5a6" joint="joint_a5"/>
    <general name="motor_a6" class="a5a6" joint="joint_a6"/>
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

  <keyframe>
    <!-- Table-top pick pose, gripper open 0.09 m. ctrl holds q without gravity. -->
    <key name="home" qpos="0 -0.5236 0 1.5708 0 -1.0472 0 0.045 0.045"
         ctrl="0 -0.5236 0 1.5708 0 -1.0472 0 0.09"/>
  </keyframe>
</mujoco>
