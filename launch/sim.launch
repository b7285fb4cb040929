<?xml version="1.0"?>
<!-- Cassie in simulation as a ROS graph: sim_bridge + policy + robot_state_publisher, and rviz
     on request. Topics under /cassie (state, pd_target, joint_states, imu, odom, foot wrenches),
     /tf, and /clock in lockstep mode (the graph then runs on simulated time).
       roslaunch cassie_irl sim.launch rviz:=true
       roslaunch cassie_irl sim.launch mode:=realtime terrain:=gravel seed:=3 -->
<launch>
  <arg name="mode" default="lockstep" doc="sim_bridge mode: lockstep (simulated time, /clock) | realtime (wall clock, 2 kHz PD loop)"/>
  <arg name="terrain" default="flat" doc="flat | random | gradual | gravel | sine"/>
  <arg name="seed" default="0" doc="terrain seed"/>
  <arg name="policy_mode" default="stand" doc="policy node mode: stand | policy"/>
  <arg name="policy_file" default="" doc="mode policy: a cassie_irl_mlp_v1 network file"/>
  <arg name="nodelet" default="false" doc="run sim_bridge and policy as nodelets in one manager"/>
  <arg name="realtime_factor" default="1.0" doc="lockstep: simulated time per wall time (0: as fast as possible)"/>
  <arg name="rviz" default="false" doc="open rviz with rviz/cassie.rviz"/>
  <arg name="respawn" default="true" doc="true: a sim_bridge or policy that dies is restarted (graph.launch); false: required, a death ends the launch"/>

  <param name="use_sim_time" value="$(eval mode == 'lockstep')"/>
  <group ns="cassie">
    <param name="robot_description" textfile="$(find cassie_irl)/urdf/cassie.urdf"/>
    <include file="$(find cassie_irl)/launch/graph.launch">
      <arg name="mode" value="$(arg mode)"/>
      <arg name="terrain" value="$(arg terrain)"/>
      <arg name="seed" value="$(arg seed)"/>
      <arg name="policy_mode" value="$(arg policy_mode)"/>
      <arg name="policy_file" value="$(arg policy_file)"/>
      <arg name="nodelet" value="$(arg nodelet)"/>
      <arg name="realtime_factor" value="$(arg realtime_factor)"/>
      <arg name="respawn" value="$(arg respawn)"/>
    </include>
    <!-- respawned: it only turns joint_states into /tf for viewers, nothing in the control loop waits on it -->
    <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher" respawn="true" respawn_delay="1.0"/>
  </group>

  <group if="$(arg rviz)">
    <!-- neither respawned nor required: a viewer; closing it ends nothing and does not bring it back -->
    <node pkg="rviz" type="rviz" name="rviz" args="-d $(find cassie_irl)/rviz/cassie.rviz" respawn="false" required="false"/>
  </group>
</launch>
