<?xml version="1.0"?>
<!-- The soak graph (scripts/soak.sh): the realtime graph as a robot would run it for hours -
     sim_bridge in realtime (2 kHz), the policy node with the shipped expert on the reference,
     reward_net (every reward term per step), feature_attribution (the learned reward explained per
     step, on a model analyse_reward fitted first) and a bag recording of the streams. Episodes of
     600 steps (18 s) restart on the reference, so the graph runs as long as it is left. -->
<launch>
  <arg name="vdn_file" doc="the value-decomposition model for feature_attribution (analyse_reward's vdn.pt)"/>
  <arg name="bag" doc="the recording (absolute path)"/>
  <arg name="reward_file" default="config/rewards/reward_mlp.yaml"/>
  <include file="$(find cassie_irl)/launch/walk.launch">
    <arg name="mode" value="realtime"/>
    <arg name="policy" value="expert"/>
    <arg name="reward" value="true"/>
    <arg name="reward_file" value="$(arg reward_file)"/>
    <arg name="episode_steps" value="600"/>
    <arg name="bag" value="$(arg bag)"/>
  </include>
  <!-- the 2 kHz loop under SCHED_FIFO, as on a robot's computer (warned and ignored when refused) -->
  <param name="/cassie/sim_bridge/realtime/priority" value="true"/>
  <group ns="cassie">
    <!-- respawned when it dies: a monitor, the soak goes on without it (rostest node_restart) -->
    <node pkg="cassie_irl" type="feature_attribution" name="feature_attribution" output="screen" respawn="true" respawn_delay="1.0">
      <rosparam command="load" file="$(find cassie_irl)/config/feature_attribution.yaml"/>
      <param name="vdn_file" value="$(arg vdn_file)"/>
      <param name="reward_file" value="$(arg reward_file)"/>
    </node>
  </group>
</launch>
