bench_record_v1:
  bench: "bench_sim"
  command: "catkin_ws/devel/lib/cassie_irl/bench_sim --seconds 3 --out docs/bench/bench_sim.yaml"
  commit: "c7aaf4c+dirty"
  machine: "2 cores, 23 GiB, AMD EPYC"
  date: "2026-12-15T18:21:36Z"
  load_before: 3.13
  load_after: 2.18
  figures:
    flat_bare_steps_per_s: 33417.3
    flat_cassiesim_steps_per_s: 37221.1
    random_bare_steps_per_s: 27095.7
    random_cassiesim_steps_per_s: 29283.7
    gradual_bare_steps_per_s: 26704.6
    gradual_cassiesim_steps_per_s: 28924.7
    gravel_bare_steps_per_s: 27094.6
    gravel_cassiesim_steps_per_s: 28849.5
    sine_bare_steps_per_s: 25134.3
    sine_cassiesim_steps_per_s: 22557.1
    tick_sensors_every_tick_us: 76.7937
    tick_sensors_once_per_period_us: 38.3614
    seconds_per_figure: 3
  units:
    flat_bare_steps_per_s: "physics steps/s, one core"
    flat_cassiesim_steps_per_s: "physics steps/s, one core"
    random_bare_steps_per_s: "physics steps/s, one core"
    random_cassiesim_steps_per_s: "physics steps/s, one core"
    gradual_bare_steps_per_s: "physics steps/s, one core"
    gradual_cassiesim_steps_per_s: "physics steps/s, one core"
    gravel_bare_steps_per_s: "physics steps/s, one core"
    gravel_cassiesim_steps_per_s: "physics steps/s, one core"
    sine_bare_steps_per_s: "physics steps/s, one core"
    sine_cassiesim_steps_per_s: "physics steps/s, one core"
    tick_sensors_every_tick_us: "us"
    tick_sensors_once_per_period_us: "us"
    seconds_per_figure: "s"
