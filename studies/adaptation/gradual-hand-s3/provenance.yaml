task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/gradual-hand-s3/env.yaml --seed 3 --steps 300000 --out /work/main/results/studies/adaptation/gradual-hand-s3 --no-resume
commit: 77d0f66+dirty
seed: 3
samples: 300000
updates: 73750
wall_seconds_total: 910.68936103999999
wall_seconds_this_sitting: 910.68936103999999
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 223.30319896972759, std_return: 64.433894794134631, mean_length: 548.39999999999998}
# note: trained in one sitting on 2026-12-15 from 22:44 UTC at nice 19, beside the hour's soak. The binary was
# /work/study_bin's, built from 31c851d; the commit above is the checkout when the run ended (its later commits
# touch the bag reader, the ROS subscribers, the fuzz harness and rostests, not train_sac)
