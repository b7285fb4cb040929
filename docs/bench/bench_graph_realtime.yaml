bench_record_v1:
  bench: "bench_graph"
  command: "roslaunch cassie_irl bench_graph.launch mode:=realtime transport:=nodelet out:=docs/bench/bench_graph_realtime.yaml"
  commit: "c7aaf4c+dirty"
  machine: "2 cores, 23 GiB, AMD EPYC"
  date: "2026-12-15T18:30:34Z"
  load_before: 1.09
  load_after: 1.09
  figures:
    realtime_pd_loop_hz: 1999.98
    realtime_state_hz: 33.1996
    realtime_tick_jitter_us: 142.383
    realtime_worst_tick_late_us: 3220.31
  units:
    realtime_pd_loop_hz: "Hz (configured 2000)"
    realtime_state_hz: "Hz (configured 33.3)"
    realtime_tick_jitter_us: "us (std, worst window)"
    realtime_worst_tick_late_us: "us"
  notes:
    mode: "realtime, nodelet, 5 stats windows"
