task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h + 0.02*r_theta(config/rewards/reward_mlp.yaml)
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/gradual-hand_learned-s3/env.yaml --seed 3 --steps 300000 --out /work/main/results/studies/adaptation/gradual-hand_learned-s3 --no-resume
commit: 1a5e9e0
seed: 3
samples: 300000
updates: 73750
wall_seconds_total: 685.43738644500002
wall_seconds_this_sitting: 685.43738644500002
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 36.221843634695617, std_return: 8.9633570405523866, mean_length: 95.099999999999994}
# note: trained in one sitting on 2026-12-24 from 09:32 UTC at nice 19, with OPENBLAS_CORETYPE unset
# (OpenBLAS's AVX-512 Cooperlake kernels; this VM's environment sets Haswell), beside a soak of the
# realtime graph under SCHED_FIFO and a few short builds. The binary was /work/study_bin's, built from
# 540ced3; the commit above is the checkout when the run ended (the commits between touch the bench, the
# provenance's blas line, the README and the report, not the update)
