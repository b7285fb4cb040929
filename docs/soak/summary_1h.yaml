seconds: 3608.18
period_s: 10.0
samples: 360
warmup_share: 0.2
nominal_state_hz: 33.333333333333336
nodes:
  /cassie/sim_bridge:
    seen: true
    rss_warm_mb: 29.19
    rss_end_mb: 29.19
    rss_peak_mb: 29.19
    growth_mb: 0.0
    growth_mb_per_h: 0.0
    cpu_mean_pct: 13.0
  /cassie/policy:
    seen: true
    rss_warm_mb: 64.54
    rss_end_mb: 64.54
    rss_peak_mb: 64.54
    growth_mb: 0.0
    growth_mb_per_h: 0.0
    cpu_mean_pct: 3.2
  /cassie/reward_net:
    seen: true
    rss_warm_mb: 68.27
    rss_end_mb: 68.29
    rss_peak_mb: 68.29
    growth_mb: 0.02
    growth_mb_per_h: 0.03
    cpu_mean_pct: 1.7
  /cassie/feature_attribution:
    seen: true
    rss_warm_mb: 228.03
    rss_end_mb: 228.05
    rss_peak_mb: 228.05
    growth_mb: 0.03
    growth_mb_per_h: 0.03
    cpu_mean_pct: 9.6
  /record_walk:
    seen: true
    rss_warm_mb: 21.32
    rss_end_mb: 21.42
    rss_peak_mb: 21.42
    growth_mb: 0.09
    growth_mb_per_h: 0.12
    cpu_mean_pct: 2.2
  /rosout:
    seen: true
    rss_warm_mb: 11.34
    rss_end_mb: 11.34
    rss_peak_mb: 11.34
    growth_mb: 0.0
    growth_mb_per_h: 0.0
    cpu_mean_pct: 0.3
streams:
  state:
    messages: 120124
    mean_hz: 33.304
    min_hz: 19.577
    max_hz: 33.5
  pd_target:
    messages: 120254
    mean_hz: 33.343
    min_hz: 20.171
    max_hz: 34.799
  reward:
    messages: 119924
    mean_hz: 33.248
    min_hz: 19.637
    max_hz: 33.4
  attribution:
    messages: 119924
    mean_hz: 33.248
    min_hz: 19.637
    max_hz: 33.4
state_rate_error_pct: -0.088
state_rate_worst_window_error_pct: 41.269
sim_bridge:
  control_steps: 120474
  physics_steps: 7216142
  states_unanswered: 661   # the old estimate (nominal rate x window minus round-trip samples per 1-s window, negatives clipped): it counts rounding as unanswered states; superseded by sim_bridge's own count (BridgeStats.states_unanswered, 20eae53)
  states_in_windows: 120103
  watchdog_trips: 40
  rejected_targets: 0
  foreign_targets: 0
  episodes: 204
  physics_rate_hz_mean: 1997.5
  tick_late_max_us: 101871.3
  tick_late_max_us_restart_windows: 19707.1
  tick_late_max_us_steady_windows: 101871.3
  round_trip_median_us: 4073.8
  round_trip_p99_us_worst_window: 6561543.8
bag_mb: 184.1
# added by hand when committing (soak_monitor.py does not write them):
commit: 1256818 (the checkout when the soak started; its nodes built from the sources of 7c0abe9, which it shares)
machine: 2 vCPUs (AMD EPYC), 23 GiB, Debian 12; beside the adaptation study's training at nice 19
