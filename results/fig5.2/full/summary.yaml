# fig5.2 (full profile): the numbers its figure shows; floats to 2 decimals
target: fig5.2
profile: full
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
  - learner: esfq
    delay: 1
    seed: 2
    max_goal_reach_pct: 15.00
    final_goal_reach_pct: 5.00
    first_episode_80: null
  - learner: esfq
    delay: 1
    seed: 3
    max_goal_reach_pct: 6.00
    final_goal_reach_pct: 5.00
    first_episode_80: null
  - learner: esfq
    delay: 1
    seed: 4
    max_goal_reach_pct: 6.00
    final_goal_reach_pct: 4.00
    first_episode_80: null
  - learner: esfq
    delay: 1
    seed: 5
    max_goal_reach_pct: 9.00
    final_goal_reach_pct: 5.00
    first_episode_80: null
  - learner: esfq
    delay: 1
    seed: 6
    max_goal_reach_pct: 5.00
    final_goal_reach_pct: 5.00
    first_episode_80: null
  - learner: esfq
    delay: 1
    seed: 7
    max_goal_reach_pct: 5.00
    final_goal_reach_pct: 5.00
    first_episode_80: null
  - learner: esfq
    delay: 1
    seed: 8
    max_goal_reach_pct: 9.00
    final_goal_reach_pct: 4.00
    first_episode_80: null
  - learner: esfq
    delay: 1
    seed: 9
    max_goal_reach_pct: 7.00
    final_goal_reach_pct: 0.00
    first_episode_80: null
