# nfq-reference (full profile): the numbers its figure shows; floats to 2 decimals
target: nfq-reference
profile: full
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
  - learner: nfq-clsquare
    delay: 0
    seed: 2
    max_goal_reach_pct: 2.00
    final_goal_reach_pct: 0.00
    first_episode_80: null
  - learner: nfq-clsquare
    delay: 0
    seed: 3
    max_goal_reach_pct: 0.00
    final_goal_reach_pct: 0.00
    first_episode_80: null
  - learner: nfq-clsquare
    delay: 0
    seed: 4
    max_goal_reach_pct: 1.00
    final_goal_reach_pct: 0.00
    first_episode_80: null
  - learner: nfq-clsquare
    delay: 0
    seed: 5
    max_goal_reach_pct: 94.00
    final_goal_reach_pct: 0.00
    first_episode_80: null
  - learner: nfq-clsquare
    delay: 0
    seed: 6
    max_goal_reach_pct: 0.00
    final_goal_reach_pct: 0.00
    first_episode_80: null
  - learner: nfq-clsquare
    delay: 0
    seed: 7
    max_goal_reach_pct: 0.00
    final_goal_reach_pct: 0.00
    first_episode_80: null
  - learner: nfq-clsquare
    delay: 0
    seed: 8
    max_goal_reach_pct: 4.00
    final_goal_reach_pct: 0.00
    first_episode_80: null
  - learner: nfq-clsquare
    delay: 0
    seed: 9
    max_goal_reach_pct: 0.00
    final_goal_reach_pct: 0.00
    first_episode_80: null
