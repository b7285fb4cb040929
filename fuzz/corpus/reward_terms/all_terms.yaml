reward_terms:
  imitation: {weight: 0.5}
  hand: {weight: 1.0, speed: 0.125, alive: 0.5, control: 0.1}
  learned: {weight: 0.025, file: config/rewards/reward_mlp.yaml}
  regulariser: {weight: 1.0, form: paper}
