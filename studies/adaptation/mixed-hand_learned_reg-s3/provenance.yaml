task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h + 0.02*r_theta(config/rewards/reward_mlp.yaml) + 1*r_v(paper)
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/mixed-hand_learned_reg-s3/env.yaml --seed 3 --steps 300000 --out /work/main/results/studies/adaptation/mixed-hand_learned_reg-s3 --no-resume
commit: 65ddb52
seed: 3
samples: 300000
updates: 73750
wall_seconds_total: 1519.95095023
wall_seconds_this_sitting: 1519.95095023
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 501.6134846066837, std_return: 280.2372707853076, mean_length: 251.69999999999999}
# note: trained in one sitting on 2026-12-24 from 11:58 UTC at nice 19 with OPENBLAS_CORETYPE unset
# (OpenBLAS's AVX-512 Cooperlake kernels), beside a clean-clone suite run (.ci/run) at normal
# priority for most of it. The binary was /work/study_bin's, built from 540ced3; the commit above
# is the checkout when the run ended (its changes touch tests, scripts, the UDP simulator and the
# README, not the update)
