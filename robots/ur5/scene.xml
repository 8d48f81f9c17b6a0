<!-- The UR5 on a table: its base stands on the table top, which is the plane z = 0. -->
<mujoco model="ur5 scene">
  <include file="ur5.xml"/>

  <statistic center="0.5 0 0.2" extent="1.0"/>

  <visual>
    <headlight diffuse="0.6 0.6 0.6" ambient="0.3 0.3 0.3" specular="0 0 0"/>
    <global azimuth="150" elevation="-25" offwidth="1280" offheight="720"/>
  </visual>

  <asset>
    <texture type="skybox" builtin="gradient" rgb1="0.3 0.5 0.7" rgb2="0 0 0" width="512" height="3072"/>
    <texture type="2d" name="groundplane" builtin="checker" mark="edge" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3"
             markrgb="0.8 0.8 0.8" width="300" height="300"/>
    <material name="groundplane" texture="groundplane" texuniform="true" texrepeat="5 5" reflectance="0.2"/>
    <material name="table" rgba="0.55 0.42 0.3 1"/>
  </asset>

  <worldbody>
    <light name="top" pos="0.5 0 2.0" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="0 0 0.05" pos="0 0 -0.75" material="groundplane"/>
    <!-- Table top: z = 0 (TABLE_TOP_Z in secrun.sim.robot), x in [-0.3, 1.0], y in [-0.6, 0.6]. -->
    <body name="table">
      <geom name="table_top" type="box" size="0.65 0.6 0.025" pos="0.35 0 -0.025" material="table"/>
      <geom name="table_leg_1" type="box" size="0.03 0.03 0.3625" pos="-0.25 -0.55 -0.3875" material="table"/>
      <geom name="table_leg_2" type="box" size="0.03 0.03 0.3625" pos="-0.25 0.55 -0.3875" material="table"/>
      <geom name="table_leg_3" type="box" size="0.03 0.03 0.3625" pos="0.95 -0.55 -0.3875" material="table"/>
      <geom name="table_leg_4" type="box" size="0.03 0.03 0.3625" pos="0.95 0.55 -0.3875" material="table"/>
    </body>
    <!-- Looks at (0.6, 0, 0.05) from the far side of the table; sees x 0.3-0.9, y +-0.45 at table height. -->
    <camera name="scene_camera" pos="1.6 0 0.8" xyaxes="0 1 0 -0.6 0 0.8" fovy="50"/>
  </worldbody>
</mujoco>
