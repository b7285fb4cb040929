<?xml version="1.0"?>
<!-- Stage four in the graph: an adapted policy (or any policy of the reference-tracking MDP) walks
     a held-out map of a rough terrain, reward_net publishes every term of the adaptation reward
     (r_theta, r_I, r_h, r_v and the configured sum r_total) on /cassie/reward_net/reward, rviz
     shows the robot and the terrain, and rosbag records the streams on request.
       roslaunch $(rospack find cassie_irl)/launch/adaptation.launch \
           policy_file:=studies/adaptation/gravel-hand_learned-s1/policy_mlp.yaml terrain:=gravel map:=0 rviz:=true
     map k with evaluation_map true and phase p (eval_adaptation's per-episode map index and start
     phase, first map 0) replays that evaluation episode, so what rviz shows is what was measured. -->
<launch>
  <arg name="policy_file" doc="policy_mlp.yaml of a train_sac run (package-relative or absolute)"/>
  <arg name="terrain" default="gravel" doc="flat | random | gradual | gravel | sine"/>
  <arg name="map" default="0" doc="the map: an evaluation map index (evaluation_map true) or a terrain seed"/>
  <arg name="evaluation_map" default="true" doc="true: map is a held-out evaluation map index"/>
  <arg name="phase" default="0" doc="the reference sample episodes start on (eval_adaptation's per-episode 'phase')"/>
  <arg name="mode" default="lockstep" doc="sim_bridge mode: lockstep (simulated time) | realtime (2 kHz wall clock, as a robot)"/>
  <arg name="realtime_factor" default="1.0" doc="lockstep: simulated time per wall time (0: as fast as possible)"/>
  <arg name="episode_steps" default="600" doc="control steps per episode (18 s)"/>
  <arg name="env_config" default="config/adaptation/base.yaml" doc="reward_net: the reward terms (and action_scale) of r_total"/>
  <arg name="reward_file" default="config/rewards/reward_mlp.yaml" doc="reward_net: the learned reward r_theta"/>
  <arg name="rviz" default="false" doc="open rviz with rviz/cassie.rviz (terrain marker included)"/>
  <arg name="bag" default="" doc="non-empty: record /cassie/state, /cassie/pd_target and /cassie/reward_net/reward to this bag (absolute path)"/>

  <param name="use_sim_time" value="$(eval mode == 'lockstep')"/>
  <group ns="cassie">
    <param name="robot_description" textfile="$(find cassie_irl)/urdf/cassie.urdf"/>
    <include file="$(find cassie_irl)/launch/graph.launch">
      <arg name="mode" value="$(arg mode)"/>
      <arg name="terrain" value="$(arg terrain)"/>
      <arg name="seed" value="$(arg map)"/>
      <arg name="evaluation_map" value="$(arg evaluation_map)"/>
      <arg name="fall_height" value="0.4"/>
      <arg name="reference_phase" value="$(arg phase)"/>
      <arg name="policy_mode" value="imitation"/>
      <arg name="policy_file" value="$(arg policy_file)"/>
      <arg name="reference_trajectory" value="config/gait/walk.traj"/>
      <arg name="max_episode_steps" value="$(arg episode_steps)"/>
      <arg name="wait_for_subscribers" value="$(eval 3 if bag else 2)"/>
      <arg name="realtime_factor" value="$(arg realtime_factor)"/>
    </include>
    <node pkg="cassie_irl" type="reward_net" name="reward_net" output="screen" required="true">
      <rosparam command="load" file="$(find cassie_irl)/config/reward_net.yaml"/>
      <param name="reward_file" value="$(arg reward_file)"/>
      <param name="env_config" value="$(arg env_config)"/>
      <param name="start_phase" value="$(arg phase)"/>
    </node>
    <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
  </group>
  <group if="$(arg rviz)">
    <node pkg="rviz" type="rviz" name="rviz" args="-d $(find cassie_irl)/rviz/cassie.rviz"/>
  </group>
  <group if="$(eval bag != '')">
    <node pkg="rosbag" type="record" name="record_adaptation" output="screen"
          args="-O $(arg bag) /cassie/state /cassie/pd_target /cassie/reward_net/reward"/>
  </group>
</launch>
