# Pipeline preset "smoke" (scripts/reproduce.py --preset smoke): the whole chain of the paper on
# tiny sample counts, for CI and for checking the machinery (skip, re-run, resume). The numbers it
# produces are not meaningful: no policy learns to walk in 2000 samples. First run on the 2-core
# VM: see README / the test test/pipeline/test_reproduce.py (target <= 5 minutes).
preset: smoke
seeds: [0, 1, 2]                      # expert, ipmd and their evaluations and analysis (>= 3 seeds)
rates: {train_sac: 130, train_ipmd: 130, adaptation: 100}   # samples/s, the first ETA before a rate is seen

gait:
  params: config/gait/walk.yaml       # make_gait's gait parameters
  env_config: config/imitation.yaml   # the imitation MDP; its trajectory becomes the gait stage's output

expert:
  config: config/sac_imitation.yaml
  samples: 2000                       # per seed (train_sac --steps)
  learner:                            # overrides of the config's learner section
    start_steps: 500
    update_after: 500
    replay_capacity: 20000
    eval_every: 1000
    eval_episodes: 1
    checkpoint_every: 500             # small: the resume test kills the stage after its first checkpoint
    log_every: 250

expert_eval:
  episodes: 2                         # eval_imitation --episodes (exit status 2, the bar missed, is recorded)
  seed: 20000

demos:
  expert_seed: best                   # best: the seed with the highest per-step r_I (bar met first) | a seed
  episodes: 2                         # demonstrations.launch episodes:=
  episode_steps: 50                   # demonstrations.launch episode_steps:=
  timeout_s: 180                      # the recording must end within this (wall)

ipmd:
  config: config/ipmd_cassie.yaml
  samples: 2000                       # per seed (train_ipmd --steps)
  learner:
    start_steps: 500
    update_after: 500
    replay_capacity: 20000
    eval_every: 1000
    eval_episodes: 1
    checkpoint_every: 500
    log_every: 250

irl_eval:
  episodes: 2                         # every IRL policy and the demonstrating expert on the same episodes
  seed: 20000

irl_bags:                             # each seed's IRL agent walking in the graph (README: the analysis bag)
  episodes: 2
  episode_steps: 50
  timeout_s: 180

analysis:                             # analyse_reward on each seed's IRL bag with that seed's r_theta
  epochs: 5
  baseline: mean
  mixer: qmix
  ig_steps: 10
  holdout_episodes: 0.5
  seed: 0

adaptation:                           # stage four through scripts/run_study.py (a study written into OUT)
  config: config/adaptation/sac_adaptation.yaml
  env_config: config/adaptation/base.yaml
  samples: 1500                       # per run
  reward_seed: best                   # whose r_theta the learned term uses: best (highest IRL/expert ratio) | a seed
  learned_weight: 0.02
  runs:
    - {terrain: gravel, reward: hand, seeds: [1]}
    - {terrain: gravel, reward: hand_learned, seeds: [1]}
  evaluation: {episodes: 1, first_map: 0, extra_terrains: []}
  learner:
    start_steps: 500
    update_after: 500
    replay_capacity: 20000
    eval_every: 1000
    eval_episodes: 1
    checkpoint_every: 500
    log_every: 250

report: {}                            # scripts/make_report.py --pipeline OUT --out OUT/report
