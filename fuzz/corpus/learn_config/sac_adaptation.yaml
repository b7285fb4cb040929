# Stage four: SAC from scratch on the adaptation MDP (config/adaptation/base.yaml, or the per-run
# env file the study runner passes with --env-config). Batch 256 and 256x256 networks as the
# authors' stable-baselines3 runs; gamma 0.99.
env: imitation
env_config: config/adaptation/base.yaml
num_envs: 4
env_threads: 1
sac:
  hidden: [256, 256]
  batch: 256
  gamma: 0.99
  tau: 0.005
  lr_policy: 3.0e-4
  lr_critic: 3.0e-4
  lr_alpha: 3.0e-4
  init_alpha: 0.2
  torch_threads: 1
  seed: 1
learner:
  total_steps: 200000
  start_steps: 10000
  update_after: 5000
  updates_per_step: 0.25
  replay_capacity: 1000000
  eval_every: 20000
  eval_episodes: 3
  checkpoint_every: 20000
  log_every: 4000
  concurrent: true
  max_lag: 200
  out_dir: results/adaptation
  seed: 1
