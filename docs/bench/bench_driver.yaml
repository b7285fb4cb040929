bench_record_v1:
  bench: "bench_driver"
  command: "catkin_ws/devel/lib/cassie_irl/bench_driver --seconds 10 --out docs/bench/bench_driver.yaml"
  commit: "c7aaf4c+dirty"
  machine: "2 cores, 23 GiB, AMD EPYC"
  date: "2026-12-15T18:29:50Z"
  load_before: 1.37
  load_after: 1.32
  figures:
    robot_seconds: 10
    ticks: 20000
    silent_reads: 0
    walked_m: 7.36688
    fell_at_s: -1
    simulator_late_ticks: 75
    tick_period_median_us: 499.668
    tick_period_p99_us: 585.109
    tick_period_max_us: 3848.38
    pd_law_torque_packet_out_median_us: 3.457
    pd_law_torque_packet_out_p99_us: 45.927
    pd_law_torque_packet_out_max_us: 142.45
    estimator_update_median_us: 18.515
    estimator_update_p99_us: 31.259
    estimator_update_max_us: 103.416
    policy_median_us: 40.747
    policy_p99_us: 80.432
    policy_max_us: 138.252
    link_round_trip_median_us: 472.876
    link_round_trip_p99_us: 552.648
    link_round_trip_max_us: 3701.03
    tick_period_jitter_us: 92.6109
    worst_lateness_us: 3348.38
  units:
    robot_seconds: "s of robot time"
    ticks: "ticks"
    silent_reads: "reads"
    walked_m: "m"
    fell_at_s: "s (< 0: never)"
    simulator_late_ticks: "ticks"
    tick_period_median_us: "us"
    tick_period_p99_us: "us"
    tick_period_max_us: "us"
    pd_law_torque_packet_out_median_us: "us"
    pd_law_torque_packet_out_p99_us: "us"
    pd_law_torque_packet_out_max_us: "us"
    estimator_update_median_us: "us"
    estimator_update_p99_us: "us"
    estimator_update_max_us: "us"
    policy_median_us: "us"
    policy_p99_us: "us"
    policy_max_us: "us"
    link_round_trip_median_us: "us"
    link_round_trip_p99_us: "us"
    link_round_trip_max_us: "us"
    tick_period_jitter_us: "us (std)"
    worst_lateness_us: "us (period - 500 us)"
  notes:
    run: "config/policies/expert_mlp.yaml, realtime, model the project's, realtime priority off"
