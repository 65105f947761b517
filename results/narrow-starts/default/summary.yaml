# narrow-starts (default profile): the numbers its figure shows; floats to 2 decimals
target: narrow-starts
profile: default
upper_bound:
  - delay: 1
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 2
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 3
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 4
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 5
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 6
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 7
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 8
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 9
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 10
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 11
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 12
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 13
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 14
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 15
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 16
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 17
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 18
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 19
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 20
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 21
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 22
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 23
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 24
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 25
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 98.00
  - delay: 26
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 92.00
  - delay: 27
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 99.00
    oracle_bang_bang_pct: 75.00
floors:
  - delay: 1
    constant_low_pct: 0.00
    constant_high_pct: 1.00
    random_pct: 4.00
    null_pct: 0.00
    best_floor_pct: 4.00
  - delay: 2
    constant_low_pct: 0.00
    constant_high_pct: 1.00
    random_pct: 4.00
    null_pct: 0.00
    best_floor_pct: 4.00
  - delay: 3
    constant_low_pct: 0.00
    constant_high_pct: 1.00
    random_pct: 5.00
    null_pct: 0.00
    best_floor_pct: 5.00
  - delay: 4
    constant_low_pct: 0.00
    constant_high_pct: 1.00
    random_pct: 5.00
    null_pct: 0.00
    best_floor_pct: 5.00
  - delay: 5
    constant_low_pct: 0.00
    constant_high_pct: 1.00
    random_pct: 5.00
    null_pct: 0.00
    best_floor_pct: 5.00
  - delay: 6
    constant_low_pct: 0.00
    constant_high_pct: 1.00
    random_pct: 5.00
    null_pct: 0.00
    best_floor_pct: 5.00
  - delay: 7
    constant_low_pct: 0.00
    constant_high_pct: 1.00
    random_pct: 5.00
    null_pct: 0.00
    best_floor_pct: 5.00
  - delay: 8
    constant_low_pct: 0.00
    constant_high_pct: 1.00
    random_pct: 5.00
    null_pct: 0.00
    best_floor_pct: 5.00
  - delay: 9
    constant_low_pct: 0.00
    constant_high_pct: 1.00
    random_pct: 5.00
    null_pct: 0.00
    best_floor_pct: 5.00
  - delay: 10
    constant_low_pct: 0.00
    constant_high_pct: 1.00
    random_pct: 4.00
    null_pct: 0.00
    best_floor_pct: 4.00
  - delay: 11
    constant_low_pct: 0.00
    constant_high_pct: 1.00
    random_pct: 2.00
    null_pct: 0.00
    best_floor_pct: 2.00
  - delay: 12
    constant_low_pct: 0.00
    constant_high_pct: 1.00
    random_pct: 2.00
    null_pct: 0.00
    best_floor_pct: 2.00
  - delay: 13
    constant_low_pct: 0.00
    constant_high_pct: 2.00
    random_pct: 6.00
    null_pct: 0.00
    best_floor_pct: 6.00
  - delay: 14
    constant_low_pct: 0.00
    constant_high_pct: 3.00
    random_pct: 5.00
    null_pct: 0.00
    best_floor_pct: 5.00
  - delay: 15
    constant_low_pct: 0.00
    constant_high_pct: 4.00
    random_pct: 5.00
    null_pct: 0.00
    best_floor_pct: 5.00
  - delay: 16
    constant_low_pct: 1.00
    constant_high_pct: 4.00
    random_pct: 4.00
    null_pct: 0.00
    best_floor_pct: 4.00
  - delay: 17
    constant_low_pct: 1.00
    constant_high_pct: 6.00
    random_pct: 3.00
    null_pct: 0.00
    best_floor_pct: 6.00
  - delay: 18
    constant_low_pct: 1.00
    constant_high_pct: 6.00
    random_pct: 5.00
    null_pct: 0.00
    best_floor_pct: 6.00
  - delay: 19
    constant_low_pct: 2.00
    constant_high_pct: 6.00
    random_pct: 6.00
    null_pct: 0.00
    best_floor_pct: 6.00
  - delay: 20
    constant_low_pct: 2.00
    constant_high_pct: 7.00
    random_pct: 5.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 21
    constant_low_pct: 3.00
    constant_high_pct: 6.00
    random_pct: 5.00
    null_pct: 0.00
    best_floor_pct: 6.00
  - delay: 22
    constant_low_pct: 4.00
    constant_high_pct: 8.00
    random_pct: 5.00
    null_pct: 0.00
    best_floor_pct: 8.00
  - delay: 23
    constant_low_pct: 6.00
    constant_high_pct: 6.00
    random_pct: 4.00
    null_pct: 0.00
    best_floor_pct: 6.00
  - delay: 24
    constant_low_pct: 4.00
    constant_high_pct: 5.00
    random_pct: 2.00
    null_pct: 0.00
    best_floor_pct: 5.00
  - delay: 25
    constant_low_pct: 4.00
    constant_high_pct: 5.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 5.00
  - delay: 26
    constant_low_pct: 4.00
    constant_high_pct: 4.00
    random_pct: 2.00
    null_pct: 0.00
    best_floor_pct: 4.00
  - delay: 27
    constant_low_pct: 4.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 4.00
