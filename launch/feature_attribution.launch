<?xml version="1.0"?>
<!-- The learned reward explained per control step, on a running graph or a replayed bag:
       roslaunch $(rospack find cassie_irl)/launch/feature_attribution.launch \
           vdn_file:=results/analysis_demo/vdn.pt reward_file:=config/rewards/reward_mlp.yaml
       rosbag play -clock demo.bag          (or sim:=true for the lockstep graph)
     publishes /cassie/feature_attribution/attribution (FeatureAttribution) per control step. Fit the
     vdn file first with analyse_reward on a bag of the same reward. -->
<launch>
  <arg name="vdn_file" doc="value-decomposition model written by analyse_reward (package-relative or absolute)"/>
  <arg name="reward_file" default="" doc="the r_theta the model was fitted to, published alongside (empty: NaN)"/>
  <arg name="baseline" default="zero" doc="Integrated Gradients baseline: zero | mean"/>
  <arg name="sim" default="false" doc="also start sim_bridge + policy"/>
  <arg name="policy_mode" default="stand" doc="policy node mode when sim is true"/>
  <arg name="policy_file" default="" doc="policy network when sim is true and policy_mode is imitation"/>
  <arg name="reference_trajectory" default="" doc="when sim is true: episodes start on this reference (mode imitation)"/>
  <group ns="cassie">
    <include if="$(arg sim)" file="$(find cassie_irl)/launch/graph.launch">
      <arg name="policy_mode" value="$(arg policy_mode)"/>
      <arg name="policy_file" value="$(arg policy_file)"/>
      <arg name="reference_trajectory" value="$(arg reference_trajectory)"/>
      <arg name="wait_for_subscribers" value="2"/>
    </include>
    <!-- respawned when it dies: an analysis monitor, the graph or the replay goes on without it -->
    <node pkg="cassie_irl" type="feature_attribution" name="feature_attribution" output="screen" respawn="true" respawn_delay="1.0">
      <rosparam command="load" file="$(find cassie_irl)/config/feature_attribution.yaml"/>
      <param name="vdn_file" value="$(arg vdn_file)"/>
      <param name="reward_file" value="$(arg reward_file)"/>
      <param name="baseline" value="$(arg baseline)"/>
    </node>
  </group>
</launch>
