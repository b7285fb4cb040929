# The stage-1 expert trained with domain randomisation (issue 21; config/policies/expert_dr_mlp.yaml):
# how it was made and how it scores. The shipped expert (expert_mlp.yaml) is the nominal one.
artefact: config/policies/expert_dr_mlp.yaml   # cassie_irl_mlp_v1, deterministic tanh(mean) of the SAC policy, 69 -> 256 -> 256 -> 10
task: stage-1 imitation MDP (env/imitation.h), reward r_I, reference config/gait/walk.traj, every episode drawn from config/imitation_randomised.yaml's randomisation ranges (20 parameters - masses, payload, friction, motor strength, 1-12 ms motor and 0-12 ms observation delay, gains, springs, sensor noise and bias, pushes up to 4 N s)
config: config/sac_imitation.yaml              # SAC 256x256, batch 512, Adam 3e-4, gamma 0.99, replay 1e6, 4 envs, UTD 0.25, concurrent (the nominal expert's settings) (the file's batch is 256 since issue 16; studies/batch_size/sac_imitation_b512.yaml is the config at 512)
env_config: config/imitation_randomised.yaml
command: ./catkin_ws/devel/lib/cassie_irl/train_sac config/sac_imitation.yaml --env-config config/imitation_randomised.yaml --steps 400000 --out results/expert_dr
commit: 721bdff    # the binary was built from the working tree of this commit (the perturbation and randomisation code) minutes before it was committed
seed: 0
samples: 400000    # from scratch; the budget was set before the run (the nominal expert: 200k)
updates: 98729
wall_seconds: 3508.5   # 06:05 -> 07:04 UTC 2026-12-15; the machine also ran robustness sweeps, fuzz and test builds and two helper engineers' builds
machine: 2 vCPUs (AMD EPYC), 23 GiB, Debian 12 (the development VM)
training_eval_at_400k: {episodes: 10, randomised: true, mean_return: 255.4, std_return: 23.7, mean_length: 400}   # train_sac's final evaluation, on randomised episodes
learning_curve: docs/figures/expert_dr_learning_curve.png  (from config/policies/expert_dr_metrics.csv, the run's metrics.csv to 400k)
evaluation:   # ./catkin_ws/devel/lib/cassie_irl/eval_imitation config/policies/expert_dr_mlp.yaml (10 nominal episodes, seed 20000); config/policies/expert_dr_eval.yaml
  episodes: 10
  falls: 0
  mean_length: 400
  mean_step_r_I: 0.786     # bar 0.675; the nominal expert 0.7147 on the same episodes
  mean_episodic_r_I: 314.3
  forward_speed: 0.773     # m/s; reference 0.790 (-2.1 %)
  meets_bar: true
robustness: results of eval_robustness config/policies/expert_dr_mlp.yaml in docs/robustness/expert_dr/ (README "Robustness")
