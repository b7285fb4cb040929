task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/mixed-hand-s1/env.yaml --seed 1 --steps 300000 --out /work/main/results/studies/adaptation/mixed-hand-s1 --no-resume
commit: cd79fd7
seed: 1
samples: 300000
updates: 73750
wall_seconds_total: 820.28601214599996
wall_seconds_this_sitting: 820.28601214599996
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 109.09839277948777, std_return: 76.244096090968554, mean_length: 306.89999999999998}
# note: trained in one sitting on 2026-12-24 from 09:43 UTC at nice 19, with OPENBLAS_CORETYPE unset
# (OpenBLAS's AVX-512 Cooperlake kernels; this VM's environment sets Haswell), beside a soak of the
# realtime graph under SCHED_FIFO, short builds and evaluations. The binary was /work/study_bin's, built
# from 540ced3; the commit above is the checkout when the run ended (the commits between touch the
# bench, the provenance's blas line, tests, the README and the report, not the update)
