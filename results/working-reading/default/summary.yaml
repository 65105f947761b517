# working-reading (default profile): the numbers its figure shows; floats to 2 decimals
target: working-reading
profile: default
upper_bound:
  - delay: 1
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 92.00
  - delay: 2
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 85.00
  - delay: 3
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 72.00
    oracle_bang_bang_pct: 58.00
  - delay: 4
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 47.00
    oracle_bang_bang_pct: 37.00
  - delay: 5
    plant: cartpole
    reachable_pct: 99.00
    oracle_beam_pct: 26.00
    oracle_bang_bang_pct: 18.00
  - delay: 6
    plant: cartpole
    reachable_pct: 72.00
    oracle_beam_pct: 16.00
    oracle_bang_bang_pct: 11.00
  - delay: 7
    plant: cartpole
    reachable_pct: 47.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
  - delay: 8
    plant: cartpole
    reachable_pct: 26.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
  - delay: 9
    plant: cartpole
    reachable_pct: 16.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
  - delay: 10
    plant: cartpole
    reachable_pct: 7.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
  - delay: 11
    plant: cartpole
    reachable_pct: 7.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
  - delay: 12
    plant: cartpole
    reachable_pct: 7.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
  - delay: 13
    plant: cartpole
    reachable_pct: 7.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
  - delay: 14
    plant: cartpole
    reachable_pct: 7.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
  - delay: 15
    plant: cartpole
    reachable_pct: 7.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
  - delay: 16
    plant: cartpole
    reachable_pct: 7.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
  - delay: 17
    plant: cartpole
    reachable_pct: 7.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
  - delay: 18
    plant: cartpole
    reachable_pct: 7.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
  - delay: 19
    plant: cartpole
    reachable_pct: 7.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
  - delay: 20
    plant: cartpole
    reachable_pct: 7.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
  - delay: 21
    plant: cartpole
    reachable_pct: 7.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
  - delay: 22
    plant: cartpole
    reachable_pct: 7.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
  - delay: 23
    plant: cartpole
    reachable_pct: 7.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
  - delay: 24
    plant: cartpole
    reachable_pct: 7.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
  - delay: 25
    plant: cartpole
    reachable_pct: 7.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
  - delay: 26
    plant: cartpole
    reachable_pct: 7.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
  - delay: 27
    plant: cartpole
    reachable_pct: 7.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
