<?xml version="1.0"?>
<!-- One actor group: a lockstep sim_bridge in its own namespace, stepping the imitation MDP for a
     trainer that acts for every group at once (sac_trainer / ipmd_trainer with ~groups;
     graph::GroupsSource). Included by launch/actor_groups.launch (this host) and
     launch/actor_groups_hosts.launch (other hosts, machine:=NAME). Respawned when it dies: the
     trainer drops the group meanwhile and takes it back from its first new state.
     Each group's terrain, map and noise seeds are its own (diverse-terrain training). -->
<launch>
  <arg name="ns" doc="the group's namespace, e.g. /g0 (the trainer's ~groups lists it)"/>
  <arg name="trainer" default="/sac_trainer" doc="the node whose PD targets the bridge applies"/>
  <arg name="machine" default="" doc="a machine declared by the including launch ('': this host)"/>
  <arg name="terrain" default="flat" doc="flat | random | gradual | gravel | sine"/>
  <arg name="terrain_seed" default="0"/>
  <arg name="noise" default="false" doc="sensor noise (config/sim_bridge.yaml noise)"/>
  <arg name="noise_seed" default="1"/>
  <arg name="episode_steps" default="400" doc="the MDP's time limit (config/imitation.yaml episode_steps)"/>
  <arg name="min_height" default="0.4" doc="the MDP's fall height (config/imitation.yaml min_height)"/>
  <arg name="respawn_delay" default="2" doc="s before a dead bridge is started again"/>
  <arg name="target_timeout" default="60.0"
       doc="s (wall) the bridge waits for the trainer's answer: long, since the learner may pause sampling for its updates (learner.max_lag)"/>
  <group ns="$(arg ns)">
    <node pkg="cassie_irl" type="sim_bridge" name="sim_bridge" output="log" machine="$(arg machine)"
          respawn="true" respawn_delay="$(arg respawn_delay)">
      <rosparam command="load" file="$(find cassie_irl)/config/sim_bridge.yaml"/>
      <param name="mode" value="lockstep"/>
      <param name="lockstep/target_timeout" value="$(arg target_timeout)"/>
      <param name="terrain" value="$(arg terrain)"/>
      <param name="terrain_seed" value="$(arg terrain_seed)"/>
      <param name="noise/enabled" value="$(arg noise)"/>
      <param name="noise/seed" value="$(arg noise_seed)"/>
      <param name="episode/reference_trajectory" value="config/gait/walk.traj"/>
      <param name="episode/reference_phase" value="0"/>
      <param name="episode/max_steps" value="$(arg episode_steps)"/>
      <param name="episode/fall_height" value="$(arg min_height)"/>
      <param name="publish_clock" value="false"/>
      <param name="publish_ecosystem" value="false"/>
      <param name="accept_targets_from" value="$(arg trainer)"/>
    </node>
  </group>
</launch>
