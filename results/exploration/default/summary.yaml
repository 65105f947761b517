# exploration (default profile): the numbers its figure shows; floats to 2 decimals
target: exploration
profile: default
per_seed:
  - learner: nfq-augmented-eps0.1
    delay: 0
    seed: 0
    max_goal_reach_pct: 37.00
    final_goal_reach_pct: 0.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 0
    seed: 1
    max_goal_reach_pct: 62.00
    final_goal_reach_pct: 24.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 0
    seed: 2
    max_goal_reach_pct: 99.00
    final_goal_reach_pct: 85.00
    first_episode_80: 77
  - learner: nfq-augmented-eps0.1
    delay: 1
    seed: 0
    max_goal_reach_pct: 40.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 1
    seed: 1
    max_goal_reach_pct: 17.00
    final_goal_reach_pct: 5.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 1
    seed: 2
    max_goal_reach_pct: 73.00
    final_goal_reach_pct: 20.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 0
    seed: 0
    max_goal_reach_pct: 97.00
    final_goal_reach_pct: 35.00
    first_episode_80: 69
  - learner: nfq-augmented-greedy
    delay: 0
    seed: 1
    max_goal_reach_pct: 67.00
    final_goal_reach_pct: 38.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 0
    seed: 2
    max_goal_reach_pct: 21.00
    final_goal_reach_pct: 2.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 1
    seed: 0
    max_goal_reach_pct: 20.00
    final_goal_reach_pct: 5.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 1
    seed: 1
    max_goal_reach_pct: 36.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 1
    seed: 2
    max_goal_reach_pct: 18.00
    final_goal_reach_pct: 5.00
    first_episode_80: null
