<?xml version="1.0"?>
<!-- The graph respawn.test starts with a roslaunch of its own: launch/graph.launch in /cassie,
     realtime mode (the robot on the gantry), the standing controller. -->
<launch>
  <group ns="cassie">
    <include file="$(find cassie_irl)/launch/graph.launch">
      <arg name="mode" value="realtime"/>
      <arg name="policy_mode" value="stand"/>
    </include>
  </group>
</launch>
