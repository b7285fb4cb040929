bench_record_v1:
  bench: "bench_policy"
  command: "catkin_ws/devel/lib/cassie_irl/bench_policy --out docs/bench/bench_policy.yaml"
  commit: "c7aaf4c+dirty"
  machine: "2 cores, 23 GiB, AMD EPYC"
  date: "2026-12-15T18:21:59Z"
  load_before: 2.06
  load_after: 1.98
  figures:
    calls: 80000
    double_median_us: 22.913
    double_p99_us: 58.631
    float32_median_us: 8.867
    float32_p99_us: 34.355
    ratio_double_over_float32: 2.58408
    max_output_difference: 1.32888e-06
  units:
    calls: "calls per variant"
    double_median_us: "us"
    double_p99_us: "us"
    float32_median_us: "us"
    float32_p99_us: "us"
    ratio_double_over_float32: "x"
    max_output_difference: "absolute (aim <= 1e-5)"
  notes:
    policy: "config/policies/expert_mlp.yaml (mlp 69->256->256->10)"
