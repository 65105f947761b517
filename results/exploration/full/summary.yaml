# exploration (full profile): the numbers its figure shows; floats to 2 decimals
target: exploration
profile: full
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
    delay: 0
    seed: 3
    max_goal_reach_pct: 30.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 0
    seed: 4
    max_goal_reach_pct: 51.00
    final_goal_reach_pct: 3.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 0
    seed: 5
    max_goal_reach_pct: 98.00
    final_goal_reach_pct: 54.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 0
    seed: 6
    max_goal_reach_pct: 25.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 0
    seed: 7
    max_goal_reach_pct: 49.00
    final_goal_reach_pct: 6.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 0
    seed: 8
    max_goal_reach_pct: 12.00
    final_goal_reach_pct: 0.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 0
    seed: 9
    max_goal_reach_pct: 20.00
    final_goal_reach_pct: 0.00
    first_episode_80: null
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
  - learner: nfq-augmented-eps0.1
    delay: 1
    seed: 3
    max_goal_reach_pct: 13.00
    final_goal_reach_pct: 2.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 1
    seed: 4
    max_goal_reach_pct: 22.00
    final_goal_reach_pct: 22.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 1
    seed: 5
    max_goal_reach_pct: 31.00
    final_goal_reach_pct: 3.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 1
    seed: 6
    max_goal_reach_pct: 21.00
    final_goal_reach_pct: 5.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 1
    seed: 7
    max_goal_reach_pct: 10.00
    final_goal_reach_pct: 6.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 1
    seed: 8
    max_goal_reach_pct: 16.00
    final_goal_reach_pct: 1.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 1
    seed: 9
    max_goal_reach_pct: 25.00
    final_goal_reach_pct: 5.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 3
    seed: 0
    max_goal_reach_pct: 6.00
    final_goal_reach_pct: 4.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 3
    seed: 1
    max_goal_reach_pct: 12.00
    final_goal_reach_pct: 2.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 3
    seed: 2
    max_goal_reach_pct: 10.00
    final_goal_reach_pct: 4.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 3
    seed: 3
    max_goal_reach_pct: 7.00
    final_goal_reach_pct: 1.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 3
    seed: 4
    max_goal_reach_pct: 13.00
    final_goal_reach_pct: 3.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 3
    seed: 5
    max_goal_reach_pct: 11.00
    final_goal_reach_pct: 4.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 3
    seed: 6
    max_goal_reach_pct: 10.00
    final_goal_reach_pct: 4.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 3
    seed: 7
    max_goal_reach_pct: 11.00
    final_goal_reach_pct: 1.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 3
    seed: 8
    max_goal_reach_pct: 19.00
    final_goal_reach_pct: 0.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 3
    seed: 9
    max_goal_reach_pct: 9.00
    final_goal_reach_pct: 4.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 5
    seed: 0
    max_goal_reach_pct: 8.00
    final_goal_reach_pct: 1.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 5
    seed: 1
    max_goal_reach_pct: 5.00
    final_goal_reach_pct: 1.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 5
    seed: 2
    max_goal_reach_pct: 5.00
    final_goal_reach_pct: 3.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 5
    seed: 3
    max_goal_reach_pct: 6.00
    final_goal_reach_pct: 2.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 5
    seed: 4
    max_goal_reach_pct: 6.00
    final_goal_reach_pct: 2.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 5
    seed: 5
    max_goal_reach_pct: 8.00
    final_goal_reach_pct: 3.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 5
    seed: 6
    max_goal_reach_pct: 8.00
    final_goal_reach_pct: 3.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 5
    seed: 7
    max_goal_reach_pct: 9.00
    final_goal_reach_pct: 5.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 5
    seed: 8
    max_goal_reach_pct: 7.00
    final_goal_reach_pct: 2.00
    first_episode_80: null
  - learner: nfq-augmented-eps0.1
    delay: 5
    seed: 9
    max_goal_reach_pct: 8.00
    final_goal_reach_pct: 6.00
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
    delay: 0
    seed: 3
    max_goal_reach_pct: 45.00
    final_goal_reach_pct: 30.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 0
    seed: 4
    max_goal_reach_pct: 97.00
    final_goal_reach_pct: 1.00
    first_episode_80: 63
  - learner: nfq-augmented-greedy
    delay: 0
    seed: 5
    max_goal_reach_pct: 37.00
    final_goal_reach_pct: 9.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 0
    seed: 6
    max_goal_reach_pct: 22.00
    final_goal_reach_pct: 2.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 0
    seed: 7
    max_goal_reach_pct: 87.00
    final_goal_reach_pct: 35.00
    first_episode_80: 96
  - learner: nfq-augmented-greedy
    delay: 0
    seed: 8
    max_goal_reach_pct: 34.00
    final_goal_reach_pct: 1.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 0
    seed: 9
    max_goal_reach_pct: 16.00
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
  - learner: nfq-augmented-greedy
    delay: 1
    seed: 3
    max_goal_reach_pct: 9.00
    final_goal_reach_pct: 3.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 1
    seed: 4
    max_goal_reach_pct: 40.00
    final_goal_reach_pct: 8.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 1
    seed: 5
    max_goal_reach_pct: 28.00
    final_goal_reach_pct: 4.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 1
    seed: 6
    max_goal_reach_pct: 20.00
    final_goal_reach_pct: 3.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 1
    seed: 7
    max_goal_reach_pct: 22.00
    final_goal_reach_pct: 14.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 1
    seed: 8
    max_goal_reach_pct: 15.00
    final_goal_reach_pct: 0.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 1
    seed: 9
    max_goal_reach_pct: 29.00
    final_goal_reach_pct: 13.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 3
    seed: 0
    max_goal_reach_pct: 12.00
    final_goal_reach_pct: 4.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 3
    seed: 1
    max_goal_reach_pct: 8.00
    final_goal_reach_pct: 6.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 3
    seed: 2
    max_goal_reach_pct: 11.00
    final_goal_reach_pct: 6.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 3
    seed: 3
    max_goal_reach_pct: 10.00
    final_goal_reach_pct: 5.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 3
    seed: 4
    max_goal_reach_pct: 8.00
    final_goal_reach_pct: 0.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 3
    seed: 5
    max_goal_reach_pct: 10.00
    final_goal_reach_pct: 6.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 3
    seed: 6
    max_goal_reach_pct: 10.00
    final_goal_reach_pct: 1.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 3
    seed: 7
    max_goal_reach_pct: 9.00
    final_goal_reach_pct: 5.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 3
    seed: 8
    max_goal_reach_pct: 9.00
    final_goal_reach_pct: 4.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 3
    seed: 9
    max_goal_reach_pct: 12.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 5
    seed: 0
    max_goal_reach_pct: 9.00
    final_goal_reach_pct: 0.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 5
    seed: 1
    max_goal_reach_pct: 4.00
    final_goal_reach_pct: 2.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 5
    seed: 2
    max_goal_reach_pct: 7.00
    final_goal_reach_pct: 3.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 5
    seed: 3
    max_goal_reach_pct: 6.00
    final_goal_reach_pct: 3.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 5
    seed: 4
    max_goal_reach_pct: 7.00
    final_goal_reach_pct: 0.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 5
    seed: 5
    max_goal_reach_pct: 8.00
    final_goal_reach_pct: 3.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 5
    seed: 6
    max_goal_reach_pct: 7.00
    final_goal_reach_pct: 2.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 5
    seed: 7
    max_goal_reach_pct: 7.00
    final_goal_reach_pct: 3.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 5
    seed: 8
    max_goal_reach_pct: 8.00
    final_goal_reach_pct: 1.00
    first_episode_80: null
  - learner: nfq-augmented-greedy
    delay: 5
    seed: 9
    max_goal_reach_pct: 8.00
    final_goal_reach_pct: 3.00
    first_episode_80: null