floors:
  - delay: 1
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 2
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 3
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 2.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 4
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 5
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 6
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 7
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 8
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 9
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 10
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 11
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 12
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 13
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 14
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 15
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 16
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 17
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 18
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 19
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 20
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 21
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 22
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 23
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 24
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 25
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 26
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 27
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
bootstrap_means:
  - learner: esfq
    delay: 1
    seeds: 2
    mean_max_goal_reach_pct: 12.00
    ci95_low: 8.00
    ci95_high: 16.00
  - learner: esfq
    delay: 3
    seeds: 2
    mean_max_goal_reach_pct: 8.50
    ci95_low: 7.00
    ci95_high: 10.00
  - learner: esfq
    delay: 5
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 10
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 20
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 27
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 1
    seeds: 2
    mean_max_goal_reach_pct: 36.00
    ci95_low: 12.00
    ci95_high: 60.00
  - learner: esfq-action-feedback
    delay: 3
    seeds: 2
    mean_max_goal_reach_pct: 10.50
    ci95_low: 9.00
    ci95_high: 12.00
  - learner: esfq-action-feedback
    delay: 5
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 10
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 20
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 27
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 1
    seeds: 2
    mean_max_goal_reach_pct: 9.50
    ci95_low: 9.00
    ci95_high: 10.00
  - learner: esfq-searched
    delay: 3
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 5
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 10
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 20
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 27
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 1
    seeds: 2
    mean_max_goal_reach_pct: 25.00
    ci95_low: 14.00
    ci95_high: 36.00
  - learner: esfq-washout-1
    delay: 3
    seeds: 2
    mean_max_goal_reach_pct: 8.50
    ci95_low: 8.00
    ci95_high: 9.00
  - learner: esfq-washout-1
    delay: 5
    seeds: 2
    mean_max_goal_reach_pct: 7.50
    ci95_low: 7.00
    ci95_high: 8.00
  - learner: esfq-washout-1
    delay: 10
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 20
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 27
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 1
    seeds: 2
    mean_max_goal_reach_pct: 100.00
    ci95_low: 100.00
    ci95_high: 100.00
  - learner: nfq-augmented
    delay: 3
    seeds: 2
    mean_max_goal_reach_pct: 69.00
    ci95_low: 67.00
    ci95_high: 71.00
  - learner: nfq-augmented
    delay: 5
    seeds: 2
    mean_max_goal_reach_pct: 11.50
    ci95_low: 11.00
    ci95_high: 12.00
  - learner: nfq-augmented
    delay: 10
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 20
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 27
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 1
    seeds: 2
    mean_max_goal_reach_pct: 54.50
    ci95_low: 54.00
    ci95_high: 55.00
  - learner: nfq-delay-line
    delay: 3
    seeds: 2
    mean_max_goal_reach_pct: 9.50
    ci95_low: 9.00
    ci95_high: 10.00
  - learner: nfq-delay-line
    delay: 5
    seeds: 2
    mean_max_goal_reach_pct: 7.50
    ci95_low: 7.00
    ci95_high: 8.00
  - learner: nfq-delay-line
    delay: 10
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 20
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 27
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
bootstrap_differences:
  - learner: esfq
    versus: nfq-delay-line
    delay: 1
    difference_pct: -42.50
    ci95_low: -47.00
    ci95_high: -38.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 3
    difference_pct: -1.00
    ci95_low: -3.00
    ci95_high: 1.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 5
    difference_pct: -0.50
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 20
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 1
    difference_pct: -18.50
    ci95_low: -43.00
    ci95_high: 6.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 3
    difference_pct: 1.00
    ci95_low: -1.00
    ci95_high: 3.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 5
    difference_pct: -0.50
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 20
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 1
    difference_pct: -45.00
    ci95_low: -46.00
    ci95_high: -44.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 3
    difference_pct: -2.50
    ci95_low: -3.00
    ci95_high: -2.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 5
    difference_pct: -0.50
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 20
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 1
    difference_pct: -29.50
    ci95_low: -41.00
    ci95_high: -18.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 3
    difference_pct: -1.00
    ci95_low: -2.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 5
    difference_pct: 0.00
    ci95_low: -1.00
    ci95_high: 1.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 20
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 1
    difference_pct: 45.50
    ci95_low: 45.00
    ci95_high: 46.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 3
    difference_pct: 59.50
    ci95_low: 57.00
    ci95_high: 62.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 5
    difference_pct: 4.00
    ci95_low: 3.00
    ci95_high: 5.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 20
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 1
    difference_pct: -88.00
    ci95_low: -92.00
    ci95_high: -84.00
  - learner: esfq
    versus: nfq-augmented
    delay: 3
    difference_pct: -60.50
    ci95_low: -64.00
    ci95_high: -57.00
  - learner: esfq
    versus: nfq-augmented
    delay: 5
    difference_pct: -4.50
    ci95_low: -5.00
    ci95_high: -4.00
  - learner: esfq
    versus: nfq-augmented
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 20
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 1
    difference_pct: -64.00
    ci95_low: -88.00
    ci95_high: -40.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 3
    difference_pct: -58.50
    ci95_low: -62.00
    ci95_high: -55.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 5
    difference_pct: -4.50
    ci95_low: -5.00
    ci95_high: -4.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 20
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 1
    difference_pct: -90.50
    ci95_low: -91.00
    ci95_high: -90.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 3
    difference_pct: -62.00
    ci95_low: -64.00
    ci95_high: -60.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 5
    difference_pct: -4.50
    ci95_low: -5.00
    ci95_high: -4.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 20
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 1
    difference_pct: -75.00
    ci95_low: -86.00
    ci95_high: -64.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 3
    difference_pct: -60.50
    ci95_low: -63.00
    ci95_high: -58.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 5
    difference_pct: -4.00
    ci95_low: -5.00
    ci95_high: -3.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 20
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 1
    difference_pct: -45.50
    ci95_low: -46.00
    ci95_high: -45.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 3
    difference_pct: -59.50
    ci95_low: -62.00
    ci95_high: -57.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 5
    difference_pct: -4.00
    ci95_low: -5.00
    ci95_high: -3.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 20
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
max_goal_reach:
  - learner: esfq
    delay: 1
    seeds: 2
    max_over_seeds: 16.00
    mean_over_seeds: 12.00
    std_over_seeds: 5.66
    mean_final_over_seeds: 7.50
    mean_over_episodes_and_seeds: 3.17
    mean_held_out_best: 9.95
    mean_held_out_last: 5.25
  - learner: esfq
    delay: 3
    seeds: 2
    max_over_seeds: 10.00
    mean_over_seeds: 8.50
    std_over_seeds: 2.12
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 2.96
    mean_held_out_best: 4.80
    mean_held_out_last: 1.85
  - learner: esfq
    delay: 5
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 1.31
    mean_held_out_best: 3.70
    mean_held_out_last: 3.90
  - learner: esfq
    delay: 10
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.62
    mean_held_out_best: 3.70
    mean_held_out_last: 3.80
  - learner: esfq
    delay: 20
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 2.90
    mean_held_out_best: 3.70
    mean_held_out_last: 3.80
  - learner: esfq
    delay: 27
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 4.05
    mean_held_out_best: 3.70
    mean_held_out_last: 3.80
  - learner: esfq-action-feedback
    delay: 1
    seeds: 2
    max_over_seeds: 60.00
    mean_over_seeds: 36.00
    std_over_seeds: 33.94
    mean_final_over_seeds: 5.50
    mean_over_episodes_and_seeds: 7.66
    mean_held_out_best: 33.80
    mean_held_out_last: 4.90
  - learner: esfq-action-feedback
    delay: 3
    seeds: 2
    max_over_seeds: 12.00
    mean_over_seeds: 10.50
    std_over_seeds: 2.12
    mean_final_over_seeds: 3.00
    mean_over_episodes_and_seeds: 3.77
    mean_held_out_best: 8.80
    mean_held_out_last: 5.25
  - learner: esfq-action-feedback
    delay: 5
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 4.37
    mean_held_out_best: 4.15
    mean_held_out_last: 3.80
  - learner: esfq-action-feedback
    delay: 10
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 5.23
    mean_held_out_best: 3.70
    mean_held_out_last: 5.65
  - learner: esfq-action-feedback
    delay: 20
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 4.08
    mean_held_out_best: 3.70
    mean_held_out_last: 4.50
  - learner: esfq-action-feedback
    delay: 27
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.00
    mean_over_episodes_and_seeds: 4.16
    mean_held_out_best: 3.70
    mean_held_out_last: 5.35
  - learner: esfq-searched
    delay: 1
    seeds: 2
    max_over_seeds: 10.00
    mean_over_seeds: 9.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 5.00
    mean_over_episodes_and_seeds: 3.45
    mean_held_out_best: 5.95
    mean_held_out_last: 4.30
  - learner: esfq-searched
    delay: 3
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 4.84
    mean_held_out_best: 3.70
    mean_held_out_last: 3.80
  - learner: esfq-searched
    delay: 5
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 5.44
    mean_held_out_best: 3.70
    mean_held_out_last: 3.70
  - learner: esfq-searched
    delay: 10
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.50
    mean_over_episodes_and_seeds: 3.54
    mean_held_out_best: 3.70
    mean_held_out_last: 2.10
  - learner: esfq-searched
    delay: 20
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 3.48
    mean_held_out_best: 3.70
    mean_held_out_last: 3.90
  - learner: esfq-searched
    delay: 27
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 3.45
    mean_held_out_best: 3.70
    mean_held_out_last: 3.90
  - learner: esfq-washout-1
    delay: 1
    seeds: 2
    max_over_seeds: 36.00
    mean_over_seeds: 25.00
    std_over_seeds: 15.56
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 6.77
    mean_held_out_best: 16.45
    mean_held_out_last: 9.75
  - learner: esfq-washout-1
    delay: 3
    seeds: 2
    max_over_seeds: 9.00
    mean_over_seeds: 8.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 4.67
    mean_held_out_best: 5.35
    mean_held_out_last: 4.70
  - learner: esfq-washout-1
    delay: 5
    seeds: 2
    max_over_seeds: 8.00
    mean_over_seeds: 7.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 4.73
    mean_held_out_best: 6.95
    mean_held_out_last: 3.80
  - learner: esfq-washout-1
    delay: 10
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 3.69
    mean_held_out_best: 3.70
    mean_held_out_last: 5.00
  - learner: esfq-washout-1
    delay: 20
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 1.00
    mean_over_episodes_and_seeds: 4.35
    mean_held_out_best: 3.70
    mean_held_out_last: 4.35
  - learner: esfq-washout-1
    delay: 27
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.00
    mean_over_episodes_and_seeds: 3.50
    mean_held_out_best: 3.70
    mean_held_out_last: 5.95
  - learner: nfq-augmented
    delay: 1
    seeds: 2
    max_over_seeds: 100.00
    mean_over_seeds: 100.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 70.00
    mean_over_episodes_and_seeds: 58.84
    mean_held_out_best: 99.55
    mean_held_out_last: 68.75
  - learner: nfq-augmented
    delay: 3
    seeds: 2
    max_over_seeds: 71.00
    mean_over_seeds: 69.00
    std_over_seeds: 2.83
    mean_final_over_seeds: 28.50
    mean_over_episodes_and_seeds: 19.76
    mean_held_out_best: 70.05
    mean_held_out_last: 27.90
  - learner: nfq-augmented
    delay: 5
    seeds: 2
    max_over_seeds: 12.00
    mean_over_seeds: 11.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 6.50
    mean_over_episodes_and_seeds: 6.38
    mean_held_out_best: 9.30
    mean_held_out_last: 7.60
  - learner: nfq-augmented
    delay: 10
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.50
    mean_over_episodes_and_seeds: 6.33
    mean_held_out_best: 3.70
    mean_held_out_last: 7.10
  - learner: nfq-augmented
    delay: 20
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 6.67
    mean_held_out_best: 3.65
    mean_held_out_last: 7.35
  - learner: nfq-augmented
    delay: 27
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.50
    mean_over_episodes_and_seeds: 5.95
    mean_held_out_best: 5.60
    mean_held_out_last: 7.40
  - learner: nfq-delay-line
    delay: 1
    seeds: 2
    max_over_seeds: 55.00
    mean_over_seeds: 54.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 18.50
    mean_over_episodes_and_seeds: 21.49
    mean_held_out_best: 45.50
    mean_held_out_last: 18.95
  - learner: nfq-delay-line
    delay: 3
    seeds: 2
    max_over_seeds: 10.00
    mean_over_seeds: 9.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 6.00
    mean_over_episodes_and_seeds: 6.53
    mean_held_out_best: 7.35
    mean_held_out_last: 7.65
  - learner: nfq-delay-line
    delay: 5
    seeds: 2
    max_over_seeds: 8.00
    mean_over_seeds: 7.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 7.50
    mean_over_episodes_and_seeds: 5.50
    mean_held_out_best: 5.60
    mean_held_out_last: 7.10
  - learner: nfq-delay-line
    delay: 10
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.00
    mean_over_episodes_and_seeds: 5.91
    mean_held_out_best: 4.20
    mean_held_out_last: 5.80
  - learner: nfq-delay-line
    delay: 20
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.00
    mean_over_episodes_and_seeds: 5.31
    mean_held_out_best: 3.65
    mean_held_out_last: 6.55
  - learner: nfq-delay-line
    delay: 27
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 6.04
    mean_held_out_best: 4.05
    mean_held_out_last: 6.35
episodes_to_80:
  - learner: esfq
    delay: 1
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 3
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 5
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 10
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 20
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 27
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 1
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 3
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 5
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 10
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 20
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 27
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 1
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 3
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 5
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 10
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 20
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 27
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 1
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 3
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 5
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 10
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 20
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 27
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 1
    seeds: 2
    seeds_reached: 2
    seeds_reached_held_out: 2
    mean_first_episode_80: 46.00
  - learner: nfq-augmented
    delay: 3
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 5
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 10
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 20
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 27
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 1
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 3
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 5
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 10
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 20
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 27
    seeds: 2
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
