seconds: 1800.04
period_s: 10.0
samples: 180
warmup_share: 0.2
nominal_state_hz: 33.333333333333336
fifo: true
nodes:
  /cassie/sim_bridge:
    seen: true
    rss_warm_mb: 29.37
    rss_end_mb: 29.37
    rss_peak_mb: 29.37
    growth_mb: 0.0
    growth_mb_per_h: 0.0
    cpu_mean_pct: 9.9
  /cassie/policy:
    seen: true
    rss_warm_mb: 64.56
    rss_end_mb: 64.57
    rss_peak_mb: 64.57
    growth_mb: 0.01
    growth_mb_per_h: 0.02
    cpu_mean_pct: 2.8
  /cassie/reward_net:
    seen: true
    rss_warm_mb: 68.23
    rss_end_mb: 68.27
    rss_peak_mb: 68.27
    growth_mb: 0.04
    growth_mb_per_h: 0.09
    cpu_mean_pct: 0.9
  /cassie/feature_attribution:
    seen: true
    rss_warm_mb: 227.99
    rss_end_mb: 228.03
    rss_peak_mb: 228.03
    growth_mb: 0.04
    growth_mb_per_h: 0.1
    cpu_mean_pct: 6.4
  /record_walk:
    seen: true
    rss_warm_mb: 21.38
    rss_end_mb: 21.43
    rss_peak_mb: 21.43
    growth_mb: 0.05
    growth_mb_per_h: 0.14
    cpu_mean_pct: 1.1
  /rosout:
    seen: true
    rss_warm_mb: 11.34
    rss_end_mb: 11.34
    rss_peak_mb: 11.34
    growth_mb: 0.0
    growth_mb_per_h: 0.01
    cpu_mean_pct: 0.1
streams:
  state:
    messages: 60087
    mean_hz: 33.383
    min_hz: 33.292
    max_hz: 33.5
  pd_target:
    messages: 60093
    mean_hz: 33.385
    min_hz: 33.292
    max_hz: 33.5
  reward:
    messages: 59987
    mean_hz: 33.327
    min_hz: 33.2
    max_hz: 33.4
  attribution:
    messages: 59987
    mean_hz: 33.327
    min_hz: 33.2
    max_hz: 33.4
state_rate_error_pct: 0.149
state_rate_worst_window_error_pct: 0.5
sim_bridge:
  control_steps: 60319
  physics_steps: 3613070
  states_unanswered: 0
  states_in_windows: 60084
  watchdog_trips: 6
  rejected_targets: 0
  foreign_targets: 0
  episodes: 101
  physics_rate_hz_mean: 1999.49
  tick_late_max_us: 25929.7
  tick_late_max_us_restart_windows: 6882.9
  tick_late_max_us_steady_windows: 25929.7
  round_trip_median_us: 439.1
  round_trip_p99_us_worst_window: 22939.4
bag_mb: 92.2
bag_check:
  states: 60347
  checked: 60217
  unanswered: 0
  answer_latency_ms_median: 0.015
  answer_latency_ms_p99: 1.684
  answer_latency_ms_p999: 3.453
  answer_latency_ms_max: 6.376
# added by hand when committing (soak_monitor.py does not write them):
commit: "540ced3 (the checkout and the nodes' build when the soak started; soak.sh --fifo, so the policy node under SCHED_FIFO 70, sim_bridge's intake at 60, its loop at 80)"
machine: "2 vCPUs (AMD EPYC), 23 GiB, Debian 12; beside the adaptation study's training at nice 19 (runs 24-26, both cores), short builds, report regenerations and evaluations (2026-12-24 09:24-09:54 UTC)"
