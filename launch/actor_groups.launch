<?xml version="1.0"?>
<!-- Stage one (or two) with 1-4 actor groups on this host feeding one learner:
       roslaunch cassie_irl actor_groups.launch groups:=3 out_dir:=results/sac_groups
     Each group (launch/actor_group.launch) is a lockstep sim_bridge in /g0, /g1, ...; the trainer
     finds them (~groups: auto, waiting for `groups` of them), acts for all in one batch and mixes
     their transitions into one replay buffer. A group that dies is dropped and rejoins when it
     is respawned; per-group counts on /diagnostics (rqt_runtime_monitor). Groups on other hosts:
     launch/actor_groups_hosts.launch. trainer:=ipmd_trainer (with bag:=) runs stage two so.
     acting:=local: each group's own policy node acts, sampling the actor the trainer publishes on
     actor_topic every weights_every samples, and the trainer learns from what they collect. -->
<launch>
  <arg name="groups" default="3" doc="actor groups on this host, 1-4"/>
  <arg name="trainer" default="sac_trainer" doc="sac_trainer | ipmd_trainer"/>
  <arg name="config" default="$(eval 'config/sac_imitation.yaml' if arg('trainer') == 'sac_trainer' else 'config/ipmd_cassie.yaml')"/>
  <arg name="bag" default="" doc="ipmd_trainer: the demonstrations bag"/>
  <arg name="out_dir" default="results/$(arg trainer)_groups"/>
  <arg name="steps" default="0" doc="overrides learner.total_steps when > 0"/>
  <arg name="drop_after" default="5.0" doc="s without a group's next state before it is dropped"/>
  <arg name="terrain" default="flat" doc="every group's terrain (each gets its own map seed)"/>
  <arg name="respawn_delay" default="2" doc="s before a group's dead bridge is started again"/>
  <arg name="acting" default="central" doc="central (the trainer acts for every group) | local (each group's policy node acts with the actor sac_trainer publishes)"/>
  <arg name="actor_topic" default="$(eval '/sac/actor_weights' if arg('trainer') == 'sac_trainer' else '/ipmd/actor_weights')" doc="acting local: where the trainer publishes its exploring actor"/>
  <arg name="max_rate" default="0" doc="acting local: each group's steps/s at most (0: free); on this host about 400 / groups"/>
  <arg name="weights_every" default="1000" doc="acting local: samples between two publications of the actor"/>

  <include file="$(find cassie_irl)/launch/actor_group.launch">
    <arg name="ns" value="/g0"/> <arg name="trainer" value="/$(arg trainer)"/>
    <arg name="terrain" value="$(arg terrain)"/> <arg name="respawn_delay" value="$(arg respawn_delay)"/> <arg name="terrain_seed" value="0"/> <arg name="noise_seed" value="1"/>
    <arg name="acting" value="$(arg acting)"/> <arg name="explore_seed" value="1"/> <arg name="actor_topic" value="$(arg actor_topic)"/> <arg name="max_rate" value="$(arg max_rate)"/>
  </include>
  <include file="$(find cassie_irl)/launch/actor_group.launch" if="$(eval arg('groups') >= 2)">
    <arg name="ns" value="/g1"/> <arg name="trainer" value="/$(arg trainer)"/>
    <arg name="terrain" value="$(arg terrain)"/> <arg name="respawn_delay" value="$(arg respawn_delay)"/> <arg name="terrain_seed" value="1"/> <arg name="noise_seed" value="2"/>
    <arg name="acting" value="$(arg acting)"/> <arg name="explore_seed" value="2"/> <arg name="actor_topic" value="$(arg actor_topic)"/> <arg name="max_rate" value="$(arg max_rate)"/>
  </include>
  <include file="$(find cassie_irl)/launch/actor_group.launch" if="$(eval arg('groups') >= 3)">
    <arg name="ns" value="/g2"/> <arg name="trainer" value="/$(arg trainer)"/>
    <arg name="terrain" value="$(arg terrain)"/> <arg name="respawn_delay" value="$(arg respawn_delay)"/> <arg name="terrain_seed" value="2"/> <arg name="noise_seed" value="3"/>
    <arg name="acting" value="$(arg acting)"/> <arg name="explore_seed" value="3"/> <arg name="actor_topic" value="$(arg actor_topic)"/> <arg name="max_rate" value="$(arg max_rate)"/>
  </include>
  <include file="$(find cassie_irl)/launch/actor_group.launch" if="$(eval arg('groups') >= 4)">
    <arg name="ns" value="/g3"/> <arg name="trainer" value="/$(arg trainer)"/>
    <arg name="terrain" value="$(arg terrain)"/> <arg name="respawn_delay" value="$(arg respawn_delay)"/> <arg name="terrain_seed" value="3"/> <arg name="noise_seed" value="4"/>
    <arg name="acting" value="$(arg acting)"/> <arg name="explore_seed" value="4"/> <arg name="actor_topic" value="$(arg actor_topic)"/> <arg name="max_rate" value="$(arg max_rate)"/>
  </include>

  <!-- required: its exit (done, or an error) ends the launch; Ctrl-C ends it with a checkpoint -->
  <node pkg="cassie_irl" type="$(arg trainer)" name="$(arg trainer)" output="screen" required="true">
    <param name="config" value="$(arg config)"/>
    <param name="out_dir" value="$(arg out_dir)"/>
    <param name="steps" value="$(arg steps)"/>
    <param name="source" value="graph"/>
    <param name="groups" value="auto"/>
    <param name="min_groups" value="$(arg groups)"/>
    <param name="drop_after" value="$(arg drop_after)"/>
    <param name="acting" value="$(arg acting)"/>
    <param name="weights_every" value="$(arg weights_every)"/>
    <param name="actor_topic" value="$(arg actor_topic)"/>
    <param name="demonstrations" value="$(arg bag)" if="$(eval arg('trainer') == 'ipmd_trainer')"/>
  </node>
</launch>
