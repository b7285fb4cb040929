# issue 16, deliverable 4: config/sac_imitation.yaml with sac.batch 256 (studies/batch_size/README.md)
# Stage one: the imitation expert, SAC with the paper's sizes (256x256, batch 512, Adam 3e-4,
# gamma 0.99, replay 1e6) on the imitation MDP on flat ground.
env: imitation
env_config: config/imitation.yaml
num_envs: 4                   # environments stepped per iteration, on env_threads workers
env_threads: 1                # one core steps the environments, the other runs the updates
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
  seed: 0
learner:
  total_steps: 3000000
  start_steps: 10000
  update_after: 5000
  updates_per_step: 0.25      # one update per 4 transitions (one per iteration of 4 envs)
  replay_capacity: 1000000
  eval_every: 20000
  eval_episodes: 5
  checkpoint_every: 50000
  log_every: 4000
  concurrent: true            # updates on their own thread while the environments step
  max_lag: 200                # updates the learner may fall behind the ratio before sampling waits
  out_dir: results/batch_size/b256
  seed: 0
