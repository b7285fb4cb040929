seconds: 900.07
period_s: 10.0
samples: 90
warmup_share: 0.2
nominal_state_hz: 33.333333333333336
nodes:
  /cassie/sim_bridge:
    seen: true
    rss_warm_mb: 28.15
    rss_end_mb: 28.16
    rss_peak_mb: 28.16
    growth_mb: 0.01
    growth_mb_per_h: 0.04
    cpu_mean_pct: 20.6
  /cassie/policy:
    seen: true
    rss_warm_mb: 63.63
    rss_end_mb: 63.64
    rss_peak_mb: 63.64
    growth_mb: 0.01
    growth_mb_per_h: 0.04
    cpu_mean_pct: 3.5
  /cassie/reward_net:
    seen: true
    rss_warm_mb: 67.34
    rss_end_mb: 67.36
    rss_peak_mb: 67.36
    growth_mb: 0.02
    growth_mb_per_h: 0.12
    cpu_mean_pct: 1.8
  /cassie/feature_attribution:
    seen: true
    rss_warm_mb: 227.3
    rss_end_mb: 227.3
    rss_peak_mb: 227.3
    growth_mb: 0.0
    growth_mb_per_h: 0.0
    cpu_mean_pct: 10.0
  /record_walk:
    seen: true
    rss_warm_mb: 21.15
    rss_end_mb: 21.21
    rss_peak_mb: 21.21
    growth_mb: 0.06
    growth_mb_per_h: 0.3
    cpu_mean_pct: 2.4
  /rosout:
    seen: true
    rss_warm_mb: 11.28
    rss_end_mb: 11.28
    rss_peak_mb: 11.28
    growth_mb: 0.0
    growth_mb_per_h: 0.02
    cpu_mean_pct: 0.3
streams:
  state:
    messages: 30019
    mean_hz: 33.347
    min_hz: 32.9
    max_hz: 33.5
  pd_target:
    messages: 30096
    mean_hz: 33.427
    min_hz: 33.2
    max_hz: 34.7
  reward:
    messages: 29970
    mean_hz: 33.291
    min_hz: 32.899
    max_hz: 33.4
  attribution:
    messages: 29970
    mean_hz: 33.291
    min_hz: 32.9
    max_hz: 33.4
state_rate_error_pct: 0.041
state_rate_worst_window_error_pct: 1.3
sim_bridge:
  control_steps: 30387
  physics_steps: 1820034
  states_unanswered: 187
  states_in_windows: 30017
  watchdog_trips: 25
  rejected_targets: 0
  foreign_targets: 0
  episodes: 53
  physics_rate_hz_mean: 1997.83
  tick_late_max_us: 101820.6
  tick_late_max_us_restart_windows: 7941.3
  tick_late_max_us_steady_windows: 101820.6
  round_trip_median_us: 4560.5
  round_trip_p99_us_worst_window: 108951.0
bag_mb: 46.4
