bench_record_v1:
  bench: "bench_graph"
  command: "roslaunch cassie_irl bench_graph.launch transport:=nodelet out:=docs/bench/bench_graph_nodelet.yaml"
  commit: "c7aaf4c+dirty"
  machine: "2 cores, 23 GiB, AMD EPYC"
  date: "2026-12-15T18:30:24Z"
  load_before: 1.22
  load_after: 1.1
  figures:
    lockstep_graph_steps_per_s: 494.69
    lockstep_in_process_steps_per_s: 553.969
    lockstep_ratio_graph_over_in_process: 0.892991
    round_trip_median_us: 158.801
    round_trip_p99_us: 2329.38
    missed_steps: 0
  units:
    lockstep_graph_steps_per_s: "control steps/s"
    lockstep_in_process_steps_per_s: "control steps/s"
    lockstep_ratio_graph_over_in_process: "x"
    round_trip_median_us: "us"
    round_trip_p99_us: "us (worst 1 s window)"
    missed_steps: "steps"
  notes:
    mode: "lockstep, nodelet, policy hold, 3000 control steps after 100 warm-up"
