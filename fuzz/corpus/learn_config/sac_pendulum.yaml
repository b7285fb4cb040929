# SAC on pendulum swing-up (the small task with a known reward).
env: pendulum
num_envs: 1
env_threads: 1
sac:
  hidden: [64, 64]
  batch: 128
  gamma: 0.99
  tau: 0.005
  lr_policy: 3.0e-4
  lr_critic: 3.0e-4
  lr_alpha: 3.0e-4
  torch_threads: 1
  seed: 1
learner:
  total_steps: 20000
  start_steps: 1000
  update_after: 500
  updates_per_step: 1.0
  replay_capacity: 100000
  eval_every: 2000
  eval_episodes: 5
  checkpoint_every: 10000
  log_every: 1000
  out_dir: results/sac_pendulum
  seed: 1
