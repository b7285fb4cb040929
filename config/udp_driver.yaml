# cassie_udp_driver (loaded into its private namespace by launch/udp_loop.launch and
# launch/udp_driver.launch). Loopback defaults: the driver faces cassie_udp_sim on this machine;
# config/hardware/cassie_robot.yaml overrides the addresses for a real Cassie. The node prints
# every value and marks the defaulted ones.
bind_address: 127.0.0.1        # the user computer's address (on the robot's network: 10.10.10.100)
bind_port: 25001
robot_address: 127.0.0.1       # the robot's Target PC (10.10.10.3) or cassie_udp_sim
robot_port: 25000
tick_rate: 2000.0              # Hz: the robot's PD loop; the driver answers every state packet
ticks_per_control_period: 60   # a CassieState every 60 ticks (30 ms, the policy's 33.3 Hz)
calibration: ""                # encoder zeros (config/hardware/calibration.yaml format); "": identity
estimator_config: config/estimator.yaml  # the contact-aided invariant EKF (pelvis pose and velocity)
model_path: urdf/cassie.xml    # joint ranges: the reading's range check and the target limits
joint_range_margin: 0.3        # rad beyond a joint's range before a reading is refused (damping)
max_joint_speed: 60.0          # rad/s beyond which a reading is refused (damping)
announce_period: 0.01          # s between zero-torque packets while the robot is silent
restart_silence: 0.5           # s: a silence this long means the robot restarted: a new episode (step 0)
                               # and a fresh estimate; a shorter one (a stall) continues the episode
realtime_priority: false       # SCHED_FIFO 80 for the loop (needs rtprio for the user)
io_priority: 0                 # 1-79: the node's other threads (roscpp's target intake, timers) under SCHED_FIFO; 0: off
wait_for_policy: true          # send nothing (the robot's heartbeat keeps its torque at zero) until a
                               # policy subscribes to the state and publishes PD targets
# the robot side (include/cassie_irl/ros/robot_side.h), as sim_bridge's
command_timeout: 0.05          # s without a valid PD target -> damping until targets return
accept_targets_from: policy    # the node whose targets are applied (relative to the namespace)
target_limits:
  position_margin: 0.1
  max_velocity: 20.0
  max_kp: 1000.0
  max_kd: 100.0
  max_torque_scale: 3.0
publish_ecosystem: true        # joint_states, imu, odom, foot wrenches, tf
ecosystem_decimation: 1
