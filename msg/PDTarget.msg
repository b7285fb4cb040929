# The command Cassie's motor drives take: per motor a PD set point and feed-forward torque,
#   tau = kp (position - q) + kd (velocity - qd) + torque      (joint side, before the gear)
# run by the driver at 2 kHz until the next command. Published by the policy node on
# /cassie/pd_target. Motor order: model/cassie_layout.h kMotorNames (10).
#
# header.stamp: the stamp of the CassieState this answers
std_msgs/Header header
uint64 episode          # the CassieState.episode this answers
uint64 step             # the CassieState.step this answers (lockstep matches on it)

float64[] position      # 10, rad
float64[] velocity      # 10, rad/s
float64[] kp            # 10, N m/rad, >= 0
float64[] kd            # 10, N m s/rad, >= 0
float64[] torque        # 10, feed-forward, N m

uint8 MODE_CONTROL = 0  # the controller's output
uint8 MODE_DAMPING = 1  # safety fallback: kp = 0, tau = kd (0 - qd)
uint8 mode
