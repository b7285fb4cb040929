# Stage four, the adaptation MDP (env/imitation.h, env/rewards.h): the stage-one observation and
# action (a residual on the reference motor targets, the reference and its clock observed), on a
# rough terrain drawn afresh every episode from the training stream of map seeds, episodes of 600
# control steps (18 s) that end only when the pelvis falls below 0.4 m, and the hand-made reward
# r_h of the authors' code. The study runner (scripts/run_study.py) writes one such file per run
# with the run's terrain and reward terms; eval_adaptation evaluates on held-out maps.
sim_config: config/sim.yaml
trajectory: config/gait/walk.traj
episode_steps: 600          # 18 s
min_height: 0.4             # m above the terrain under the pelvis: a fall ends the episode
min_reward: 0.0             # off: r_I >= 0, so no step ends an episode for tracking badly
random_phase: true
action_scale: 0.25          # as the stage-one expert
seed: 0
terrain: gravel             # flat | random | gradual | gravel | sine | mixed (caps: config/sim.yaml)
terrain_maps: per_episode   # per_episode: a fresh map each episode | static: sim's terrain seed
terrain_mix: [random, gradual, gravel]   # terrain: mixed draws one per episode
reward_terms:
  hand: {weight: 1.0, speed: 0.125, alive: 0.5, control: 0.1}   # 0.5 (0.25 v_x) + 0.5 - 0.1 |a|^2
