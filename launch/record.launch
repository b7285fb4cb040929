<?xml version="1.0"?>
<!-- The sim graph (sim.launch) and rosbag recording every topic to one bag.
       roslaunch cassie_irl record.launch bag:=/tmp/cassie.bag duration:=5
     Replay: roslaunch cassie_irl replay.launch bag:=/tmp/cassie.bag -->
<launch>
  <arg name="bag" doc="output bag file (absolute path)"/>
  <arg name="duration" default="0" doc="seconds to record (simulated time in lockstep); 0: until stopped"/>
  <arg name="mode" default="lockstep" doc="sim_bridge mode: lockstep | realtime"/>
  <arg name="terrain" default="flat" doc="flat | random | gradual | gravel | sine"/>
  <arg name="seed" default="0" doc="terrain seed"/>
  <arg name="policy_mode" default="stand" doc="policy node mode: stand | policy"/>
  <arg name="policy_file" default="" doc="mode policy: a cassie_irl_mlp_v1 network file"/>
  <arg name="rviz" default="false" doc="open rviz too"/>
  <arg name="nodelet" default="false" doc="run sim_bridge and policy as nodelets in one manager"/>
  <arg name="realtime_factor" default="1.0" doc="lockstep: simulated time per wall time (0: as fast as possible)"/>

  <include file="$(find cassie_irl)/launch/sim.launch">
    <arg name="mode" value="$(arg mode)"/>
    <arg name="terrain" value="$(arg terrain)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="policy_mode" value="$(arg policy_mode)"/>
    <arg name="policy_file" value="$(arg policy_file)"/>
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="nodelet" value="$(arg nodelet)"/>
    <arg name="realtime_factor" value="$(arg realtime_factor)"/>
  </include>
  <!-- not respawned (a restarted rosbag record -O would overwrite the bag) and not required (with duration it ends when done; the graph stays up) -->
  <group if="$(eval duration > 0)">
    <node pkg="rosbag" type="record" name="record" args="-a -O $(arg bag) --duration=$(arg duration)" output="screen"
          respawn="false" required="false"/>
  </group>
  <group unless="$(eval duration > 0)">
    <node pkg="rosbag" type="record" name="record" args="-a -O $(arg bag)" output="screen" respawn="false" required="false"/>
  </group>
</launch>
