<?xml version="1.0"?>
<!-- Replays a recorded bag with its clock, into whatever analysis nodes run beside it (and rviz
     on request); the recorded /tf makes robot_state_publisher unnecessary.
       roslaunch cassie_irl replay.launch bag:=/tmp/cassie.bag rviz:=true -->
<launch>
  <arg name="bag" doc="bag file to play (absolute path)"/>
  <arg name="rate" default="1.0" doc="playback rate factor"/>
  <arg name="rviz" default="false" doc="open rviz with rviz/cassie.rviz"/>

  <param name="use_sim_time" value="true"/>
  <param name="cassie/robot_description" textfile="$(find cassie_irl)/urdf/cassie.urdf"/>
  <!-- required: the end of the bag ends the replay -->
  <node pkg="rosbag" type="play" name="play" args="--clock -r $(arg rate) $(arg bag)" output="screen" required="true"/>
  <group if="$(arg rviz)">
    <!-- neither respawned nor required: a viewer; closing it ends nothing and does not bring it back -->
    <node pkg="rviz" type="rviz" name="rviz" args="-d $(find cassie_irl)/rviz/cassie.rviz" respawn="false" required="false"/>
  </group>
</launch>
