task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/gradual-hand-s2/env.yaml --seed 2 --steps 300000 --out /work/main/results/studies/adaptation/gradual-hand-s2 --no-resume
commit: 1256818+dirty
seed: 2
samples: 300000
updates: 73750
wall_seconds_total: 1236.1080800269999
wall_seconds_this_sitting: 1236.1080800269999
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 187.41585915293837, std_return: 77.292499945962319, mean_length: 499.10000000000002}
# note: trained in one sitting on 2026-12-15 from 22:20 UTC at nice 19, beside builds, rostests and (from 22:26) the
# hour's soak. The binary was /work/study_bin's, built from 31c851d; the commit above is the checkout when the run
# ended (its later commits touch the bag reader, the ROS subscribers, the fuzz harness and rostests, not train_sac)
