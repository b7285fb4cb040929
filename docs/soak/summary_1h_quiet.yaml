seconds: 3600.03
period_s: 10.0
samples: 360
warmup_share: 0.2
nominal_state_hz: 33.333333333333336
nodes:
  /cassie/sim_bridge:
    seen: true
    rss_warm_mb: 29.3
    rss_end_mb: 29.3
    rss_peak_mb: 29.3
    growth_mb: 0.0
    growth_mb_per_h: 0.0
    cpu_mean_pct: 8.4
  /cassie/policy:
    seen: true
    rss_warm_mb: 64.44
    rss_end_mb: 64.44
    rss_peak_mb: 64.44
    growth_mb: 0.0
    growth_mb_per_h: 0.0
    cpu_mean_pct: 1.6
  /cassie/reward_net:
    seen: true
    rss_warm_mb: 68.21
    rss_end_mb: 68.24
    rss_peak_mb: 68.24
    growth_mb: 0.02
    growth_mb_per_h: 0.03
    cpu_mean_pct: 0.8
  /cassie/feature_attribution:
    seen: true
    rss_warm_mb: 227.95
    rss_end_mb: 227.97
    rss_peak_mb: 227.97
    growth_mb: 0.02
    growth_mb_per_h: 0.02
    cpu_mean_pct: 5.3
  /record_walk:
    seen: true
    rss_warm_mb: 21.3
    rss_end_mb: 21.37
    rss_peak_mb: 21.37
    growth_mb: 0.07
    growth_mb_per_h: 0.09
    cpu_mean_pct: 0.9
  /rosout:
    seen: true
    rss_warm_mb: 11.28
    rss_end_mb: 11.28
    rss_peak_mb: 11.28
    growth_mb: 0.0
    growth_mb_per_h: 0.0
    cpu_mean_pct: 0.1
streams:
  state:
    messages: 120201
    mean_hz: 33.389
    min_hz: 33.3
    max_hz: 33.5
  pd_target:
    messages: 120201
    mean_hz: 33.389
    min_hz: 33.3
    max_hz: 33.5
  reward:
    messages: 120001
    mean_hz: 33.333
    min_hz: 33.297
    max_hz: 33.4
  attribution:
    messages: 120001
    mean_hz: 33.333
    min_hz: 33.297
    max_hz: 33.4
state_rate_error_pct: 0.167
state_rate_worst_window_error_pct: 0.5
sim_bridge:
  control_steps: 120402
  physics_steps: 7211996
  states_unanswered: 0
  states_in_windows: 120166
  watchdog_trips: 0
  rejected_targets: 0
  foreign_targets: 0
  episodes: 202
  physics_rate_hz_mean: 2000.0
  tick_late_max_us: 2452.9
  tick_late_max_us_restart_windows: 1147.2
  tick_late_max_us_steady_windows: 2452.9
  round_trip_median_us: 875.2
  round_trip_p99_us_worst_window: 4493.3
bag_mb: 184.0
bag_check:
  states: 120454
  checked: 120213
  unanswered: 0
  answer_latency_ms_median: 0.491
  answer_latency_ms_p99: 1.54
  answer_latency_ms_p999: 2.329
  answer_latency_ms_max: 3.845
# added by hand when committing (soak_monitor.py does not write them):
commit: 20eae53 (the checkout and the nodes' build when the soak started; bag_check from scripts/soak_bag_check.py on its bag afterwards)
machine: 2 vCPUs (AMD EPYC), 23 GiB, Debian 12; nothing else running (2026-12-24 07:46-08:46 UTC)