bootstrap_means:
  - learner: esfq
    delay: 1
    seeds: 2
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    delay: 3
    seeds: 2
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: esfq
    delay: 5
    seeds: 2
    mean_max_goal_reach_pct: 15.50
    ci95_low: 13.00
    ci95_high: 18.00
  - learner: esfq
    delay: 10
    seeds: 2
    mean_max_goal_reach_pct: 4.50
    ci95_low: 0.00
    ci95_high: 9.00
  - learner: esfq
    delay: 20
    seeds: 2
    mean_max_goal_reach_pct: 12.00
    ci95_low: 12.00
    ci95_high: 12.00
  - learner: esfq
    delay: 27
    seeds: 2
    mean_max_goal_reach_pct: 6.50
    ci95_low: 6.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 1
    seeds: 2
    mean_max_goal_reach_pct: 14.50
    ci95_low: 5.00
    ci95_high: 24.00
  - learner: esfq-action-feedback
    delay: 3
    seeds: 2
    mean_max_goal_reach_pct: 6.00
    ci95_low: 0.00
    ci95_high: 12.00
  - learner: esfq-action-feedback
    delay: 5
    seeds: 2
    mean_max_goal_reach_pct: 10.00
    ci95_low: 7.00
    ci95_high: 13.00
  - learner: esfq-action-feedback
    delay: 10
    seeds: 2
    mean_max_goal_reach_pct: 10.00
    ci95_low: 9.00
    ci95_high: 11.00
  - learner: esfq-action-feedback
    delay: 20
    seeds: 2
    mean_max_goal_reach_pct: 10.50
    ci95_low: 8.00
    ci95_high: 13.00
  - learner: esfq-action-feedback
    delay: 27
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 1
    seeds: 2
    mean_max_goal_reach_pct: 10.00
    ci95_low: 7.00
    ci95_high: 13.00
  - learner: esfq-washout-1
    delay: 3
    seeds: 2
    mean_max_goal_reach_pct: 16.00
    ci95_low: 11.00
    ci95_high: 21.00
  - learner: esfq-washout-1
    delay: 5
    seeds: 2
    mean_max_goal_reach_pct: 10.50
    ci95_low: 8.00
    ci95_high: 13.00
  - learner: esfq-washout-1
    delay: 10
    seeds: 2
    mean_max_goal_reach_pct: 3.00
    ci95_low: 0.00
    ci95_high: 6.00
  - learner: esfq-washout-1
    delay: 20
    seeds: 2
    mean_max_goal_reach_pct: 11.50
    ci95_low: 11.00
    ci95_high: 12.00
  - learner: esfq-washout-1
    delay: 27
    seeds: 2
    mean_max_goal_reach_pct: 8.00
    ci95_low: 8.00
    ci95_high: 8.00
  - learner: nfq-augmented
    delay: 1
    seeds: 2
    mean_max_goal_reach_pct: 69.00
    ci95_low: 45.00
    ci95_high: 93.00
  - learner: nfq-augmented
    delay: 3
    seeds: 2
    mean_max_goal_reach_pct: 27.00
    ci95_low: 17.00
    ci95_high: 37.00
  - learner: nfq-augmented
    delay: 5
    seeds: 2
    mean_max_goal_reach_pct: 37.00
    ci95_low: 28.00
    ci95_high: 46.00
  - learner: nfq-augmented
    delay: 10
    seeds: 2
    mean_max_goal_reach_pct: 35.00
    ci95_low: 24.00
    ci95_high: 46.00
  - learner: nfq-augmented
    delay: 20
    seeds: 2
    mean_max_goal_reach_pct: 15.00
    ci95_low: 11.00
    ci95_high: 19.00
  - learner: nfq-augmented
    delay: 27
    seeds: 2
    mean_max_goal_reach_pct: 7.50
    ci95_low: 7.00
    ci95_high: 8.00
  - learner: nfq-delay-line
    delay: 1
    seeds: 2
    mean_max_goal_reach_pct: 10.50
    ci95_low: 10.00
    ci95_high: 11.00
  - learner: nfq-delay-line
    delay: 3
    seeds: 2
    mean_max_goal_reach_pct: 6.00
    ci95_low: 5.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 5
    seeds: 2
    mean_max_goal_reach_pct: 6.50
    ci95_low: 6.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 10
    seeds: 2
    mean_max_goal_reach_pct: 3.50
    ci95_low: 3.00
    ci95_high: 4.00
  - learner: nfq-delay-line
    delay: 20
    seeds: 2
    mean_max_goal_reach_pct: 10.00
    ci95_low: 10.00
    ci95_high: 10.00
  - learner: nfq-delay-line
    delay: 27
    seeds: 2
    mean_max_goal_reach_pct: 5.00
    ci95_low: 5.00
    ci95_high: 5.00
