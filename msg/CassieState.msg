# One reading of Cassie: what its sensors and state estimator report, at the end of a control
# period. Published by sim_bridge (or a hardware driver) on /cassie/state.
# Units SI: m, rad, s, N, N m. Joint order: model/cassie_layout.h kJointNames (14), motor order:
# kMotorNames (10). Frames: "world" is the fixed odometry frame (z up), "pelvis" the robot base.
#
# header.stamp: simulated time (lockstep, monotonic across episodes; /clock carries it) or wall
#   time (realtime / hardware) of the reading; header.frame_id: world
std_msgs/Header header
uint64 episode                 # episodes since the bridge started (0 first)
uint64 step                    # control steps since the episode started (0: the reset state)
float64 episode_time           # s since the episode started

float64[] joint_position       # 14, rad
float64[] joint_velocity       # 14, rad/s
float64[] motor_torque         # 10, joint-side torque delivered by each motor, N m

# IMU at the pelvis (frame "pelvis")
geometry_msgs/Quaternion imu_orientation   # pelvis in world
geometry_msgs/Vector3 imu_angular_velocity # rad/s, pelvis frame
geometry_msgs/Vector3 imu_linear_acceleration  # specific force, m/s^2, pelvis frame (+9.81 z at rest)

# state estimate of the pelvis origin
geometry_msgs/Pose pelvis_pose             # in world
geometry_msgs/Vector3 pelvis_linear_velocity   # m/s, world frame
geometry_msgs/Vector3 pelvis_angular_velocity  # rad/s, pelvis frame

# per foot [left, right]: ground contact wrench on the foot (world frame, torque about the foot
# point), the foot point's position (world), touch force (N)
geometry_msgs/Wrench[] foot_wrench         # 2
geometry_msgs/Point[] foot_position        # 2
float64[] foot_touch                       # 2

# whole body (world frame)
geometry_msgs/Point com_position
geometry_msgs/Vector3 com_velocity
geometry_msgs/Vector3 angular_momentum     # about the CoM, kg m^2/s

bool on_gantry

# episode end: done is true on the last state of an episode
uint8 DONE_NONE = 0
uint8 DONE_FELL = 1        # pelvis below fall_height
uint8 DONE_TIME_LIMIT = 2  # max_episode_steps reached
uint8 DONE_UNSTABLE = 3    # the physics diverged
bool done
uint8 done_reason
string done_message
