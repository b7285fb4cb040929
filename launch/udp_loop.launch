<?xml version="1.0"?>
<!-- The hardware path end to end on one machine: the policy node (unchanged) <-> cassie_udp_driver
     <-> UDP over loopback <-> cassie_udp_sim, the project's CassieSim behind Agility's packets in
     realtime (2 kHz). The policy acts on the driver's state: encoders and IMU from the packets,
     pelvis pose and velocity from the contact-aided invariant EKF - nothing of the simulator's
     ground truth crosses the wire.
       roslaunch cassie_irl udp_loop.launch                       # the expert walks
       roslaunch cassie_irl udp_loop.launch loss:=0.02 delay_ticks:=2 rviz:=true
       roslaunch cassie_irl udp_loop.launch model:=/path/to/menagerie/cassie.xml   # a Cassie model the
                                                    # project did not write (model_map: its name map) -->
<launch>
  <arg name="policy" default="expert" doc="expert | irl | a policy_mlp.yaml file (package-relative or absolute)"/>
  <arg name="phase" default="0" doc="the reference sample the robot starts on (and the policy's start_phase)"/>
  <arg name="loss" default="0.0" doc="cassie_udp_sim: probability a datagram is lost, each direction"/>
  <arg name="loss_seed" default="1" doc="cassie_udp_sim: the seed of the injected losses"/>
  <arg name="delay_ticks" default="0" doc="cassie_udp_sim: extra delay in 0.5 ms ticks, each direction"/>
  <arg name="sim_config" default="config/sim.yaml" doc="cassie_udp_sim: the CassieSim settings, hence the model"/>
  <arg name="model" default="" doc="cassie_udp_sim: non-empty: simulate this Cassie MJCF (one the project did not write) through model_map"/>
  <arg name="model_map" default="config/models/menagerie_cassie_map.yaml" doc="the name map of model"/>
  <arg name="port" default="25000" doc="cassie_udp_sim's port (the driver's robot_port)"/>
  <arg name="driver_port" default="25001" doc="the driver's port"/>
  <arg name="policy_priority" default="60" doc="SCHED_FIFO priority of the policy node's every thread (1-99; 0: normal scheduling), as on the robot's computer: a build or a training job beside it cannot hold a PD target back past the driver's 50 ms watchdog"/>
  <arg name="io_priority" default="70" doc="SCHED_FIFO priority of the driver's threads besides its loop (the PD-target intake; 1-79, below the loops' 80; 0: normal)"/>
  <arg name="rviz" default="false" doc="open rviz following the pelvis (rviz/walk.rviz)"/>
  <arg name="summary" default="" doc="non-empty: cassie_udp_sim writes its counters and the ground truth (pelvis, lowest height) to this YAML file every second"/>

  <arg name="policy_file" value="$(eval 'config/policies/expert_mlp.yaml' if policy == 'expert' else ('config/policies/irl_policy_mlp.yaml' if policy == 'irl' else policy))"/>
  <arg name="summary_option" value="$(eval '--summary ' + summary if summary else '')"/>
  <arg name="model_option" value="$(eval '--model ' + model + ' --model-map ' + model_map if model else '')"/>
  <param name="use_sim_time" value="false"/>
  <!-- the robot: on sample `phase` of the reference, frozen until the driver's first packet -->
  <!-- required: the robot; without it the loop has nothing to drive -->
  <node pkg="cassie_irl" type="cassie_udp_sim" name="cassie_udp_sim" output="screen" required="true"
        args="--config $(find cassie_irl)/config/udp_sim.yaml --mode realtime --start reference --wait-for-driver
              --port $(arg port) --loss $(arg loss) --loss-seed $(arg loss_seed) --delay-ticks $(arg delay_ticks) --sim-config $(arg sim_config)
              --reference-phase $(arg phase) --realtime-priority $(arg summary_option) $(arg model_option)"/>
  <group ns="cassie">
    <param name="robot_description" textfile="$(find cassie_irl)/urdf/cassie.urdf"/>
    <!-- required, as on the robot (udp_driver.launch): the only link to the robot -->
    <node pkg="cassie_irl" type="cassie_udp_driver" name="driver" output="screen" required="true">
      <rosparam command="load" file="$(find cassie_irl)/config/udp_driver.yaml"/>
      <param name="robot_port" value="$(arg port)"/>
      <param name="bind_port" value="$(arg driver_port)"/>
      <param name="realtime_priority" value="true"/>
      <param name="io_priority" value="$(arg io_priority)"/>
    </node>
    <!-- respawned: while it is gone the driver's 50 ms command watchdog damps the motors -->
    <node pkg="cassie_irl" type="policy" name="policy" output="screen" respawn="true" respawn_delay="0.5">
      <rosparam command="load" file="$(find cassie_irl)/config/policy.yaml"/>
      <param name="mode" value="imitation"/>
      <param name="policy_file" value="$(arg policy_file)"/>
      <param name="start_phase" value="$(arg phase)"/>
      <param name="realtime_priority" value="$(arg policy_priority)"/>
    </node>
    <!-- respawned: it only turns joint_states into /tf for viewers, nothing in the control loop waits on it -->
    <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher" respawn="true" respawn_delay="1.0"/>
  </group>
  <group if="$(arg rviz)">
    <!-- neither respawned nor required: a viewer; closing it ends nothing and does not bring it back -->
    <node pkg="rviz" type="rviz" name="rviz" args="-d $(find cassie_irl)/rviz/walk.rviz" respawn="false" required="false"/>
  </group>
</launch>
