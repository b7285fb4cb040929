<?xml version="1.0"?>
<!-- Demonstrations for inverse RL: the expert (an imitation policy exported by train_sac) runs
     in the lockstep graph, every episode starting on the reference, and rosbag records the state
     and PD-target streams. readDemonstrations() (ros/demonstrations.h) or the
     read_demonstrations tool turns the bag into (s, a, s') transitions.
       roslaunch $(rospack find cassie_irl)/launch/demonstrations.launch bag:=/tmp/demo.bag \
           policy_file:=config/policies/expert_mlp.yaml
     rosbag records exactly `episodes` x (episode_steps + 1) states and PD targets — the full
     episodes when the expert does not fall — and closes the bag; stop the launch with Ctrl-C
     then (sim_bridge holds still after as many control steps). -->
<launch>
  <arg name="bag" doc="output bag file (absolute path)"/>
  <arg name="policy_file" doc="the expert: a cassie_irl_mlp_v1 file with action_scale (train_sac writes policy_mlp.yaml)"/>
  <arg name="episodes" default="10" doc="episodes to record"/>
  <arg name="episode_steps" default="400" doc="control steps per episode (the time limit)"/>
  <arg name="trajectory" default="config/gait/walk.traj" doc="the reference the expert was trained on"/>
  <arg name="terrain" default="flat" doc="flat | random | gradual | gravel | sine"/>
  <arg name="wait_for_subscribers" default="2" doc="state subscribers sim_bridge waits for (the policy and rosbag; more when others must see every message)"/>

  <group ns="cassie">
    <include file="$(find cassie_irl)/launch/graph.launch">
      <arg name="mode" value="lockstep"/>
      <arg name="terrain" value="$(arg terrain)"/>
      <arg name="policy_mode" value="imitation"/>
      <!-- required, not respawned: a restarted sim_bridge (episode 0 again) or policy would leave
           a bag of broken episodes; a death ends the recording instead -->
      <arg name="respawn" value="false"/>
      <arg name="policy_file" value="$(arg policy_file)"/>
      <arg name="reference_trajectory" value="$(arg trajectory)"/>
      <arg name="max_episode_steps" value="$(arg episode_steps)"/>
      <arg name="max_control_steps" value="$(eval episodes * (episode_steps + 1))"/>
      <arg name="wait_for_subscribers" value="$(arg wait_for_subscribers)"/>
    </include>
  </group>
  <arg name="messages" value="$(eval episodes * (episode_steps + 1))"/>
  <!-- not respawned (a restarted rosbag record -O would overwrite the bag) and not required (it ends at its message limit, inside demonstrations.test's own launch) -->
  <node pkg="rosbag" type="record" name="record_demonstrations" output="screen" respawn="false" required="false"
        args="-O $(arg bag) -l $(arg messages) /cassie/state /cassie/pd_target"/>
</launch>
