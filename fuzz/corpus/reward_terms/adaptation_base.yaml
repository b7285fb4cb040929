reward_terms:
  hand: {weight: 1.0, speed: 0.125, alive: 0.5, control: 0.1}   # 0.5 (0.25 v_x) + 0.5 - 0.1 |a|^2
