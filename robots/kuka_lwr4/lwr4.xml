<!-- KUKA LWR IV (LWR 4+) arm. Every number and its source: README.md. This file is the one source of truth
     for the arm: MuJoCo loads it (through scene.xml) and Pinocchio's buildModelFromMJCF reads it directly,
     so it must never use <include>. It carries the tactile gripper (robots/hands/tactile_gripper) at the
     body "flange"; secrun attaches it, and adds the home keyframe, as robot.yaml says. -->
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

                    <!-- The flange: a hand's root body goes at this frame (the flange face, z out). -->
                    <body name="flange"/>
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
    <!-- Neighbours that touch by construction (the hand's own: robot.yaml, mount.excludes). -->
    <!-- base is welded to the world, so MuJoCo's parent-child filter does not cover base-link_1. -->
    <exclude body1="base" body2="link_1"/>
    <exclude body1="base" body2="link_2"/>
    <exclude body1="link_5" body2="link_7"/>
  </contact>

  <actuator>
    <general name="motor_a1" class="a1a2" joint="joint_a1"/>
    <general name="motor_a2" class="a1a2" joint="joint_a2"/>
    <general name="motor_e1" class="e1a3" joint="joint_e1"/>
    <general name="motor_a3" class="e1a3" joint="joint_a3"/>
    <general name="motor_a4" class="a4" joint="joint_a4"/>
    <general name="motor_a5" class="a5a6" joint="joint_a5"/>
    <general name="motor_a6" class="a5a6" joint="joint_a6"/>
  </actuator>

</mujoco>
