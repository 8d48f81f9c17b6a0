<!-- Franka Emika Panda arm. Every number and its source: README.md. This file is the one source of truth
     for the arm: MuJoCo loads it (through scene.xml) and Pinocchio's buildModelFromMJCF reads it directly,
     so it must never use <include>. It carries the Franka hand (robots/hands/franka_hand) at the body
     "flange" (franka_description's panda_link8 turned -45 deg about z, where panda_hand sits); secrun
     attaches it, and adds the home keyframe, as robot.yaml says. Frames and joint origins are those of
     franka_description's URDF. -->
<mujoco model="panda">
  <compiler angle="radian" autolimits="true"/>

  <option timestep="0.001" integrator="implicitfast" cone="elliptic" impratio="10"/>

  <default>
    <default class="panda">
      <!-- armature and damping as on the LWR (menagerie's Panda values); the URDF has none. -->
      <joint armature="0.1" damping="1"/>
      <!-- Joint impedance in C: force = K*ctrl - K*q - D*qdot; the controller puts q_ref + g(q)/K in ctrl. -->
      <general gaintype="fixed" biastype="affine" ctrllimited="false"/>
      <default class="panda_visual">
        <geom type="capsule" contype="0" conaffinity="0" group="2" density="0" rgba="0.95 0.95 0.95 1"/>
      </default>
      <default class="panda_collision">
        <geom type="capsule" group="3" density="0" rgba="0.3 0.6 0.9 0.4"/>
      </default>
      <default class="big">
        <joint actuatorfrcrange="-87 87"/>
        <general gainprm="2000" biasprm="0 -2000 -200" forcerange="-87 87"/>
      </default>
      <default class="small">
        <joint actuatorfrcrange="-12 12"/>
        <general gainprm="500" biasprm="0 -500 -30" forcerange="-12 12"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="panda_link0" childclass="panda">
      <inertial pos="-0.041018 -0.00014 0.049974" mass="0.629769"
                fullinertia="0.00315 0.00388 0.004285 8.2904e-07 0.00015 8.2299e-06"/>
      <geom name="link0_visual" class="panda_visual" type="cylinder" size="0.07 0.07" pos="-0.02 0 0.07"
            rgba="0.3 0.3 0.3 1"/>
      <geom name="link0_collision" class="panda_collision" type="cylinder" size="0.07 0.07" pos="-0.02 0 0.07"/>
      <body name="panda_link1" pos="0 0 0.333">
        <inertial pos="0.003875 0.002081 -0.04762" mass="4.970684"
                  fullinertia="0.70337 0.70661 0.009117 -0.000139 0.006772 0.019169"/>
        <joint name="panda_joint1" class="big" axis="0 0 1" range="-2.8973 2.8973"/>
        <geom name="link1_visual" class="panda_visual" size="0.06" fromto="0 0 -0.18 0 0 -0.06"/>
        <geom name="link1_collision" class="panda_collision" size="0.06" fromto="0 0 -0.18 0 0 -0.06"/>
        <body name="panda_link2" quat="0.7071067811865476 -0.7071067811865476 0 0">
          <inertial pos="-0.003141 -0.02872 0.003495" mass="0.646926"
                    fullinertia="0.007962 0.02811 0.025995 -0.003925 0.010254 0.000704"/>
          <joint name="panda_joint2" class="big" axis="0 0 1" range="-1.7628 1.7628"/>
          <geom name="link2_visual" class="panda_visual" size="0.06" fromto="0 0 -0.06 0 0 0.06"/>
          <geom name="link2_collision" class="panda_collision" size="0.06" fromto="0 0 -0.06 0 0 0.06"/>
          <geom name="upper_arm_visual" class="panda_visual" size="0.055" fromto="0 -0.07 0 0 -0.2 0"/>
          <geom name="upper_arm_collision" class="panda_collision" size="0.055" fromto="0 -0.07 0 0 -0.2 0"/>
          <body name="panda_link3" pos="0 -0.316 0" quat="0.7071067811865476 0.7071067811865476 0 0">
            <inertial pos="0.027518 0.039252 -0.066502" mass="3.228604"
                      fullinertia="0.037242 0.036155 0.01083 -0.004761 -0.011396 -0.012805"/>
            <joint name="panda_joint3" class="big" axis="0 0 1" range="-2.8973 2.8973"/>
            <geom name="link3_visual" class="panda_visual" size="0.055" fromto="0 0 -0.1 0 0 -0.02"/>
            <geom name="link3_collision" class="panda_collision" size="0.055" fromto="0 0 -0.1 0 0 -0.02"/>
            <body name="panda_link4" pos="0.0825 0 0" quat="0.7071067811865476 0.7071067811865476 0 0">
              <inertial pos="-0.05317 0.104419 0.027454" mass="3.587895"
                        fullinertia="0.025853 0.019552 0.028323 0.007796 -0.001332 0.008641"/>
              <joint name="panda_joint4" class="big" axis="0 0 1" range="-3.0718 -0.0698"/>
              <geom name="link4_visual" class="panda_visual" size="0.055" fromto="0 0 -0.055 0 0 0.055"/>
              <geom name="link4_collision" class="panda_collision" size="0.055" fromto="0 0 -0.055 0 0 0.055"/>
              <body name="panda_link5" pos="-0.0825 0.384 0" quat="0.7071067811865476 -0.7071067811865476 0 0">
                <inertial pos="-0.011953 0.041065 -0.038437" mass="1.225946"
                          fullinertia="0.035549 0.029474 0.008627 -0.002117 -0.004037 0.000229"/>
                <joint name="panda_joint5" class="small" axis="0 0 1" range="-2.8973 2.8973"/>
                <geom name="forearm_visual" class="panda_visual" size="0.045" fromto="0 0 -0.26 0 0 -0.08"/>
                <geom name="forearm_collision" class="panda_collision" size="0.045" fromto="0 0 -0.26 0 0 -0.08"/>
                <body name="panda_link6" quat="0.7071067811865476 0.7071067811865476 0 0">
                  <inertial pos="0.060149 -0.014117 -0.010517" mass="1.666555"
                            fullinertia="0.001964 0.004354 0.005433 0.000109 -0.001158 0.000341"/>
                  <joint name="panda_joint6" class="small" axis="0 0 1" range="-0.0175 3.7525"/>
                  <geom name="link6_visual" class="panda_visual" size="0.045" fromto="0 0 -0.04 0 0 0.04"/>
                  <geom name="link6_collision" class="panda_collision" size="0.045" fromto="0 0 -0.04 0 0 0.04"/>
                  <body name="panda_link7" pos="0.088 0 0" quat="0.7071067811865476 0.7071067811865476 0 0">
                    <inertial pos="0.010517 -0.004252 0.061597" mass="0.735522"
                              fullinertia="0.012516 0.010027 0.004815 -0.000428 -0.001196 -0.000741"/>
                    <joint name="panda_joint7" class="small" axis="0 0 1" range="-2.8973 2.8973"/>
                    <geom name="link7_visual" class="panda_visual" type="cylinder" size="0.045 0.035"
                          pos="0 0 0.07" rgba="0.3 0.3 0.3 1"/>
                    <geom name="link7_collision" class="panda_collision" type="cylinder" size="0.045 0.035"
                          pos="0 0 0.07"/>
                    <!-- panda_link8 (0.107 along z) turned -45 deg about z: where panda_hand sits. -->
                    <body name="flange" pos="0 0 0.107" quat="0.9238795325112867 0 0 -0.3826834323650898"/>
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
    <!-- Neighbours that touch by construction; panda_link0 is welded to the world, so MuJoCo's
         parent-child filter does not cover link0-link1. -->
    <exclude body1="panda_link0" body2="panda_link1"/>
    <exclude body1="panda_link0" body2="panda_link2"/>
    <exclude body1="panda_link1" body2="panda_link3"/>
    <exclude body1="panda_link2" body2="panda_link4"/>
    <exclude body1="panda_link3" body2="panda_link5"/>
    <exclude body1="panda_link4" body2="panda_link6"/>
    <exclude body1="panda_link5" body2="panda_link7"/>
  </contact>

  <actuator>
    <general name="actuator1" class="big" joint="panda_joint1"/>
    <general name="actuator2" class="big" joint="panda_joint2"/>
    <general name="actuator3" class="big" joint="panda_joint3"/>
    <general name="actuator4" class="big" joint="panda_joint4"/>
    <general name="actuator5" class="small" joint="panda_joint5"/>
    <general name="actuator6" class="small" joint="panda_joint6"/>
    <general name="actuator7" class="small" joint="panda_joint7"/>
  </actuator>
</mujoco>
