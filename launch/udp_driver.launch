<?xml version="1.0"?>
<!-- cassie_udp_driver alone, against a robot: a real Cassie (robot:=true loads
     config/hardware/cassie_robot.yaml: bind 10.10.10.100:25001, robot 10.10.10.3:25000) or any
     address. The policy node is the same as in simulation; start it with policy:=expert once the
     robot hangs on its gantry with the SA switch off, then enable the motors on the radio.
       roslaunch cassie_irl udp_driver.launch robot:=true
       roslaunch cassie_irl udp_driver.launch robot:=true policy:=expert
       roslaunch cassie_irl udp_driver.launch robot_address:=192.168.1.20 bind_address:=192.168.1.10 -->
<launch>
  <arg name="robot" default="false" doc="true: the robot's published addresses (config/hardware/cassie_robot.yaml)"/>
  <arg name="robot_address" default="" doc="non-empty: the robot's address (overrides)"/>
  <arg name="bind_address" default="" doc="non-empty: this computer's address on the robot's network (overrides)"/>
  <arg name="policy" default="" doc="empty: the driver only; expert | irl | a policy_mlp.yaml: also the policy node (mode imitation)"/>
  <arg name="phase" default="0" doc="the policy's start_phase"/>
  <arg name="policy_priority" default="60" doc="SCHED_FIFO priority of the policy node's every thread (1-99; 0: normal scheduling); warned and ignored without rtprio"/>
  <arg name="io_priority" default="70" doc="SCHED_FIFO priority of the driver's threads besides its loop (the PD-target intake; 1-79, below the loop's 80; 0: normal)"/>

  <arg name="policy_file" value="$(eval 'config/policies/expert_mlp.yaml' if policy == 'expert' else ('config/policies/irl_policy_mlp.yaml' if policy == 'irl' else policy))"/>
  <param name="use_sim_time" value="false"/>
  <group ns="cassie">
    <param name="robot_description" textfile="$(find cassie_irl)/urdf/cassie.urdf"/>
    <!-- required: the robot's only link; its death ends the launch (the robot's heartbeat zeroes the torque) rather than reconnecting to a robot in an unknown state -->
    <node pkg="cassie_irl" type="cassie_udp_driver" name="driver" output="screen" required="true">
      <rosparam command="load" file="$(find cassie_irl)/config/udp_driver.yaml"/>
      <rosparam if="$(arg robot)" command="load" file="$(find cassie_irl)/config/hardware/cassie_robot.yaml"/>
      <param if="$(eval robot_address != '')" name="robot_address" value="$(arg robot_address)"/>
      <param if="$(eval bind_address != '')" name="bind_address" value="$(arg bind_address)"/>
      <param name="io_priority" value="$(arg io_priority)"/>
    </node>
    <!-- respawned: while it is gone the driver's 50 ms command watchdog damps the motors -->
    <node if="$(eval policy != '')" pkg="cassie_irl" type="policy" name="policy" output="screen" respawn="true" respawn_delay="0.5">
      <rosparam command="load" file="$(find cassie_irl)/config/policy.yaml"/>
      <param name="mode" value="imitation"/>
      <param name="policy_file" value="$(arg policy_file)"/>
      <param name="start_phase" value="$(arg phase)"/>
      <param name="realtime_priority" value="$(arg policy_priority)"/>
    </node>
    <!-- respawned: it only turns joint_states into /tf for viewers, nothing in the control loop waits on it -->
    <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher" respawn="true" respawn_delay="1.0"/>
  </group>
</launch>
