<?xml version="1.0"?>
<!-- The learned reward on a running graph (or a bag replayed with rosbag play clock):
       roslaunch $(rospack find cassie_irl)/launch/reward_net.launch reward_file:=config/rewards/reward_mlp.yaml
     publishes /cassie/reward_net/reward (RewardTerms) per control step and serves
     /cassie/reward_net/evaluate (EvaluateReward); new weights on /ipmd/reward_weights replace the
     file's. With sim:=true it also starts sim_bridge + policy (graph.launch) in lockstep. -->
<launch>
  <arg name="reward_file" default="" doc="cassie_irl_mlp_v1 reward network (package-relative or absolute); empty: wait for published weights"/>
  <arg name="sim" default="false" doc="also start sim_bridge + policy"/>
  <arg name="policy_mode" default="stand" doc="policy node mode when sim is true"/>
  <arg name="policy_file" default="" doc="policy network when sim is true and policy_mode is imitation"/>
  <group ns="cassie">
    <include if="$(arg sim)" file="$(find cassie_irl)/launch/graph.launch">
      <arg name="policy_mode" value="$(arg policy_mode)"/>
      <arg name="policy_file" value="$(arg policy_file)"/>
      <arg name="wait_for_subscribers" value="2"/>
    </include>
    <!-- respawned when it dies: a monitor, nothing ends with it (its weights come back latched) -->
    <node pkg="cassie_irl" type="reward_net" name="reward_net" output="screen" respawn="true" respawn_delay="1.0">
      <rosparam command="load" file="$(find cassie_irl)/config/reward_net.yaml"/>
      <param name="reward_file" value="$(arg reward_file)"/>
    </node>
  </group>
</launch>
