# the pipeline's adaptation study (scripts/reproduce.py); run by scripts/run_study.py
artefacts: results/pipeline/small/adaptation/artefacts
work: results/pipeline/small/adaptation/work
sac_config: results/pipeline/small/adaptation/sac_adaptation.yaml
env_config: results/pipeline/small/adaptation/base.yaml
samples: 150000
evaluation:
  episodes: 10
  first_map: 0
  extra_terrains:
  - sine
rewards:
  hand:
    hand:
      weight: 1.0
  hand_learned:
    hand:
      weight: 1.0
    learned:
      weight: 0.02
      file: results/pipeline/small/ipmd/s0/reward_mlp.yaml
runs:
- terrain: gravel
  reward: hand
  seeds:
  - 1
- terrain: gravel
  reward: hand_learned
  seeds:
  - 1
