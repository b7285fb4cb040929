bench_record_v1:
  bench: "bench_env"
  command: "catkin_ws/devel/lib/cassie_irl/bench_env --seconds 3 --out docs/bench/bench_env.yaml"
  commit: "c7aaf4c+dirty"
  machine: "2 cores, 23 GiB, AMD EPYC"
  date: "2026-12-15T18:21:54Z"
  load_before: 2.18
  load_after: 2.06
  figures:
    flat_1env_steps_per_s: 425.82
    flat_4envs_2threads_steps_per_s: 792.956
    flat_scaling: 1.86219
    flat_independent_pair_scaling: 1.94034
    flat_outside_mj_step_percent: 2.79273
    gravel_1env_steps_per_s: 348.095
    gravel_4envs_2threads_steps_per_s: 550.351
    gravel_scaling: 1.58104
    gravel_independent_pair_scaling: 1.76199
    gravel_outside_mj_step_percent: 4.3511
  units:
    flat_1env_steps_per_s: "control steps/s, one core"
    flat_4envs_2threads_steps_per_s: "control steps/s, two threads"
    flat_scaling: "x"
    flat_independent_pair_scaling: "x (the machine's ceiling)"
    flat_outside_mj_step_percent: "% of one env's time"
    gravel_1env_steps_per_s: "control steps/s, one core"
    gravel_4envs_2threads_steps_per_s: "control steps/s, two threads"
    gravel_scaling: "x"
    gravel_independent_pair_scaling: "x (the machine's ceiling)"
    gravel_outside_mj_step_percent: "% of one env's time"
