# nfq-reference (default profile): the numbers its figure shows; floats to 2 decimals
target: nfq-reference
profile: default
per_seed:
  - learner: nfq-clsquare
    delay: 0
    seed: 0
    max_goal_reach_pct: 13.00
    final_goal_reach_pct: 0.00
    first_episode_80: null
  - learner: nfq-clsquare
    delay: 0
    seed: 1
    max_goal_reach_pct: 1.00
    final_goal_reach_pct: 0.00
    first_episode_80: null
