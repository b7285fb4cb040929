<?xml version="1.0"?>
<!-- Stage four in the graph: an adapted policy (or any policy of the reference-tracking MDP) walks
     a held-out map of a rough terrain, reward_net publishes every term of the adaptation reward
     (r_theta, r_I, r_h, r_v and the configured sum r_total) on /cassie/reward_net/reward, rviz
     follows the robot over the terrain, and rosbag records the streams on request.
       roslaunch cassie_irl adaptation.launch \
           policy:=studies/adaptation/gravel-hand_learned-s1/policy_mlp.yaml terrain:=gravel map:=0 rviz:=true
     map k with evaluation_map true and phase p (eval_adaptation's per-episode map index and start
     phase, first map 0) replays that evaluation episode, so what rviz shows is what was measured.
     This is launch/walk.launch with the adaptation stage's defaults. -->
<launch>
  <arg name="policy" default="expert" doc="expert | irl | a policy_mlp.yaml of a train_sac run (package-relative or absolute)"/>
  <arg name="terrain" default="gravel" doc="flat | random | gradual | gravel | sine"/>
  <arg name="map" default="0" doc="the map: an evaluation map index (evaluation_map true) or a terrain seed"/>
  <arg name="evaluation_map" default="true" doc="true: map is a held-out evaluation map index"/>
  <arg name="phase" default="0" doc="the reference sample episodes start on (eval_adaptation's per-episode phase)"/>
  <arg name="mode" default="lockstep" doc="sim_bridge mode: lockstep (simulated time) | realtime (2 kHz wall clock, as a robot)"/>
  <arg name="realtime_factor" default="1.0" doc="lockstep: simulated time per wall time (0: as fast as possible)"/>
  <arg name="episode_steps" default="600" doc="control steps per episode (18 s)"/>
  <arg name="env_config" default="config/adaptation/base.yaml" doc="reward_net: the reward terms of r_total (and action_scale)"/>
  <arg name="reward_file" default="config/rewards/reward_mlp.yaml" doc="reward_net: the learned reward r_theta"/>
  <arg name="rviz" default="false" doc="open rviz following the pelvis"/>
  <arg name="bag" default="" doc="non-empty: record /cassie/state, /cassie/pd_target and /cassie/reward_net/reward to this bag (absolute path)"/>
  <include file="$(find cassie_irl)/launch/walk.launch">
    <arg name="policy" value="$(arg policy)"/>
    <arg name="terrain" value="$(arg terrain)"/>
    <arg name="seed" value="$(arg map)"/>
    <arg name="evaluation_map" value="$(arg evaluation_map)"/>
    <arg name="phase" value="$(arg phase)"/>
    <arg name="mode" value="$(arg mode)"/>
    <arg name="realtime_factor" value="$(arg realtime_factor)"/>
    <arg name="episode_steps" value="$(arg episode_steps)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="reward" value="true"/>
    <arg name="env_config" value="$(arg env_config)"/>
    <arg name="reward_file" value="$(arg reward_file)"/>
    <arg name="bag" value="$(arg bag)"/>
  </include>
</launch>
