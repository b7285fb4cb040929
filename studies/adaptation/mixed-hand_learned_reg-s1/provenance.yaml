task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h + 0.02*r_theta(config/rewards/reward_mlp.yaml) + 1*r_v(paper)
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/mixed-hand_learned_reg-s1/env.yaml --seed 1 --steps 300000 --out /work/main/results/studies/adaptation/mixed-hand_learned_reg-s1 --no-resume
commit: bc543b1
seed: 1
samples: 300000
updates: 73750
wall_seconds_total: 1592.959221776
wall_seconds_this_sitting: 1592.959221776
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 839.78135840214452, std_return: 535.94674648603041, mean_length: 352.30000000000001}
# note: trained in one sitting on 2026-12-24 from 11:06 UTC at nice 19 with OPENBLAS_CORETYPE unset
# (OpenBLAS's AVX-512 Cooperlake kernels), beside the re-evaluation of the study's runs, short
# builds and, from 11:15, a clean-clone suite run (.ci/run) at normal priority. The binary was
# /work/study_bin's, built from 540ced3; the commit above is the checkout when the run ended (its
# changes touch tests, scripts and the README, not the update)
