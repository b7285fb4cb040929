<?xml version="1.0"?>
<!-- Watch a shipped (or any) policy of the reference-tracking MDP walk: sim_bridge starts every
     episode on the reference gait, the policy node runs the policy, rviz follows the pelvis.
       roslaunch cassie_irl walk.launch policy:=expert rviz:=true
       roslaunch cassie_irl walk.launch policy:=irl terrain:=gradual seed:=2 mode:=realtime rviz:=true
       roslaunch cassie_irl walk.launch policy:=studies/adaptation/gravel-hand-s1/policy_mlp.yaml terrain:=gravel
     Without rviz it runs headless. reward:=true adds reward_net (every reward term on
     /cassie/reward_net/reward); bag:=FILE records the streams. launch/adaptation.launch is this
     file with the adaptation stage's defaults (held-out maps, reward_net). -->
<launch>
  <arg name="policy" default="expert" doc="expert | irl (the shipped stage-one / stage-two policies) | a policy_mlp.yaml file (package-relative or absolute)"/>
  <arg name="terrain" default="flat" doc="flat | random | gradual | gravel | sine"/>
  <arg name="seed" default="0" doc="terrain seed (with evaluation_map: the index of a held-out map)"/>
  <arg name="evaluation_map" default="false" doc="true: seed k is the adaptation stage's held-out map k (eval_adaptation's map index)"/>
  <arg name="phase" default="0" doc="the reference sample episodes start on (eval_adaptation's per-episode phase)"/>
  <arg name="mode" default="lockstep" doc="sim_bridge mode: lockstep (simulated time) | realtime (2 kHz wall clock, as a robot)"/>
  <arg name="realtime_factor" default="1.0" doc="lockstep: simulated time per wall time (0: as fast as possible)"/>
  <arg name="episode_steps" default="600" doc="control steps per episode (0: until a fall)"/>
  <arg name="rviz" default="false" doc="open rviz following the pelvis (rviz/walk.rviz)"/>
  <arg name="reward" default="false" doc="also run reward_net: r_theta, r_I, r_h, r_v and r_total per step"/>
  <arg name="env_config" default="config/adaptation/base.yaml" doc="reward_net: the reward terms of r_total (and action_scale)"/>
  <arg name="reward_file" default="config/rewards/reward_mlp.yaml" doc="reward_net: the learned reward r_theta"/>
  <arg name="bag" default="" doc="non-empty: record /cassie/state, /cassie/pd_target (and the rewards) to this bag (absolute path)"/>

  <arg name="policy_file" value="$(eval 'config/policies/expert_mlp.yaml' if policy == 'expert' else ('config/policies/irl_policy_mlp.yaml' if policy == 'irl' else policy))"/>
  <param name="use_sim_time" value="$(eval mode == 'lockstep')"/>
  <group ns="cassie">
    <param name="robot_description" textfile="$(find cassie_irl)/urdf/cassie.urdf"/>
    <include file="$(find cassie_irl)/launch/graph.launch">
      <arg name="mode" value="$(arg mode)"/>
      <arg name="terrain" value="$(arg terrain)"/>
      <arg name="seed" value="$(arg seed)"/>
      <arg name="evaluation_map" value="$(arg evaluation_map)"/>
      <arg name="fall_height" value="0.4"/>
      <arg name="reference_phase" value="$(arg phase)"/>
      <arg name="policy_mode" value="imitation"/>
      <arg name="policy_file" value="$(arg policy_file)"/>
      <arg name="reference_trajectory" value="config/gait/walk.traj"/>
      <arg name="max_episode_steps" value="$(arg episode_steps)"/>
      <arg name="wait_for_subscribers" value="$(eval 1 + (1 if reward else 0) + (1 if bag else 0))"/>
      <arg name="realtime_factor" value="$(arg realtime_factor)"/>
    </include>
    <!-- respawned when it dies (as graph.launch's nodes): a reward monitor must not end the walk -->
    <node if="$(arg reward)" pkg="cassie_irl" type="reward_net" name="reward_net" output="screen" respawn="true" respawn_delay="1.0">
      <rosparam command="load" file="$(find cassie_irl)/config/reward_net.yaml"/>
      <param name="reward_file" value="$(arg reward_file)"/>
      <param name="env_config" value="$(arg env_config)"/>
      <param name="start_phase" value="$(arg phase)"/>
    </node>
    <!-- respawned: it only turns joint_states into /tf for viewers, nothing in the control loop waits on it -->
    <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher" respawn="true" respawn_delay="1.0"/>
  </group>
  <group if="$(arg rviz)">
    <!-- neither respawned nor required: a viewer; closing it ends nothing and does not bring it back -->
    <node pkg="rviz" type="rviz" name="rviz" args="-d $(find cassie_irl)/rviz/walk.rviz" respawn="false" required="false"/>
  </group>
  <group if="$(eval bag != '')">
    <!-- not respawned (a restarted rosbag record -O would overwrite the bag) and not required: a recording that stops must not end the walk -->
    <node pkg="rosbag" type="record" name="record_walk" output="screen" respawn="false" required="false"
          args="$(eval '-O ' + bag + ' /cassie/state /cassie/pd_target' + (' /cassie/reward_net/reward' if reward else ''))"/>
  </group>
</launch>
