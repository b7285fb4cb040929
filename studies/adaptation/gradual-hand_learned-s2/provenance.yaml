task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h + 0.02*r_theta(config/rewards/reward_mlp.yaml)
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/gradual-hand_learned-s2/env.yaml --seed 2 --steps 300000 --out /work/main/results/studies/adaptation/gradual-hand_learned-s2
commit: 41565b3
seed: 2
samples: 300000
updates: 73664
wall_seconds_total: 754.55688989600003
wall_seconds_this_sitting: 465.87633983000001
machine: 2 cores, 23 GiB, AMD EPYC
resumed: true
final_eval_10_episodes: {mean_return: 35.250890637543662, std_return: 16.995657640844364, mean_length: 102.7}
# note: trained in two sittings on 2026-12-24 at nice 19. The first (09:14-09:18 UTC, to 96k samples,
# stopped with SIGINT for a benchmark) ran with this VM's OPENBLAS_CORETYPE=Haswell (AVX2 kernels), beside
# a soak; the second (09:23-09:32 UTC, resumed from its 96k checkpoint) with OPENBLAS_CORETYPE unset, so
# OpenBLAS took its AVX-512 (Cooperlake) kernels, beside a soak under SCHED_FIFO. The binary was
# /work/study_bin's, built from 540ced3 (the commit above is the checkout when the run ended; the commits
# between touch the bench, the README and the report, not train_sac)
