reward: config/rewards/reward_mlp.yaml
expert_policy: config/policies/expert_mlp.yaml
episodes: 10
expert: {mean_r_theta: 16.620096030790755, mean_r_I: 0.71493526472404378, mean_length: 400}
random: {mean_r_theta: -20.555331718008087, mean_r_I: 0.64512904361780543, mean_length: 34.5}
falling: {mean_r_theta: -18.543339554090981, mean_r_I: 0.6730114224892505, mean_length: 35.299999999999997}
expert_ranked_first: true