bootstrap_differences:
  - learner: esfq
    versus: nfq-delay-line
    delay: 1
    difference_pct: -10.50
    ci95_low: -11.00
    ci95_high: -10.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 3
    difference_pct: -5.00
    ci95_low: -6.00
    ci95_high: -4.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 5
    difference_pct: 9.00
    ci95_low: 6.00
    ci95_high: 12.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 10
    difference_pct: 1.00
    ci95_low: -4.00
    ci95_high: 6.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 20
    difference_pct: 2.00
    ci95_low: 2.00
    ci95_high: 2.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 27
    difference_pct: 1.50
    ci95_low: 1.00
    ci95_high: 2.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 1
    difference_pct: 4.00
    ci95_low: -6.00
    ci95_high: 14.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 3
    difference_pct: 0.00
    ci95_low: -7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 5
    difference_pct: 3.50
    ci95_low: 0.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 10
    difference_pct: 6.50
    ci95_low: 5.00
    ci95_high: 8.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 20
    difference_pct: 0.50
    ci95_low: -2.00
    ci95_high: 3.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 27
    difference_pct: 2.00
    ci95_low: 2.00
    ci95_high: 2.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 1
    difference_pct: -0.50
    ci95_low: -4.00
    ci95_high: 3.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 3
    difference_pct: 10.00
    ci95_low: 4.00
    ci95_high: 16.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 5
    difference_pct: 4.00
    ci95_low: 1.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 10
    difference_pct: -0.50
    ci95_low: -4.00
    ci95_high: 3.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 20
    difference_pct: 1.50
    ci95_low: 1.00
    ci95_high: 2.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 27
    difference_pct: 3.00
    ci95_low: 3.00
    ci95_high: 3.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 1
    difference_pct: 58.50
    ci95_low: 34.00
    ci95_high: 83.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 3
    difference_pct: 21.00
    ci95_low: 10.00
    ci95_high: 32.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 5
    difference_pct: 30.50
    ci95_low: 21.00
    ci95_high: 40.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 10
    difference_pct: 31.50
    ci95_low: 20.00
    ci95_high: 43.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 20
    difference_pct: 5.00
    ci95_low: 1.00
    ci95_high: 9.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 27
    difference_pct: 2.50
    ci95_low: 2.00
    ci95_high: 3.00
  - learner: esfq
    versus: nfq-augmented
    delay: 1
    difference_pct: -69.00
    ci95_low: -93.00
    ci95_high: -45.00
  - learner: esfq
    versus: nfq-augmented
    delay: 3
    difference_pct: -26.00
    ci95_low: -36.00
    ci95_high: -16.00
  - learner: esfq
    versus: nfq-augmented
    delay: 5
    difference_pct: -21.50
    ci95_low: -33.00
    ci95_high: -10.00
  - learner: esfq
    versus: nfq-augmented
    delay: 10
    difference_pct: -30.50
    ci95_low: -46.00
    ci95_high: -15.00
  - learner: esfq
    versus: nfq-augmented
    delay: 20
    difference_pct: -3.00
    ci95_low: -7.00
    ci95_high: 1.00
  - learner: esfq
    versus: nfq-augmented
    delay: 27
    difference_pct: -1.00
    ci95_low: -2.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 1
    difference_pct: -54.50
    ci95_low: -88.00
    ci95_high: -21.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 3
    difference_pct: -21.00
    ci95_low: -37.00
    ci95_high: -5.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 5
    difference_pct: -27.00
    ci95_low: -39.00
    ci95_high: -15.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 10
    difference_pct: -25.00
    ci95_low: -37.00
    ci95_high: -13.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 20
    difference_pct: -4.50
    ci95_low: -11.00
    ci95_high: 2.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 27
    difference_pct: -0.50
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 1
    difference_pct: -59.00
    ci95_low: -86.00
    ci95_high: -32.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 3
    difference_pct: -11.00
    ci95_low: -26.00
    ci95_high: 4.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 5
    difference_pct: -26.50
    ci95_low: -38.00
    ci95_high: -15.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 10
    difference_pct: -32.00
    ci95_low: -46.00
    ci95_high: -18.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 20
    difference_pct: -3.50
    ci95_low: -8.00
    ci95_high: 1.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 27
    difference_pct: 0.50
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 1
    difference_pct: -58.50
    ci95_low: -83.00
    ci95_high: -34.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 3
    difference_pct: -21.00
    ci95_low: -32.00
    ci95_high: -10.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 5
    difference_pct: -30.50
    ci95_low: -40.00
    ci95_high: -21.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 10
    difference_pct: -31.50
    ci95_low: -43.00
    ci95_high: -20.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 20
    difference_pct: -5.00
    ci95_low: -9.00
    ci95_high: -1.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 27
    difference_pct: -2.50
    ci95_low: -3.00
    ci95_high: -2.00
