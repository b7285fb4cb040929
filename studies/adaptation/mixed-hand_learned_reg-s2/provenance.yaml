task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h + 0.02*r_theta(config/rewards/reward_mlp.yaml) + 1*r_v(paper)
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/mixed-hand_learned_reg-s2/env.yaml --seed 2 --steps 300000 --out /work/main/results/studies/adaptation/mixed-hand_learned_reg-s2 --no-resume
commit: 76562e9+dirty
seed: 2
samples: 300000
updates: 73750
wall_seconds_total: 1494.51003698
wall_seconds_this_sitting: 1494.51003698
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 1090.9710096964302, std_return: 451.16461874482036, mean_length: 470.19999999999999}
# note: trained in one sitting on 2026-12-24 from 11:33 UTC at nice 19 with OPENBLAS_CORETYPE unset
# (OpenBLAS's AVX-512 Cooperlake kernels), beside the end of a clean-clone suite run, rostest
# sweeps of the UDP loop and short builds. The binary was /work/study_bin's, built from 540ced3;
# the commit above is the checkout when the run ended (its changes touch tests, scripts, the UDP
# simulator and the README, not the update)
