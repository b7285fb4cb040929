task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/mixed-hand-s2/env.yaml --seed 2 --steps 300000 --out /work/main/results/studies/adaptation/mixed-hand-s2 --no-resume
commit: 1b0a146
seed: 2
samples: 300000
updates: 73750
wall_seconds_total: 864.26963706599997
wall_seconds_this_sitting: 864.26963706599997
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 140.97678634064712, std_return: 91.839453125947401, mean_length: 344}
# note: trained in one sitting on 2026-12-24 from 09:58 UTC at nice 19, with OPENBLAS_CORETYPE unset
# (OpenBLAS's AVX-512 Cooperlake kernels; this VM's environment sets Haswell), beside short builds, a
# fuzz build and evaluations. The binary was /work/study_bin's, built from 540ced3; the commit above is
# the checkout when the run ended (the commits between touch the bench, the provenance's blas line,
# tests, the README and the report, not the update)
