# Stage four, the adaptation MDP (env/imitation.h, env/rewards.h): the stage-one observation and
# action (a residuae study runner (scripts/run_study.py) writes one such file per run
# with the run's terrain and reward terms; eval_adaptat# motor strength 85-100 %, up to 10 ms of delay on each side of the policy, 3 N s pushes).
#   train_sac config/sac_imitation.yaml --env-config config/imitation_randomised.yaml --out results/expert_dr
sim_config: config             # off: r_I >= 0, so no step ends an episode for tracking badly episode
reward_terms:
  hand: {weight: 1.0, speed: 0.125, alive: 0.5, control: 0.1}   # 0.5 (0.25 v_x) + 0.5 - 0.1 |a|^2
