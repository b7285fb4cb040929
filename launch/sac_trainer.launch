<?xml version="1.0"?>
<!-- Stage one through the ROS graph: a lockstep sim_bridge on the reference (its episode rules
     set to the imitation MDP's: fall height = min_height, time limit = episode_steps) and the
     sac_trainer acting through it; the trainer publishes policy weights (latched) on
     /sac/policy_weights at every checkpoint.
       roslaunch $(rospack find cassie_irl)/launch/sac_trainer.launch out_dir:=results/sac_graph
     Slower than train_sac (one environment, a round trip per step); the transitions are the
     same as the in-process MDP's (rostest graph_source.test). -->
<launch>
  <arg name="config" default="config/sac_imitation.yaml" doc="SAC + learner config (env_config names the MDP)"/>
  <arg name="out_dir" default="results/sac_graph" doc="checkpoints, metrics, policy_mlp.yaml (resumes from it)"/>
  <arg name="steps" default="0" doc="overrides learner.total_steps when > 0"/>
  <arg name="episode_steps" default="400" doc="the MDP's time limit (config/imitation.yaml episode_steps)"/>
  <arg name="min_height" default="0.4" doc="the MDP's fall height (config/imitation.yaml min_height)"/>
  <group ns="cassie">
    <!-- required, as the trainer: the graph source keeps the episode and step it acts on, which a
         restarted bridge (episode 0 again) would break; ending the launch stops the trainer with
         its checkpoint (SIGINT), and the run resumes from out_dir -->
    <node pkg="cassie_irl" type="sim_bridge" name="sim_bridge" output="screen" required="true">
      <rosparam command="load" file="$(find cassie_irl)/config/sim_bridge.yaml"/>
      <param name="mode" value="lockstep"/>
      <param name="lockstep/target_timeout" value="0.05"/>
      <param name="episode/reference_trajectory" value="config/gait/walk.traj"/>
      <param name="episode/reference_phase" value="0"/>
      <param name="episode/max_steps" value="$(arg episode_steps)"/>
      <param name="episode/fall_height" value="$(arg min_height)"/>
      <param name="publish_ecosystem" value="false"/>
      <param name="accept_targets_from" value="/sac_trainer"/>
    </node>
  </group>
  <!-- required: its exit (done, or an error) ends the training pipeline -->
  <node pkg="cassie_irl" type="sac_trainer" name="sac_trainer" output="screen" required="true">
    <param name="config" value="$(arg config)"/>
    <param name="out_dir" value="$(arg out_dir)"/>
    <param name="steps" value="$(arg steps)"/>
  </node>
</launch>
