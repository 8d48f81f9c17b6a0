<!-- Universal Robots UR5 (CB3) arm. Every number and its source: README.md. This file is the one source of
     truth for the arm: MuJoCo loads it (through scene.xml) and Pinocchio's buildModelFromMJCF reads it
     directly, so it must never use <include>. It carries the tactile gripper (robots/hands/tactile_gripper)
     at the body "flange" (ROS-Industrial's tool0: z out of the tool plate); secrun attaches it, and adds
     the home keyframe, as robot.yaml says. Frames and joint origins are those of the ROS-Industrial URDF,
     so the zero configuration is the arm stretched out along world x. -->
<mujoco model="ur5">
  <compiler angle="radian" autolimits="true"/>

  <option timestep="0.001" integrator="implicitfast" cone="elliptic" impratio="10"/>

  <default>
    <default class="ur5">
      <!-- armature and damping as on the LWR (menagerie's Panda values); the URDF has none. -->
      <joint armature="0.1" damping="1" range="-3.14159265359 3.14159265359"/>
      <!-- Joint impedance in C: force = K*ctrl - K*q - D*qdot; the controller puts q_ref + g(q)/K in ctrl. -->
      <general gaintype="fixed" biastype="affine" ctrllimited="false"/>
      <default class="ur5_visual">
        <geom type="capsule" contype="0" conaffinity="0" group="2" density="0" rgba="0.7 0.75 0.8 1"/>
      </default>
      <default class="ur5_collision">
        <geom type="capsule" group="3" density="0" rgba="0.3 0.6 0.9 0.4"/>
      </default>
      <default class="size3">
        <joint actuatorfrcrange="-150 150"/>
        <general gainprm="2000" biasprm="0 -2000 -200" forcerange="-150 150"/>
      </default>
      <default class="size1">
        <joint actuatorfrcrange="-28 28"/>
        <general gainprm="500" biasprm="0 -500 -30" forcerange="-28 28"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="base_link" childclass="ur5">
      <inertial pos="0 0 0.03" mass="4.0" diaginertia="0.0061 0.0061 0.0113"/>
      <geom name="base_visual" class="ur5_visual" type="cylinder" size="0.075 0.0445" pos="0 0 0.0445"
            rgba="0.3 0.3 0.3 1"/>
      <geom name="base_collision" class="ur5_collision" type="cylinder" size="0.075 0.0445" pos="0 0 0.0445"/>
      <body name="shoulder_link" pos="0 0 0.089159">
        <inertial pos="0 0 0" mass="3.7" diaginertia="0.0102675 0.0102675 0.00666"/>
        <joint name="shoulder_pan_joint" class="size3" axis="0 0 1"/>
        <geom name="shoulder_visual" class="ur5_visual" size="0.06 0.045" pos="0 0.06 0"
              quat="0.7071067811865476 0.7071067811865476 0 0"/>
        <geom name="shoulder_collision" class="ur5_collision" size="0.06 0.045" pos="0 0.06 0"
              quat="0.7071067811865476 0.7071067811865476 0 0"/>
        <body name="upper_arm_link" pos="0 0.13585 0" quat="0.7071067811865476 0 0.7071067811865476 0">
          <inertial pos="0 0 0.28" mass="8.393" diaginertia="0.133886 0.133886 0.0151074"/>
          <joint name="shoulder_lift_joint" class="size3" axis="0 1 0"/>
          <geom name="upper_arm_visual" class="ur5_visual" size="0.054 0.2125" pos="0 0 0.2125"/>
          <geom name="upper_arm_collision" class="ur5_collision" size="0.054 0.18" pos="0 0 0.2125"/>
          <body name="forearm_link" pos="0 -0.1197 0.425">
            <inertial pos="0 0 0.25" mass="2.275" diaginertia="0.0311796 0.0311796 0.004095"/>
            <joint name="elbow_joint" class="size3" axis="0 1 0"/>
            <geom name="forearm_visual" class="ur5_visual" size="0.04 0.196125" pos="0 0 0.196125"/>
            <geom name="forearm_collision" class="ur5_collision" size="0.04 0.15" pos="0 0 0.2"/>
            <body name="wrist_1_link" pos="0 0 0.39225" quat="0.7071067811865476 0 0.7071067811865476 0">
              <inertial pos="0 0 0" mass="1.219" diaginertia="0.0021942 0.0021942 0.0021942"/>
              <joint name="wrist_1_joint" class="size1" axis="0 1 0"/>
              <geom name="wrist_1_visual" class="ur5_visual" type="cylinder" size="0.04 0.045" pos="0 0.093 0"
                    quat="0.7071067811865476 0.7071067811865476 0 0"/>
              <geom name="wrist_1_collision" class="ur5_collision" type="cylinder" size="0.04 0.045"
                    pos="0 0.093 0" quat="0.7071067811865476 0.7071067811865476 0 0"/>
              <body name="wrist_2_link" pos="0 0.093 0">
                <inertial pos="0 0 0" mass="1.219" diaginertia="0.0021942 0.0021942 0.0021942"/>
                <joint name="wrist_2_joint" class="size1" axis="0 0 1"/>
                <geom name="wrist_2_visual" class="ur5_visual" type="cylinder" size="0.04 0.04" pos="0 0 0.09465"/>
                <geom name="wrist_2_collision" class="ur5_collision" type="cylinder" size="0.04 0.04"
                      pos="0 0 0.09465"/>
                <body name="wrist_3_link" pos="0 0 0.09465">
                  <inertial pos="0 0.065 0" mass="0.1879" diaginertia="0.00012 0.00012 0.00019"/>
                  <!-- The tool flange turns ±2π (ROSI ur5_robot.urdf): a grasp may need the hand turned past ±π. -->
                  <joint name="wrist_3_joint" class="size1" axis="0 1 0" range="-6.28318530718 6.28318530718"/>
                  <geom name="wrist_3_visual" class="ur5_visual" type="cylinder" size="0.0375 0.0085"
                        pos="0 0.0738 0" quat="0.7071067811865476 0.7071067811865476 0 0" rgba="0.3 0.3 0.3 1"/>
                  <geom name="wrist_3_collision" class="ur5_collision" type="cylinder" size="0.0375 0.0085"
                        pos="0 0.0738 0" quat="0.7071067811865476 0.7071067811865476 0 0"/>
                  <!-- tool0: 0.0823 along wrist_3's y, turned -90 deg about x so that its z points out. -->
                  <body name="flange" pos="0 0.0823 0" quat="0.7071067811865476 -0.7071067811865476 0 0"/>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <contact>
    <!-- Neighbours that touch by construction; base_link is welded to the world, so MuJoCo's parent-child
         filter does not cover base_link-shoulder_link. -->
    <exclude body1="base_link" body2="shoulder_link"/>
    <exclude body1="base_link" body2="upper_arm_link"/>
    <exclude body1="shoulder_link" body2="forearm_link"/>
    <exclude body1="forearm_link" body2="wrist_2_link"/>
    <exclude body1="wrist_1_link" body2="wrist_3_link"/>
  </contact>

  <actuator>
    <general name="shoulder_pan" class="size3" joint="shoulder_pan_joint"/>
    <general name="shoulder_lift" class="size3" joint="shoulder_lift_joint"/>
    <general name="elbow" class="size3" joint="elbow_joint"/>
    <general name="wrist_1" class="size1" joint="wrist_1_joint"/>
    <general name="wrist_2" class="size1" joint="wrist_2_joint"/>
    <general name="wrist_3" class="size1" joint="wrist_3_joint"/>
  </actuator>
</mujoco>