max_goal_reach:
  - learner: esfq
    delay: 1
    seeds: 2
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 1.50
    mean_held_out_last: 1.50
  - learner: esfq
    delay: 3
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 1.00
    mean_over_episodes_and_seeds: 1.00
    mean_held_out_best: 0.90
    mean_held_out_last: 0.90
  - learner: esfq
    delay: 5
    seeds: 2
    max_over_seeds: 18.00
    mean_over_seeds: 15.50
    std_over_seeds: 3.54
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 1.05
    mean_held_out_best: 13.90
    mean_held_out_last: 1.50
  - learner: esfq
    delay: 10
    seeds: 2
    max_over_seeds: 9.00
    mean_over_seeds: 4.50
    std_over_seeds: 6.36
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.23
    mean_held_out_best: 4.35
    mean_held_out_last: 1.50
  - learner: esfq
    delay: 20
    seeds: 2
    max_over_seeds: 12.00
    mean_over_seeds: 12.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.73
    mean_held_out_best: 7.60
    mean_held_out_last: 3.70
  - learner: esfq
    delay: 27
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 6.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 0.50
    mean_over_episodes_and_seeds: 1.65
    mean_held_out_best: 2.55
    mean_held_out_last: 2.45
  - learner: esfq-action-feedback
    delay: 1
    seeds: 2
    max_over_seeds: 24.00
    mean_over_seeds: 14.50
    std_over_seeds: 13.44
    mean_final_over_seeds: 0.50
    mean_over_episodes_and_seeds: 0.62
    mean_held_out_best: 15.60
    mean_held_out_last: 1.20
  - learner: esfq-action-feedback
    delay: 3
    seeds: 2
    max_over_seeds: 12.00
    mean_over_seeds: 6.00
    std_over_seeds: 8.49
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.07
    mean_held_out_best: 5.70
    mean_held_out_last: 1.50
  - learner: esfq-action-feedback
    delay: 5
    seeds: 2
    max_over_seeds: 13.00
    mean_over_seeds: 10.00
    std_over_seeds: 4.24
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.83
    mean_held_out_best: 10.80
    mean_held_out_last: 1.50
  - learner: esfq-action-feedback
    delay: 10
    seeds: 2
    max_over_seeds: 11.00
    mean_over_seeds: 10.00
    std_over_seeds: 1.41
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 2.00
    mean_held_out_best: 11.45
    mean_held_out_last: 3.70
  - learner: esfq-action-feedback
    delay: 20
    seeds: 2
    max_over_seeds: 13.00
    mean_over_seeds: 10.50
    std_over_seeds: 3.54
    mean_final_over_seeds: 2.00
    mean_over_episodes_and_seeds: 2.45
    mean_held_out_best: 5.10
    mean_held_out_last: 2.70
  - learner: esfq-action-feedback
    delay: 27
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.50
    mean_over_episodes_and_seeds: 1.73
    mean_held_out_best: 3.25
    mean_held_out_last: 1.20
  - learner: esfq-washout-1
    delay: 1
    seeds: 2
    max_over_seeds: 13.00
    mean_over_seeds: 10.00
    std_over_seeds: 4.24
    mean_final_over_seeds: 2.50
    mean_over_episodes_and_seeds: 2.85
    mean_held_out_best: 10.15
    mean_held_out_last: 3.30
  - learner: esfq-washout-1
    delay: 3
    seeds: 2
    max_over_seeds: 21.00
    mean_over_seeds: 16.00
    std_over_seeds: 7.07
    mean_final_over_seeds: 0.50
    mean_over_episodes_and_seeds: 1.65
    mean_held_out_best: 13.10
    mean_held_out_last: 1.20
  - learner: esfq-washout-1
    delay: 5
    seeds: 2
    max_over_seeds: 13.00
    mean_over_seeds: 10.50
    std_over_seeds: 3.54
    mean_final_over_seeds: 0.50
    mean_over_episodes_and_seeds: 0.48
    mean_held_out_best: 8.55
    mean_held_out_last: 1.20
  - learner: esfq-washout-1
    delay: 10
    seeds: 2
    max_over_seeds: 6.00
    mean_over_seeds: 3.00
    std_over_seeds: 4.24
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.15
    mean_held_out_best: 5.10
    mean_held_out_last: 1.50
  - learner: esfq-washout-1
    delay: 20
    seeds: 2
    max_over_seeds: 12.00
    mean_over_seeds: 11.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 2.00
    mean_over_episodes_and_seeds: 4.01
    mean_held_out_best: 6.90
    mean_held_out_last: 2.70
  - learner: esfq-washout-1
    delay: 27
    seeds: 2
    max_over_seeds: 8.00
    mean_over_seeds: 8.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 1.00
    mean_over_episodes_and_seeds: 2.03
    mean_held_out_best: 3.80
    mean_held_out_last: 1.95
  - learner: nfq-augmented
    delay: 1
    seeds: 2
    max_over_seeds: 93.00
    mean_over_seeds: 69.00
    std_over_seeds: 33.94
    mean_final_over_seeds: 36.00
    mean_over_episodes_and_seeds: 16.96
    mean_held_out_best: 69.15
    mean_held_out_last: 39.30
  - learner: nfq-augmented
    delay: 3
    seeds: 2
    max_over_seeds: 37.00
    mean_over_seeds: 27.00
    std_over_seeds: 14.14
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 7.58
    mean_held_out_best: 22.80
    mean_held_out_last: 4.30
  - learner: nfq-augmented
    delay: 5
    seeds: 2
    max_over_seeds: 46.00
    mean_over_seeds: 37.00
    std_over_seeds: 12.73
    mean_final_over_seeds: 20.00
    mean_over_episodes_and_seeds: 7.68
    mean_held_out_best: 30.05
    mean_held_out_last: 17.90
  - learner: nfq-augmented
    delay: 10
    seeds: 2
    max_over_seeds: 46.00
    mean_over_seeds: 35.00
    std_over_seeds: 15.56
    mean_final_over_seeds: 6.00
    mean_over_episodes_and_seeds: 5.75
    mean_held_out_best: 33.75
    mean_held_out_last: 6.50
  - learner: nfq-augmented
    delay: 20
    seeds: 2
    max_over_seeds: 19.00
    mean_over_seeds: 15.00
    std_over_seeds: 5.66
    mean_final_over_seeds: 8.00
    mean_over_episodes_and_seeds: 5.60
    mean_held_out_best: 13.45
    mean_held_out_last: 5.80
  - learner: nfq-augmented
    delay: 27
    seeds: 2
    max_over_seeds: 8.00
    mean_over_seeds: 7.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 2.50
    mean_over_episodes_and_seeds: 3.82
    mean_held_out_best: 4.05
    mean_held_out_last: 3.35
  - learner: nfq-delay-line
    delay: 1
    seeds: 2
    max_over_seeds: 11.00
    mean_over_seeds: 10.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 2.20
    mean_held_out_best: 8.10
    mean_held_out_last: 5.05
  - learner: nfq-delay-line
    delay: 3
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 6.00
    std_over_seeds: 1.41
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 2.09
    mean_held_out_best: 3.30
    mean_held_out_last: 3.35
  - learner: nfq-delay-line
    delay: 5
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 6.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 2.50
    mean_over_episodes_and_seeds: 1.69
    mean_held_out_best: 5.35
    mean_held_out_last: 2.65
  - learner: nfq-delay-line
    delay: 10
    seeds: 2
    max_over_seeds: 4.00
    mean_over_seeds: 3.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 0.50
    mean_over_episodes_and_seeds: 1.04
    mean_held_out_best: 1.85
    mean_held_out_last: 2.30
  - learner: nfq-delay-line
    delay: 20
    seeds: 2
    max_over_seeds: 10.00
    mean_over_seeds: 10.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.00
    mean_over_episodes_and_seeds: 5.65
    mean_held_out_best: 4.20
    mean_held_out_last: 2.95
  - learner: nfq-delay-line
    delay: 27
    seeds: 2
    max_over_seeds: 5.00
    mean_over_seeds: 5.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 1.50
    mean_over_episodes_and_seeds: 2.42
    mean_held_out_best: 4.65
    mean_held_out_last: 3.05
