task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h + 0.02*r_theta(config/rewards/reward_mlp.yaml)
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/random-hand_learned-s3/env.yaml --seed 3 --steps 300000 --out /work/main/results/studies/adaptation/random-hand_learned-s3
commit: 0dc20ec
seed: 3
samples: 300000
updates: 73650
wall_seconds_total: 1349.7757253300001
wall_seconds_this_sitting: 679.75658563100001
machine: 2 cores, 23 GiB, AMD EPYC
resumed: true
final_eval_10_episodes: {mean_return: 29.861921045029014, std_return: 4.6534897689537136, mean_length: 85.299999999999997}
# note: trained in two sittings on 2026-12-15: from about 19:45 UTC at nice 19 beside a clean-clone suite, stopped
# with SIGINT (a checkpoint) at 19:58 so that the next suite ran alone, resumed at 20:34 beside builds and rostests.
# The binary was /work/study_bin's (built before the SampleSource::valid change of session 9, which does not touch
# the in-process path); the commit above is the checkout when the run ended
