# sim_bridge's running figures, published once a second (wall clock) on ~stats.
std_msgs/Header header
string mode                    # lockstep | realtime
uint64 episode
uint64 control_steps           # total since start
uint64 missed_steps            # lockstep: PD target not in time (the last target was applied)
uint64 stale_targets           # targets dropped because their step/episode did not match
uint64 watchdog_trips          # realtime: times the command stream went stale (no valid target for
                               # realtime/command_timeout) and the damping command took over; the
                               # damping before the first target ever came is not a trip
uint64 states_unanswered       # realtime: states whose PD target had not come when the next state
                               # went out, counted from the first answered state on (a done state,
                               # followed at once by the next episode's first, is not counted)
uint64 rejected_targets        # targets refused by the intake check (wrong size, non-finite, out of
                               # range, unknown mode): never applied, the last valid target stays
uint64 foreign_targets         # targets dropped because their publisher is not ~accept_targets_from
uint64 physics_steps
# over the last window (since the previous message)
float64 window_s
float64 control_rate_hz        # state messages per second
float64 physics_rate_hz        # PD-loop ticks per second
float64 tick_jitter_us         # realtime: std of the PD-loop tick period
float64 tick_late_max_us       # realtime: worst lateness of a tick against its deadline
float64 round_trip_median_us   # state published -> the PD target answering it (its episode and step)
float64 round_trip_p99_us
uint64 round_trip_samples
# the robot side's realtime loop (sim_bridge realtime, cassie_udp_driver): include/cassie_irl/ros/robot_side.h
string robot                   # what the robot is (CassieSim <model>, Cassie at <address>)
uint64 robot_silent            # times no reading came from the robot within the loop's timeout:
                               # no torque is sent until it returns
uint64 faulty_readings         # readings with non-finite or out-of-range values: damping
uint64 motors_disabled_ticks   # ticks with the robot's motors disabled (radio SA switch / STO)
float64 tick_work_p99_us       # the loop's work per tick, reading in -> command out (p99)
float64 tick_work_max_us
# the link to the robot over the window (UDP: cassie_out_t in, cassie_user_in_t out; sim: 0)
uint64 link_packets_in
uint64 link_packets_out
uint64 link_packets_dropped    # wrong length, stale or out-of-order datagrams
float64 link_round_trip_median_us  # command sent -> the reading that acknowledges it
float64 link_round_trip_p99_us
