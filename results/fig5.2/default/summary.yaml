# fig5.2 (default profile): the numbers its figure shows; floats to 2 decimals
target: fig5.2
profile: default
per_seed:
  - learner: esfq
    delay: 1
    seed: 0
    max_goal_reach_pct: 7.00
    final_goal_reach_pct: 5.00
    first_episode_80: null
  - learner: esfq
    delay: 1
    seed: 1
    max_goal_reach_pct: 8.00
    final_goal_reach_pct: 5.00
    first_episode_80: null
