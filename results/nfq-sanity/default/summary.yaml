# nfq-sanity (default profile): the numbers its figure shows; floats to 2 decimals
target: nfq-sanity
profile: default
per_seed:
  - learner: esfq-no-leak
    delay: 0
    seed: 0
    max_goal_reach_pct: 11.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: esfq-no-leak
    delay: 0
    seed: 1
    max_goal_reach_pct: 22.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: esfq-no-leak
    delay: 0
    seed: 2
    max_goal_reach_pct: 14.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: esfq-no-leak
    delay: 0
    seed: 3
    max_goal_reach_pct: 12.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: esfq-no-leak
    delay: 0
    seed: 4
    max_goal_reach_pct: 13.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: esfq-no-leak
    delay: 0
    seed: 5
    max_goal_reach_pct: 8.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: esfq-random-features
    delay: 0
    seed: 0
    max_goal_reach_pct: 9.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: esfq-random-features
    delay: 0
    seed: 1
    max_goal_reach_pct: 17.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: esfq-random-features
    delay: 0
    seed: 2
    max_goal_reach_pct: 7.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: esfq-random-features
    delay: 0
    seed: 3
    max_goal_reach_pct: 28.00
    final_goal_reach_pct: 8.00
    first_episode_80: null
  - learner: esfq-random-features
    delay: 0
    seed: 4
    max_goal_reach_pct: 19.00
    final_goal_reach_pct: 0.00
    first_episode_80: null
  - learner: esfq-random-features
    delay: 0
    seed: 5
    max_goal_reach_pct: 90.00
    final_goal_reach_pct: 8.00
    first_episode_80: 64
  - learner: esfq-random-features-in3
    delay: 0
    seed: 0
    max_goal_reach_pct: 24.00
    final_goal_reach_pct: 8.00
    first_episode_80: null
  - learner: esfq-random-features-in3
    delay: 0
    seed: 1
    max_goal_reach_pct: 49.00
    final_goal_reach_pct: 6.00
    first_episode_80: null
  - learner: esfq-random-features-in3
    delay: 0
    seed: 2
    max_goal_reach_pct: 30.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: esfq-random-features-in3
    delay: 0
    seed: 3
    max_goal_reach_pct: 20.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: esfq-random-features-in3
    delay: 0
    seed: 4
    max_goal_reach_pct: 52.00
    final_goal_reach_pct: 1.00
    first_episode_80: null
  - learner: esfq-random-features-in3
    delay: 0
    seed: 5
    max_goal_reach_pct: 26.00
    final_goal_reach_pct: 10.00
    first_episode_80: null
  - learner: esfq-washout-1
    delay: 0
    seed: 0
    max_goal_reach_pct: 7.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: esfq-washout-1
    delay: 0
    seed: 1
    max_goal_reach_pct: 10.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: esfq-washout-1
    delay: 0
    seed: 2
    max_goal_reach_pct: 12.00
    final_goal_reach_pct: 0.00
    first_episode_80: null
  - learner: esfq-washout-1
    delay: 0
    seed: 3
    max_goal_reach_pct: 16.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: esfq-washout-1
    delay: 0
    seed: 4
    max_goal_reach_pct: 10.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: esfq-washout-1
    delay: 0
    seed: 5
    max_goal_reach_pct: 9.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: esfq-washout-1-f64
    delay: 0
    seed: 0
    max_goal_reach_pct: 8.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: esfq-washout-1-f64
    delay: 0
    seed: 1
    max_goal_reach_pct: 11.00
    final_goal_reach_pct: 1.00
    first_episode_80: null
  - learner: esfq-washout-1-f64
    delay: 0
    seed: 2
    max_goal_reach_pct: 7.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: esfq-washout-1-f64
    delay: 0
    seed: 3
    max_goal_reach_pct: 11.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: esfq-washout-1-f64
    delay: 0
    seed: 4
    max_goal_reach_pct: 9.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: esfq-washout-1-f64
    delay: 0
    seed: 5
    max_goal_reach_pct: 8.00
    final_goal_reach_pct: 7.00
    first_episode_80: null
  - learner: nfq-memoryless
    delay: 0
    seed: 0
    max_goal_reach_pct: 50.00
    final_goal_reach_pct: 16.00
    first_episode_80: null
  - learner: nfq-memoryless
    delay: 0
    seed: 1
    max_goal_reach_pct: 98.00
    final_goal_reach_pct: 42.00
    first_episode_80: 119
  - learner: nfq-memoryless
    delay: 0
    seed: 2
    max_goal_reach_pct: 99.00
    final_goal_reach_pct: 90.00
    first_episode_80: null
  - learner: nfq-memoryless
    delay: 0
    seed: 3
    max_goal_reach_pct: 89.00
    final_goal_reach_pct: 4.00
    first_episode_80: 114
  - learner: nfq-memoryless
    delay: 0
    seed: 4
    max_goal_reach_pct: 93.00
    final_goal_reach_pct: 6.00
    first_episode_80: null
  - learner: nfq-memoryless
    delay: 0
    seed: 5
    max_goal_reach_pct: 40.00
    final_goal_reach_pct: 5.00
    first_episode_80: null
