# sim_bridge's running figures, published once a second (wall clock) on ~stats.
std_msgs/Header header
string mode                    # lockstep | realtime
uint64 episode
uint64 control_steps           # total since start
uint64 missed_steps            # lockstep: PD target not in time (the last target was applied)
uint64 stale_targets           # targets dropped because their step/episode did not match
uint64 watchdog_trips          # realtime: times the command stream went stale (no valid target for
                               # realtime/command_timeout) and the damping command took over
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
float64 round_trip_median_us   # lockstep: state published -> matching PD target received
float64 round_trip_p99_us
uint64 round_trip_samples
