task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/mixed-hand-s3/env.yaml --seed 3 --steps 300000 --out /work/main/results/studies/adaptation/mixed-hand-s3
commit: 7c18bdb+dirty
seed: 3
samples: 300000
updates: 73749
wall_seconds_total: 1328.706768129
wall_seconds_this_sitting: 1289.0771656259999
machine: 2 cores, 23 GiB, AMD EPYC
resumed: true
final_eval_10_episodes: {mean_return: 116.36748993412569, std_return: 88.481878023681617, mean_length: 289.89999999999998}
# note: started on 2026-12-24 at the end of session 12 (stopped at 15 048 samples, about 40 s of
# training), resumed from that checkpoint and trained in session 13 from 10:44 UTC at
# nice 19 with OPENBLAS_CORETYPE unset (OpenBLAS's AVX-512 Cooperlake kernels), beside rostest
# sweeps of the UDP loop and short builds. The binary was /work/study_bin's, built from 540ced3;
# the commit above is the checkout when the run ended (its changes touch the UDP loop's launch
# files, the driver's logging and the study runner's re-evaluation, not the update)
