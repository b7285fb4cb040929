<?xml version="1.0"?>
<!-- The graph benchmark (bench/bench_graph.cpp): sim_bridge + policy as nodes or nodelets, and
     the bench node printing control steps/s against in-process, round trip, realtime rates.
       roslaunch cassie_irl bench_graph.launch transport:=tcpros
       roslaunch cassie_irl bench_graph.launch transport:=nodelet
       roslaunch cassie_irl bench_graph.launch mode:=realtime -->
<launch>
  <arg name="transport" default="tcpros" doc="tcpros (two nodes) | nodelet (one manager)"/>
  <arg name="mode" default="lockstep" doc="lockstep (throughput, round trip) | realtime (rates, jitter)"/>
  <arg name="steps" default="3000" doc="lockstep: measured control steps"/>
  <arg name="warmup" default="100" doc="lockstep: control steps before measuring"/>
  <arg name="seconds" default="5" doc="realtime: seconds measured"/>
  <arg name="out" default="" doc="write the figures to this YAML file too (e.g. $(find cassie_irl)/docs/bench/bench_graph_tcpros.yaml); empty: print only"/>
  <arg name="policy_mode" default="hold" doc="controller of the policy node and of the in-process loop: hold (fixed targets: isolates the transport) | stand (balancing controller, its IK included)"/>

  <group ns="cassie">
    <include file="$(find cassie_irl)/launch/graph.launch">
      <arg name="mode" value="$(arg mode)"/>
      <arg name="nodelet" value="$(eval transport == 'nodelet')"/>
      <arg name="wait_for_subscribers" value="2"/>
      <!-- required, not respawned: a restarted node would spoil the measurement -->
      <arg name="respawn" value="false"/>
      <arg name="max_control_steps" value="$(eval warmup + steps + 5 if mode == 'lockstep' else 0)"/>
      <arg name="policy_mode" value="$(arg policy_mode)"/>
    </include>
    <!-- required: its exit (the figures printed, or an error) ends the benchmark -->
    <node pkg="cassie_irl" type="bench_graph" name="bench_graph" output="screen" required="true">
      <param name="mode" value="$(arg mode)"/>
      <param name="transport" value="$(arg transport)"/>
      <param name="policy_mode" value="$(arg policy_mode)"/>
      <param name="steps" value="$(arg steps)"/>
      <param name="warmup" value="$(arg warmup)"/>
      <param name="seconds" value="$(arg seconds)"/>
      <param name="stats_topic" value="sim_bridge/stats"/>
      <param name="out" value="$(arg out)"/>
    </node>
  </group>
</launch>
