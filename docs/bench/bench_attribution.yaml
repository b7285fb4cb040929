bench_record_v1:
  bench: "bench_attribution"
  command: "catkin_ws/devel/lib/cassie_irl/bench_attribution --seconds 3 --out docs/bench/bench_attribution.yaml"
  commit: "c7aaf4c+dirty"
  machine: "2 cores, 23 GiB, AMD EPYC"
  date: "2026-12-15T18:29:39Z"
  load_before: 1.44
  load_after: 1.37
  figures:
    features_us: 3.47384
    model_forward_us: 126.681
    ig_us: 1263.36
    per_step_us: 1360.94
    live_attributions_per_s: 734.789
    live_times_real_time: 22.0437
    offline_attributions_per_s: 992.537
    completeness_zero_baseline_median: 0.000651445
    completeness_zero_baseline_max: 0.00550671
    completeness_mean_baseline_median: 8.62088e-05
    completeness_mean_baseline_max: 0.0180612
  units:
    features_us: "us"
    model_forward_us: "us"
    ig_us: "us (F(x) and F(x') included)"
    per_step_us: "us (features + IG)"
    live_attributions_per_s: "attributions/s"
    live_times_real_time: "x real time at 33.3 Hz (aim >= 10)"
    offline_attributions_per_s: "attributions/s"
    completeness_zero_baseline_median: "|delta| / |F(x) - F(x')|"
    completeness_zero_baseline_max: "|delta| / |F(x) - F(x')|"
    completeness_mean_baseline_median: "|delta| / |F(x) - F(x')|"
    completeness_mean_baseline_max: "|delta| / |F(x) - F(x')|"
  notes:
    model: "qmix mixer, softplus weights, 50 IG steps, 1 thread(s)"
