# second-reading (default profile): the numbers its figure shows; floats to 2 decimals
target: second-reading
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
    ci95_low: 10.00
    ci95_high: 14.00
  - learner: esfq
    delay: 3
    seeds: 2
    mean_max_goal_reach_pct: 9.00
    ci95_low: 9.00
    ci95_high: 9.00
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
    mean_max_goal_reach_pct: 93.00
    ci95_low: 86.00
    ci95_high: 100.00
  - learner: esfq-action-feedback
    delay: 3
    seeds: 2
    mean_max_goal_reach_pct: 14.50
    ci95_low: 12.00
    ci95_high: 17.00
  - learner: esfq-action-feedback
    delay: 5
    seeds: 2
    mean_max_goal_reach_pct: 7.50
    ci95_low: 7.00
    ci95_high: 8.00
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
    mean_max_goal_reach_pct: 11.00
    ci95_low: 11.00
    ci95_high: 11.00
  - learner: esfq-searched
    delay: 3
    seeds: 2
    mean_max_goal_reach_pct: 7.50
    ci95_low: 7.00
    ci95_high: 8.00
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
    mean_max_goal_reach_pct: 16.00
    ci95_low: 15.00
    ci95_high: 17.00
  - learner: esfq-washout-1
    delay: 3
    seeds: 2
    mean_max_goal_reach_pct: 9.50
    ci95_low: 9.00
    ci95_high: 10.00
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
    mean_max_goal_reach_pct: 68.50
    ci95_low: 68.00
    ci95_high: 69.00
  - learner: nfq-augmented
    delay: 5
    seeds: 2
    mean_max_goal_reach_pct: 13.00
    ci95_low: 11.00
    ci95_high: 15.00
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
    mean_max_goal_reach_pct: 42.00
    ci95_low: 33.00
    ci95_high: 51.00
  - learner: nfq-delay-line
    delay: 3
    seeds: 2
    mean_max_goal_reach_pct: 10.00
    ci95_low: 10.00
    ci95_high: 10.00
  - learner: nfq-delay-line
    delay: 5
    seeds: 2
    mean_max_goal_reach_pct: 8.00
    ci95_low: 8.00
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
    difference_pct: -30.00
    ci95_low: -41.00
    ci95_high: -19.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 3
    difference_pct: -1.00
    ci95_low: -1.00
    ci95_high: -1.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 5
    difference_pct: -1.00
    ci95_low: -1.00
    ci95_high: -1.00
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
    difference_pct: 51.00
    ci95_low: 35.00
    ci95_high: 67.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 3
    difference_pct: 4.50
    ci95_low: 2.00
    ci95_high: 7.00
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
    difference_pct: -31.00
    ci95_low: -40.00
    ci95_high: -22.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 3
    difference_pct: -2.50
    ci95_low: -3.00
    ci95_high: -2.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 5
    difference_pct: -1.00
    ci95_low: -1.00
    ci95_high: -1.00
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
    difference_pct: -26.00
    ci95_low: -36.00
    ci95_high: -16.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 3
    difference_pct: -0.50
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 5
    difference_pct: -0.50
    ci95_low: -1.00
    ci95_high: 0.00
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
    difference_pct: 58.00
    ci95_low: 49.00
    ci95_high: 67.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 3
    difference_pct: 58.50
    ci95_low: 58.00
    ci95_high: 59.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 5
    difference_pct: 5.00
    ci95_low: 3.00
    ci95_high: 7.00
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
    ci95_low: -90.00
    ci95_high: -86.00
  - learner: esfq
    versus: nfq-augmented
    delay: 3
    difference_pct: -59.50
    ci95_low: -60.00
    ci95_high: -59.00
  - learner: esfq
    versus: nfq-augmented
    delay: 5
    difference_pct: -6.00
    ci95_low: -8.00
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
    difference_pct: -7.00
    ci95_low: -14.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 3
    difference_pct: -54.00
    ci95_low: -57.00
    ci95_high: -51.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 5
    difference_pct: -5.50
    ci95_low: -8.00
    ci95_high: -3.00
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
    difference_pct: -89.00
    ci95_low: -89.00
    ci95_high: -89.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 3
    difference_pct: -61.00
    ci95_low: -62.00
    ci95_high: -60.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 5
    difference_pct: -6.00
    ci95_low: -8.00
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
    difference_pct: -84.00
    ci95_low: -85.00
    ci95_high: -83.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 3
    difference_pct: -59.00
    ci95_low: -60.00
    ci95_high: -58.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 5
    difference_pct: -5.50
    ci95_low: -8.00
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
    difference_pct: -58.00
    ci95_low: -67.00
    ci95_high: -49.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 3
    difference_pct: -58.50
    ci95_low: -59.00
    ci95_high: -58.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 5
    difference_pct: -5.00
    ci95_low: -7.00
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
    max_over_seeds: 14.00
    mean_over_seeds: 12.00
    std_over_seeds: 2.83
    mean_final_over_seeds: 3.00
    mean_over_episodes_and_seeds: 3.75
    mean_held_out_best: 5.75
    mean_held_out_last: 4.20
  - learner: esfq
    delay: 3
    seeds: 2
    max_over_seeds: 9.00
    mean_over_seeds: 9.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 4.24
    mean_held_out_best: 4.60
    mean_held_out_last: 3.75
  - learner: esfq
    delay: 5
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 4.69
    mean_held_out_best: 3.65
    mean_held_out_last: 4.25
  - learner: esfq
    delay: 10
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.00
    mean_over_episodes_and_seeds: 4.03
    mean_held_out_best: 3.80
    mean_held_out_last: 3.45
  - learner: esfq
    delay: 20
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.86
    mean_held_out_best: 3.70
    mean_held_out_last: 3.80
  - learner: esfq
    delay: 27
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 3.91
    mean_held_out_best: 5.65
    mean_held_out_last: 3.90
  - learner: esfq-action-feedback
    delay: 1
    seeds: 2
    max_over_seeds: 100.00
    mean_over_seeds: 93.00
    std_over_seeds: 9.90
    mean_final_over_seeds: 44.00
    mean_over_episodes_and_seeds: 25.70
    mean_held_out_best: 88.90
    mean_held_out_last: 43.85
  - learner: esfq-action-feedback
    delay: 3
    seeds: 2
    max_over_seeds: 17.00
    mean_over_seeds: 14.50
    std_over_seeds: 3.54
    mean_final_over_seeds: 13.00
    mean_over_episodes_and_seeds: 4.89
    mean_held_out_best: 11.30
    mean_held_out_last: 11.00
  - learner: esfq-action-feedback
    delay: 5
    seeds: 2
    max_over_seeds: 8.00
    mean_over_seeds: 7.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 2.50
    mean_over_episodes_and_seeds: 3.98
    mean_held_out_best: 3.70
    mean_held_out_last: 5.60
  - learner: esfq-action-feedback
    delay: 10
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 4.28
    mean_held_out_best: 4.65
    mean_held_out_last: 3.80
  - learner: esfq-action-feedback
    delay: 20
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.79
    mean_held_out_best: 4.15
    mean_held_out_last: 3.80
  - learner: esfq-action-feedback
    delay: 27
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 1.50
    mean_over_episodes_and_seeds: 4.01
    mean_held_out_best: 4.65
    mean_held_out_last: 2.60
  - learner: esfq-searched
    delay: 1
    seeds: 2
    max_over_seeds: 11.00
    mean_over_seeds: 11.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 4.83
    mean_held_out_best: 5.45
    mean_held_out_last: 3.80
  - learner: esfq-searched
    delay: 3
    seeds: 2
    max_over_seeds: 8.00
    mean_over_seeds: 7.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 6.04
    mean_held_out_best: 3.70
    mean_held_out_last: 3.80
  - learner: esfq-searched
    delay: 5
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 6.81
    mean_held_out_best: 3.70
    mean_held_out_last: 3.70
  - learner: esfq-searched
    delay: 10
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 1.00
    mean_over_episodes_and_seeds: 3.73
    mean_held_out_best: 6.05
    mean_held_out_last: 2.85
  - learner: esfq-searched
    delay: 20
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 3.41
    mean_held_out_best: 3.70
    mean_held_out_last: 4.95
  - learner: esfq-searched
    delay: 27
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 3.26
    mean_held_out_best: 3.70
    mean_held_out_last: 3.00
  - learner: esfq-washout-1
    delay: 1
    seeds: 2
    max_over_seeds: 17.00
    mean_over_seeds: 16.00
    std_over_seeds: 1.41
    mean_final_over_seeds: 6.50
    mean_over_episodes_and_seeds: 4.80
    mean_held_out_best: 10.05
    mean_held_out_last: 7.15
  - learner: esfq-washout-1
    delay: 3
    seeds: 2
    max_over_seeds: 10.00
    mean_over_seeds: 9.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 5.50
    mean_over_episodes_and_seeds: 3.75
    mean_held_out_best: 8.15
    mean_held_out_last: 5.20
  - learner: esfq-washout-1
    delay: 5
    seeds: 2
    max_over_seeds: 8.00
    mean_over_seeds: 7.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 4.09
    mean_held_out_best: 6.20
    mean_held_out_last: 3.70
  - learner: esfq-washout-1
    delay: 10
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.50
    mean_over_episodes_and_seeds: 3.71
    mean_held_out_best: 5.40
    mean_held_out_last: 3.25
  - learner: esfq-washout-1
    delay: 20
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 4.31
    mean_held_out_best: 3.70
    mean_held_out_last: 5.15
  - learner: esfq-washout-1
    delay: 27
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 3.71
    mean_held_out_best: 5.35
    mean_held_out_last: 3.70
  - learner: nfq-augmented
    delay: 1
    seeds: 2
    max_over_seeds: 100.00
    mean_over_seeds: 100.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 65.00
    mean_over_episodes_and_seeds: 47.69
    mean_held_out_best: 97.50
    mean_held_out_last: 66.40
  - learner: nfq-augmented
    delay: 3
    seeds: 2
    max_over_seeds: 69.00
    mean_over_seeds: 68.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 22.50
    mean_over_episodes_and_seeds: 17.22
    mean_held_out_best: 70.95
    mean_held_out_last: 23.25
  - learner: nfq-augmented
    delay: 5
    seeds: 2
    max_over_seeds: 15.00
    mean_over_seeds: 13.00
    std_over_seeds: 2.83
    mean_final_over_seeds: 6.00
    mean_over_episodes_and_seeds: 5.95
    mean_held_out_best: 14.35
    mean_held_out_last: 7.75
  - learner: nfq-augmented
    delay: 10
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 5.88
    mean_held_out_best: 7.15
    mean_held_out_last: 6.80
  - learner: nfq-augmented
    delay: 20
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.50
    mean_over_episodes_and_seeds: 5.86
    mean_held_out_best: 4.65
    mean_held_out_last: 7.40
  - learner: nfq-augmented
    delay: 27
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.00
    mean_over_episodes_and_seeds: 5.83
    mean_held_out_best: 7.35
    mean_held_out_last: 6.30
  - learner: nfq-delay-line
    delay: 1
    seeds: 2
    max_over_seeds: 51.00
    mean_over_seeds: 42.00
    std_over_seeds: 12.73
    mean_final_over_seeds: 19.00
    mean_over_episodes_and_seeds: 12.55
    mean_held_out_best: 32.55
    mean_held_out_last: 17.40
  - learner: nfq-delay-line
    delay: 3
    seeds: 2
    max_over_seeds: 10.00
    mean_over_seeds: 10.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 7.50
    mean_over_episodes_and_seeds: 6.61
    mean_held_out_best: 8.05
    mean_held_out_last: 7.35
  - learner: nfq-delay-line
    delay: 5
    seeds: 2
    max_over_seeds: 8.00
    mean_over_seeds: 8.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 5.63
    mean_held_out_best: 6.35
    mean_held_out_last: 6.05
  - learner: nfq-delay-line
    delay: 10
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.50
    mean_over_episodes_and_seeds: 6.05
    mean_held_out_best: 3.35
    mean_held_out_last: 7.50
  - learner: nfq-delay-line
    delay: 20
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.50
    mean_over_episodes_and_seeds: 4.86
    mean_held_out_best: 5.65
    mean_held_out_last: 5.25
  - learner: nfq-delay-line
    delay: 27
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.50
    mean_over_episodes_and_seeds: 4.90
    mean_held_out_best: 4.20
    mean_held_out_last: 6.30
episodes_to_80:
  - learner: esfq
    delay: 1
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 3
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 5
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 10
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 20
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 27
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 1
    seeds: 2
    seeds_reached: 1
    mean_first_episode_80: 116.00
  - learner: esfq-action-feedback
    delay: 3
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 5
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 10
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 20
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 27
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 1
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 3
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 5
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 10
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 20
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 27
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 1
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 3
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 5
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 10
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 20
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 27
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 1
    seeds: 2
    seeds_reached: 2
    mean_first_episode_80: 75.00
  - learner: nfq-augmented
    delay: 3
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 5
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 10
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 20
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 27
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 1
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 3
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 5
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 10
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 20
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 27
    seeds: 2
    seeds_reached: 0
    mean_first_episode_80: null
