<?xml version="1.0"?>
<!-- Stage two: IPMD learns r_theta and an IRL policy from the expert's demonstration bag.
       roslaunch $(rospack find cassie_irl)/launch/stage_two.launch bag:=/abs/path/demo.bag
     ipmd_trainer trains with in-process environments (config/ipmd_cassie.yaml), checkpoints to
     out_dir (resumes from it), and publishes versioned weights, latched, on
     /ipmd/reward_weights and /ipmd/policy_weights at every checkpoint. With monitor:=true a
     lockstep graph (paced at real time so it leaves the cores to training) runs the newest IRL
     policy and reward_net scores it with the newest r_theta on /cassie/reward_net/reward. -->
<launch>
  <arg name="bag" doc="demonstration bag (absolute path), from launch/demonstrations.launch"/>
  <arg name="config" default="config/ipmd_cassie.yaml" doc="stage-two config (env, sac, ipmd, learner)"/>
  <arg name="out_dir" default="" doc="overrides learner.out_dir (package-relative or absolute)"/>
  <arg name="steps" default="0" doc="overrides learner.total_steps when > 0"/>
  <arg name="source" default="inprocess" doc="where the agent's samples come from: inprocess (the fast path) | graph (a lockstep sim_bridge in /ipmd_env, the MDP's episode rules)"/>
  <arg name="monitor" default="false" doc="also run the graph on the newest IRL policy and score it with reward_net"/>
  <arg name="initial_policy" default="config/policies/expert_mlp.yaml" doc="monitor: the policy the graph runs until the first IRL weights arrive"/>

  <!-- required: its exit (done, or an error) ends the pipeline, monitor included -->
  <node pkg="cassie_irl" type="ipmd_trainer" name="ipmd_trainer" output="screen" required="true">
    <param name="config" value="$(arg config)"/>
    <param name="demonstrations" value="$(arg bag)"/>
    <param name="out_dir" value="$(arg out_dir)"/>
    <param name="steps" value="$(arg steps)"/>
    <param name="source" value="$(arg source)"/>
    <param name="bridge_ns" value="/ipmd_env"/>
  </node>
  <group if="$(eval source == 'graph')" ns="ipmd_env">
    <!-- required, as the trainer whose samples it serves: a restarted bridge (episode 0 again)
         would break the graph source's bookkeeping; the trainer then stops with a checkpoint -->
    <node pkg="cassie_irl" type="sim_bridge" name="sim_bridge" output="screen" required="true">
      <rosparam command="load" file="$(find cassie_irl)/config/sim_bridge.yaml"/>
      <param name="mode" value="lockstep"/>
      <param name="lockstep/target_timeout" value="0.05"/>
      <param name="episode/reference_trajectory" value="config/gait/walk.traj"/>
      <param name="episode/reference_phase" value="0"/>
      <param name="episode/max_steps" value="400"/>
      <param name="episode/fall_height" value="0.4"/>
      <param name="publish_clock" value="false"/>
      <param name="publish_ecosystem" value="false"/>
      <param name="accept_targets_from" value="/ipmd_trainer"/>
    </node>
  </group>

  <group if="$(arg monitor)" ns="cassie">
    <include file="$(find cassie_irl)/launch/graph.launch">
      <arg name="policy_mode" value="imitation"/>
      <arg name="policy_file" value="$(arg initial_policy)"/>
      <arg name="reference_trajectory" value="config/gait/walk.traj"/>
      <arg name="max_episode_steps" value="400"/>
      <arg name="realtime_factor" value="1.0"/>
      <arg name="wait_for_subscribers" value="2"/>
    </include>
    <param name="policy/weights_topic" value="/ipmd/policy_weights"/>
    <!-- respawned when it dies: it only scores the monitor's steps; the latched weights come back -->
    <node pkg="cassie_irl" type="reward_net" name="reward_net" output="screen" respawn="true" respawn_delay="1.0">
      <rosparam command="load" file="$(find cassie_irl)/config/reward_net.yaml"/>
    </node>
  </group>
</launch>
