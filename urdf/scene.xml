<!-- The simulation scene: the project's Cassie, a ground plane, a heightfield that CassieSim fills
     at reset (flat terrain uses the plane and switches the heightfield off), and the gantry. -->
<mujoco model="cassie_irl_scene">
  <include file="cassie.xml"/>
  <statistic center="0 0 0.7" extent="1.5"/>
  <visual>
    <headlight diffuse="0.6 0.6 0.6" ambient="0.3 0.3 0.3" specular="0 0 0"/>
  </visual>
  <asset>
    <!-- 601 x 121 samples over 60 m (x) x 12 m (y), 0.1 m cells, the robot spawning at the centre:
         30 m of terrain ahead covers the longest adaptation episode (600 steps = 18 s) at 1.5 m/s
         with margin, and 6 m to each side its lateral drift. z_top is set per terrain at run time,
         0.4 m here (the highest cap) so the compiled bounding volume covers every terrain -->
    <hfield name="terrain" nrow="121" ncol="601" size="30 6 0.4 0.1"/>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3" width="300" height="300"/>
    <material name="grid" texture="grid" texrepeat="10 10" texuniform="true"/>
  </asset>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="0 0 0.1" material="grid" contype="8" conaffinity="15" condim="3"/>
    <geom name="terrain" type="hfield" hfield="terrain" material="grid" contype="8" conaffinity="15" condim="3"/>
    <!-- gantry: a mocap frame the pelvis is welded to while the robot is held -->
    <body name="gantry" mocap="true" pos="0 0 1.0"/>
  </worldbody>
  <equality>
    <!-- relpose explicit (the identity): without it MuJoCo welds at the offset of the files' poses
         (qpos0), and a Cassie model whose pelvis body sits at another height would hang off it -->
    <weld name="gantry" body1="pelvis" body2="gantry" relpose="0 0 0 1 0 0 0" active="false" solref="0.01 1"/>
  </equality>
</mujoco>
