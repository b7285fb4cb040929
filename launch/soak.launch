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
  <arg name="policy_priority" default="0" doc="1-99: the policy node's every thread under SCHED_FIFO (0: normal scheduling)"/>
  <arg name="io_priority" default="0" doc="1-79: sim_bridge's threads besides its loop (the target intake) under SCHED_FIFO (0: normal)"/>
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
  <!-- soak.sh with its fifo option: the answer's whole path under SCHED_FIFO too (a machine shared with training) -->
  <param name="/cassie/sim_bridge/realtime/io_priority" value="$(arg io_priority)"/>
  <param name="/cassie/policy/realtime_priority" value="$(arg policy_priority)"/>
  <group ns="cassie">
    <!-- respawned when it dies: a monitor, the soak goes on without it (rostest node_restart) -->
    <node pkg="cassie_irl" type="feature_attribution" name="feature_attribution" output="screen" respawn="true" respawn_delay="1.0">
      <rosparam command="load" file="$(find cassie_irl)/config/feature_attribution.yaml"/>
      <param name="vdn_file" value="$(arg vdn_file)"/>
      <param name="reward_file" value="$(arg reward_file)"/>
    </node>
  </group>
</launch>
