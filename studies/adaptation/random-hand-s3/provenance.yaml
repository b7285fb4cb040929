task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/random-hand-s3/env.yaml --seed 3 --steps 300000 --out /work/main/results/studies/adaptation/random-hand-s3 --no-resume
commit: a7c4cf7
seed: 3
samples: 300000
updates: 73605
wall_seconds_total: 7414.7837056620001
wall_seconds_this_sitting: 7414.7837056620001
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 37.009406082002229, std_return: 4.2147859799881822, mean_length: 91.099999999999994}
# note: wall_seconds_total includes about 80 min with this run stopped (SIGSTOP) while the machine ran
# benchmarks, two training runs and the suite (2026-12-15, 12:06-13:50 UTC); its own training took about 45 min
# the binary was the one built before the fused update (commit 961a47a, autograd); commit above is the checkout when the run ended
