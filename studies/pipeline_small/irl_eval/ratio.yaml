# IRL agent / expert episodic r_I (eval_imitation, the same 10 episodes, seed 20000)
expert_seed: 0
expert_episodic_return: 289.46121855894376
per_seed:
  '0': 0.46699386822072064
  '1': 0.19807008166911827
  '2': 0.21041054070304757
mean: 0.29182483019762884
ci95: 0.37718779852895906
n: 3
interval: 'mean +- ci95: Student-t 95 % over the seeds'
