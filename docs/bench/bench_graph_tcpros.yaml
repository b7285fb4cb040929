bench_record_v1:
  bench: "bench_graph"
  command: "roslaunch cassie_irl bench_graph.launch transport:=tcpros out:=docs/bench/bench_graph_tcpros.yaml"
  commit: "c7aaf4c+dirty"
  machine: "2 cores, 23 GiB, AMD EPYC"
  date: "2026-12-15T18:30:07Z"
  load_before: 1.29
  load_after: 1.22
  figures:
    lockstep_graph_steps_per_s: 422.809
    lockstep_in_process_steps_per_s: 514.525
    lockstep_ratio_graph_over_in_process: 0.821746
    round_trip_median_us: 348.531
    round_trip_p99_us: 988.734
    missed_steps: 0
  units:
    lockstep_graph_steps_per_s: "control steps/s"
    lockstep_in_process_steps_per_s: "control steps/s"
    lockstep_ratio_graph_over_in_process: "x"
    round_trip_median_us: "us"
    round_trip_p99_us: "us (worst 1 s window)"
    missed_steps: "steps"
  notes:
    mode: "lockstep, tcpros, policy hold, 3000 control steps after 100 warm-up"
