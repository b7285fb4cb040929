# The shipped stage-1 expert (config/policies/expert_mlp.yaml): how it was made and how it scores.
artefact: config/policies/expert_mlp.yaml      # cassie_irl_mlp_v1, deterministic tanh(mean) of the SAC policy, 69 -> 256 -> 256 -> 10
task: stage-1 imitation MDP (env/imitation.h) on flat ground, reward r_I, reference config/gait/walk.traj
config: config/sac_imitation.yaml               # SAC 256x256, batch 512, Adam 3e-4, gamma 0.99, replay 1e6, 4 envs, UTD 0.25, concurrent (the file's batch is 256 since issue 16; studies/batch_size/sac_imitation_b512.yaml is the config at 512)
env_config: config/imitation.yaml               # action_scale 0.25, episode 400 steps, min_reward 0.3, random start phase
command: ./catkin_ws/devel/lib/cassie_irl/train_sac config/sac_imitation.yaml --out results/expert
commit: af05daa    # the reference with inverse-dynamics feed-forward; config/sac_imitation.yaml had checkpoint_every 50000 (committed in a58e8f7)
seed: 0
samples: 200000    # the 200k checkpoint; the run was stopped at 264k: its 250k checkpoint scored lower (mean r_I 0.648 per step)
updates: 48710
wall_seconds: 1868 # 14:57:46 -> 15:28:54 UTC, results/expert created -> 200k checkpoint written; the machine also built code meanwhile
machine: 2 vCPUs (AMD EPYC), 23 GiB, Debian 12 (the development VM)
exported_by: train_sac config/sac_imitation.yaml --out COPY_OF_RUN --steps 1 (loads the checkpoint, writes policy_mlp.yaml) at commit 12e6128
learning_curve: docs/figures/expert_learning_curve.png  (from config/policies/expert_metrics.csv, the run's metrics.csv)
evaluation:   # ./catkin_ws/devel/lib/cassie_irl/eval_imitation config/policies/expert_mlp.yaml (10 episodes, seed 20000); config/policies/expert_eval.yaml
  episodes: 10
  falls: 0
  mean_length: 400
  mean_step_r_I: 0.714     # bar 0.75 x 0.9 = 0.675
  mean_episodic_r_I: 285.7
  forward_speed: 0.738     # m/s; reference 0.790 (-6.6 %; bar +-20 %)
  meets_bar: true
  in_the_graph: 10 episodes of 400 steps without a fall (launch/demonstrations.launch, lockstep sim_bridge + policy node mode imitation)
