<?xml version="1.0"?>
<!-- Actor groups on other hosts feeding one learner on this one (roslaunch <machine> entries):
       export ROS_IP=<this host's address on the hosts' network>   # before sourcing setup.bash
       source catkin_ws/devel/setup.bash
       roslaunch cassie_irl actor_groups_hosts.launch actor_host:=10.0.0.12 actor_user:=$USER
     Group /g0 runs here, /g1 and /g2 on actor_host, started over SSH by roslaunch through
     scripts/env_loader.sh there (it sources that host's workspace and sets its ROS_IP to the
     address it reaches this master from). Each actor host needs: the same checkout at the same
     path (or env_loader:= its loader), built (scripts/install_deps.sh, scripts/build.sh); an SSH
     server that this user reaches without a password, its key in ~/.ssh/known_hosts here (roslaunch
     refuses unknown hosts); and the hosts on a network they trust: ROS 1 has no authentication
     (README "Security"). More hosts: copy the machine entry and a group include per host. -->
<launch>
  <arg name="actor_host" doc="address of the host that runs /g1 and /g2"/>
  <arg name="actor_user" default="$(optenv USER)" doc="the SSH user on it (default: this user)"/>
  <arg name="env_loader" default="$(find cassie_irl)/scripts/env_loader.sh"
       doc="the env-loader's path on the actor host"/>
  <arg name="trainer" default="sac_trainer" doc="sac_trainer | ipmd_trainer"/>
  <arg name="config" default="$(eval 'config/sac_imitation.yaml' if arg('trainer') == 'sac_trainer' else 'config/ipmd_cassie.yaml')"/>
  <arg name="bag" default="" doc="ipmd_trainer: the demonstrations bag"/>
  <arg name="out_dir" default="results/$(arg trainer)_hosts"/>
  <arg name="steps" default="0"/>
  <arg name="drop_after" default="5.0"/>
  <arg name="terrain" default="flat"/>
  <arg name="acting" default="central" doc="central (the trainer acts for every group) | local (each group's policy node acts with the published actor)"/>
  <arg name="actor_topic" default="$(eval '/sac/actor_weights' if arg('trainer') == 'sac_trainer' else '/ipmd/actor_weights')"/>
  <arg name="weights_every" default="1000" doc="acting local: samples between two publications of the actor"/>

  <machine name="actors" address="$(arg actor_host)" user="$(arg actor_user)" env-loader="$(arg env_loader)"
           timeout="30"/>

  <include file="$(find cassie_irl)/launch/actor_group.launch">
    <arg name="ns" value="/g0"/> <arg name="trainer" value="/$(arg trainer)"/>
    <arg name="terrain" value="$(arg terrain)"/> <arg name="terrain_seed" value="0"/> <arg name="noise_seed" value="1"/>
    <arg name="acting" value="$(arg acting)"/> <arg name="explore_seed" value="1"/> <arg name="actor_topic" value="$(arg actor_topic)"/>
  </include>
  <include file="$(find cassie_irl)/launch/actor_group.launch">
    <arg name="ns" value="/g1"/> <arg name="trainer" value="/$(arg trainer)"/> <arg name="machine" value="actors"/>
    <arg name="terrain" value="$(arg terrain)"/> <arg name="terrain_seed" value="1"/> <arg name="noise_seed" value="2"/>
    <arg name="acting" value="$(arg acting)"/> <arg name="explore_seed" value="2"/> <arg name="actor_topic" value="$(arg actor_topic)"/>
  </include>
  <include file="$(find cassie_irl)/launch/actor_group.launch">
    <arg name="ns" value="/g2"/> <arg name="trainer" value="/$(arg trainer)"/> <arg name="machine" value="actors"/>
    <arg name="terrain" value="$(arg terrain)"/> <arg name="terrain_seed" value="2"/> <arg name="noise_seed" value="3"/>
    <arg name="acting" value="$(arg acting)"/> <arg name="explore_seed" value="3"/> <arg name="actor_topic" value="$(arg actor_topic)"/>
  </include>

  <node pkg="cassie_irl" type="$(arg trainer)" name="$(arg trainer)" output="screen" required="true">
    <param name="config" value="$(arg config)"/>
    <param name="out_dir" value="$(arg out_dir)"/>
    <param name="steps" value="$(arg steps)"/>
    <param name="source" value="graph"/>
    <param name="groups" value="/g0,/g1,/g2"/>
    <param name="drop_after" value="$(arg drop_after)"/>
    <param name="acting" value="$(arg acting)"/>
    <param name="weights_every" value="$(arg weights_every)"/>
    <param name="actor_topic" value="$(arg actor_topic)"/>
    <param name="demonstrations" value="$(arg bag)" if="$(eval arg('trainer') == 'ipmd_trainer')"/>
  </node>
</launch>
