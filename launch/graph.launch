<?xml version="1.0"?>
<!-- sim_bridge + policy in the current namespace, as two nodes (TCPROS) or two nodelets in one
     manager (zero-copy); parameters from config/sim_bridge.yaml and config/policy.yaml plus the
     overrides given as arguments. Included by sim.launch, record.launch and bench_graph.launch.
     When a node dies (respawn true, the default): roslaunch restarts it after respawn_delay and the
     rest of the graph keeps running. While the policy is gone sim_bridge's command watchdog damps
     the motors (realtime; lockstep misses the steps and holds the last target) and the new policy
     answers the next state; a restarted sim_bridge starts again at episode 0, its subscribers
     reconnect. respawn false makes both nodes required instead: a death ends the launch (benchmarks
     and recordings, where a restarted node would spoil the measurement or the bag).
     sim_bridge applies PD targets only from accept_targets_from: this file's policy node (as
     nodelets the manager, whose name every nodelet in it publishes under). -->
<launch>
  <arg name="mode" default="lockstep" doc="sim_bridge mode: lockstep | realtime"/>
  <arg name="terrain" default="flat" doc="flat | random | gradual | gravel | sine"/>
  <arg name="seed" default="0" doc="terrain seed (with evaluation_map: the index of a held-out map)"/>
  <arg name="evaluation_map" default="false" doc="true: seed k is the adaptation stage's held-out map k (eval_adaptation --first-map)"/>
  <arg name="fall_height" default="0.55" doc="m: pelvis this low above the terrain ends an episode"/>
  <arg name="reference_phase" default="0" doc="the reference sample an episode starts on (sim_bridge and an imitation policy)"/>
  <arg name="policy_mode" default="stand" doc="policy node mode: stand (balancing controller) | hold (fixed standing targets, gantry) | policy | imitation"/>
  <arg name="reference_trajectory" default="" doc="non-empty: episodes start on this reference trajectory (mode imitation), off the gantry"/>
  <arg name="max_episode_steps" default="0" doc="control steps per episode (0: no time limit)"/>
  <arg name="policy_file" default="" doc="mode policy: a cassie_irl_mlp_v1 network file (package-relative or absolute)"/>
  <arg name="nodelet" default="false" doc="run sim_bridge and policy as nodelets in one manager"/>
  <arg name="max_control_steps" default="0" doc="stop stepping after this many control steps (0: never)"/>
  <arg name="wait_for_subscribers" default="1" doc="lockstep: state subscribers to wait for before stepping"/>
  <arg name="realtime_factor" default="0" doc="lockstep: pace simulated time at this x wall time (0: as fast as possible)"/>
  <arg name="bridge_config" default="$(find cassie_irl)/config/sim_bridge.yaml" doc="sim_bridge parameter file"/>
  <arg name="policy_config" default="$(find cassie_irl)/config/policy.yaml" doc="policy parameter file"/>
  <arg name="respawn" default="true" doc="true: a node that dies is restarted, the graph keeps running; false: both nodes required, a death ends the launch"/>
  <arg name="accept_targets_from" default="$(eval 'cassie_manager' if nodelet else 'policy')" doc="the node whose PD targets sim_bridge applies (relative to this namespace; empty: any node)"/>

  <group unless="$(arg nodelet)">
    <!-- respawned by default: the subscribers reconnect to the new bridge (episode 0 again); respawn false: required -->
    <node pkg="cassie_irl" type="sim_bridge" name="sim_bridge" output="screen"
          respawn="$(arg respawn)" respawn_delay="1.0" required="$(eval not respawn)">
      <rosparam command="load" file="$(arg bridge_config)"/>
      <param name="mode" value="$(arg mode)"/>
      <param name="terrain" value="$(arg terrain)"/>
      <param name="terrain_seed" value="$(arg seed)"/>
      <param name="evaluation_map" value="$(arg evaluation_map)"/>
      <param name="episode/fall_height" value="$(arg fall_height)"/>
      <param name="max_control_steps" value="$(arg max_control_steps)"/>
      <param name="lockstep/wait_for_subscribers" value="$(arg wait_for_subscribers)"/>
      <param name="lockstep/realtime_factor" value="$(arg realtime_factor)"/>
      <param name="episode/reference_trajectory" value="$(arg reference_trajectory)"/>
      <param name="episode/max_steps" value="$(arg max_episode_steps)"/>
      <param name="episode/reference_phase" value="$(arg reference_phase)"/>
      <param name="accept_targets_from" value="$(arg accept_targets_from)"/>
    </node>
    <!-- respawned by default: meanwhile sim_bridge's watchdog damps (realtime); respawn false: required -->
    <node pkg="cassie_irl" type="policy" name="policy" output="screen"
          respawn="$(arg respawn)" respawn_delay="0.5" required="$(eval not respawn)">
      <rosparam command="load" file="$(arg policy_config)"/>
      <param name="mode" value="$(arg policy_mode)"/>
      <param name="policy_file" value="$(arg policy_file)"/>
      <param name="start_phase" value="$(arg reference_phase)"/>
    </node>
  </group>

  <group if="$(arg nodelet)">
    <!-- a crash in either nodelet ends the manager: it and both loaders are restarted -->
    <node pkg="nodelet" type="nodelet" name="cassie_manager" args="manager" output="screen"
          respawn="$(arg respawn)" respawn_delay="1.0" required="$(eval not respawn)">
      <param name="num_worker_threads" value="4"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="sim_bridge" args="load cassie_irl/SimBridgeNodelet cassie_manager" output="screen"
          respawn="$(arg respawn)" respawn_delay="1.0" required="$(eval not respawn)">
      <rosparam command="load" file="$(arg bridge_config)"/>
      <param name="mode" value="$(arg mode)"/>
      <param name="terrain" value="$(arg terrain)"/>
      <param name="terrain_seed" value="$(arg seed)"/>
      <param name="evaluation_map" value="$(arg evaluation_map)"/>
      <param name="episode/fall_height" value="$(arg fall_height)"/>
      <param name="max_control_steps" value="$(arg max_control_steps)"/>
      <param name="lockstep/wait_for_subscribers" value="$(arg wait_for_subscribers)"/>
      <param name="lockstep/realtime_factor" value="$(arg realtime_factor)"/>
      <param name="episode/reference_trajectory" value="$(arg reference_trajectory)"/>
      <param name="episode/max_steps" value="$(arg max_episode_steps)"/>
      <param name="episode/reference_phase" value="$(arg reference_phase)"/>
      <param name="accept_targets_from" value="$(arg accept_targets_from)"/>
    </node>
    <node pkg="nodelet" type="nodelet" name="policy" args="load cassie_irl/PolicyNodelet cassie_manager" output="screen"
          respawn="$(arg respawn)" respawn_delay="1.0" required="$(eval not respawn)">
      <rosparam command="load" file="$(arg policy_config)"/>
      <param name="mode" value="$(arg policy_mode)"/>
      <param name="policy_file" value="$(arg policy_file)"/>
      <param name="start_phase" value="$(arg reference_phase)"/>
    </node>
  </group>
</launch>
