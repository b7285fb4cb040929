<?xml version="1.0"?>
<!-- One actor group: a lockstep sim_bridge in its own namespace, stepping the imitation MDP for a
     trainer that acts for every group at once (sac_trainer / ipmd_trainer with ~groups;
     graph::GroupsSource), or, with acting:=local, the bridge and its own policy node, which
     samples the stochastic actor the trainer publishes on actor_topic (the trainer's ~acting local)
     while the trainer listens to the group's states and PD targets. Included by launch/actor_groups.launch (this host) and
     launch/actor_groups_hosts.launch (other hosts, machine:=NAME). Respawned when it dies: the
     trainer drops the group meanwhile and takes it back from its first new state.
     Each group's terrain, map and noise seeds are its own (diverse-terrain training). -->
<launch>
  <arg name="ns" doc="the group's namespace, e.g. /g0 (the trainer's ~groups lists it)"/>
  <arg name="acting" default="central" doc="central (the trainer acts) | local (this group's policy node acts)"/>
  <arg name="actor_topic" default="/sac/actor_weights" doc="acting local: the trainer's exploring actor (NetworkWeights; ipmd_trainer: /ipmd/actor_weights)"/>
  <arg name="explore_seed" default="1" doc="acting local: the policy node's random stream"/>
  <arg name="max_rate" default="0" doc="acting local: steps/s at most (0: as fast as it can); on a host shared with the learner, about its rate / groups"/>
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
      <param name="accept_targets_from" value="$(eval arg('trainer') if arg('acting') == 'central' else arg('ns') + '/policy')"/>
    </node>
    <!-- acting local: the group's policy; damping until the trainer's first actor arrives -->
    <node pkg="cassie_irl" type="policy" name="policy" output="log" machine="$(arg machine)"
          respawn="true" respawn_delay="$(arg respawn_delay)" if="$(eval arg('acting') == 'local')">
      <rosparam command="load" file="$(find cassie_irl)/config/policy.yaml"/>
      <param name="mode" value="imitation"/>
      <param name="policy_file" value=""/>
      <param name="weights_topic" value="$(arg actor_topic)"/>
      <param name="explore" value="true"/>
      <param name="explore_seed" value="$(arg explore_seed)"/>
      <param name="max_rate" value="$(arg max_rate)"/>
      <!-- lockstep: a state waits for its answer, so staleness only means the bridge paused -->
      <param name="stale_timeout" value="1.0"/>
    </node>
  </group>
</launch>
