task: imitation
config: /work/main/config/adaptation/sac_adaptation.yaml
reward: 1*r_h
command: /work/study_bin/train_sac /work/main/config/adaptation/sac_adaptation.yaml --env-config /work/main/results/studies/adaptation/gradual-hand-s1/env.yaml --seed 1 --steps 300000 --out /work/main/results/studies/adaptation/gradual-hand-s1 --no-resume
commit: 7c0abe9+dirty
seed: 1
samples: 300000
updates: 73750
wall_seconds_total: 1996.5691669620001
wall_seconds_this_sitting: 1996.5691669620001
machine: 2 cores, 23 GiB, AMD EPYC
resumed: false
final_eval_10_episodes: {mean_return: 200.97046614010489, std_return: 86.861284989130695, mean_length: 495.80000000000001}
# note: trained in one sitting on 2026-12-15 from 21:46 UTC at nice 19, beside builds, rostests and 5 min of
# fuzzing. The binary was /work/study_bin's, built from 31c851d; the commit above is the checkout when the run
# ended (its later commits touch the bag reader, the ROS subscribers and the fuzz harness, not train_sac)
