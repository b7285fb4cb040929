task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h + 0.02*r_theta(config/rewards/reward_mlp.yaml)
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/random-hand_learned-s2/env.yaml --seed 2 --steps 300000 --out /work/main/results/studies/adaptation/random-hand_learned-s2 --no-resume
commit: 4149fe8
seed: 2
samples: 300000
updates: 73750
wall_seconds_total: 3813.043839509
wall_seconds_this_sitting: 3813.043839509
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 28.159606613833432, std_return: 7.4268974978298825, mean_length: 89.299999999999997}
# note: wall_seconds_total (3813 s, 18:41-19:45 UTC 2026-12-15) includes about 13 min with this run SIGSTOPped
# (18:54-19:04 and 19:07-19:10 UTC, bench_actor_groups); the rest ran at nice 19 beside builds, rostests and a
# clean-clone suite. The binary was /work/study_bin's (built before the SampleSource::valid change of session 9,
# which does not touch the in-process path); the commit above is the checkout when the run ended
