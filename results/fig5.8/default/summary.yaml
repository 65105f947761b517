# fig5.8 (default profile): the numbers its figure shows; floats to 2 decimals
target: fig5.8
profile: default
upper_bound:
  - delay: 1
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 99.00
    oracle_bang_bang_pct: 75.00
  - delay: 2
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 90.00
    oracle_bang_bang_pct: 65.00
  - delay: 3
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 74.00
    oracle_bang_bang_pct: 52.00
  - delay: 4
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 59.00
    oracle_bang_bang_pct: 45.00
  - delay: 5
    plant: cartpole
    reachable_pct: 96.00
    oracle_beam_pct: 49.00
    oracle_bang_bang_pct: 38.00
  - delay: 6
    plant: cartpole
    reachable_pct: 86.00
    oracle_beam_pct: 41.00
    oracle_bang_bang_pct: 31.00
  - delay: 7
    plant: cartpole
    reachable_pct: 70.00
    oracle_beam_pct: 34.00
    oracle_bang_bang_pct: 23.00
  - delay: 8
    plant: cartpole
    reachable_pct: 58.00
    oracle_beam_pct: 28.00
    oracle_bang_bang_pct: 17.00
  - delay: 9
    plant: cartpole
    reachable_pct: 49.00
    oracle_beam_pct: 21.00
    oracle_bang_bang_pct: 17.00
  - delay: 10
    plant: cartpole
    reachable_pct: 43.00
    oracle_beam_pct: 17.00
    oracle_bang_bang_pct: 9.00
  - delay: 11
    plant: cartpole
    reachable_pct: 32.00
    oracle_beam_pct: 12.00
    oracle_bang_bang_pct: 7.00
  - delay: 12
    plant: cartpole
    reachable_pct: 27.00
    oracle_beam_pct: 9.00
    oracle_bang_bang_pct: 6.00
  - delay: 13
    plant: cartpole
    reachable_pct: 21.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 3.00
  - delay: 14
    plant: cartpole
    reachable_pct: 17.00
    oracle_beam_pct: 5.00
    oracle_bang_bang_pct: 2.00
  - delay: 15
    plant: cartpole
    reachable_pct: 11.00
    oracle_beam_pct: 3.00
    oracle_bang_bang_pct: 1.00
  - delay: 16
    plant: cartpole
    reachable_pct: 9.00
    oracle_beam_pct: 2.00
    oracle_bang_bang_pct: 1.00
  - delay: 17
    plant: cartpole
    reachable_pct: 7.00
    oracle_beam_pct: 1.00
    oracle_bang_bang_pct: 1.00
  - delay: 18
    plant: cartpole
    reachable_pct: 5.00
    oracle_beam_pct: 1.00
    oracle_bang_bang_pct: 1.00
  - delay: 19
    plant: cartpole
    reachable_pct: 2.00
    oracle_beam_pct: 1.00
    oracle_bang_bang_pct: 1.00
  - delay: 20
    plant: cartpole
    reachable_pct: 2.00
    oracle_beam_pct: 1.00
    oracle_bang_bang_pct: 1.00
  - delay: 21
    plant: cartpole
    reachable_pct: 1.00
    oracle_beam_pct: 1.00
    oracle_bang_bang_pct: 1.00
  - delay: 22
    plant: cartpole
    reachable_pct: 1.00
    oracle_beam_pct: 1.00
    oracle_bang_bang_pct: 1.00
  - delay: 23
    plant: cartpole
    reachable_pct: 1.00
    oracle_beam_pct: 1.00
    oracle_bang_bang_pct: 0.00
  - delay: 24
    plant: cartpole
    reachable_pct: 1.00
    oracle_beam_pct: 0.00
    oracle_bang_bang_pct: 0.00
  - delay: 25
    plant: cartpole
    reachable_pct: 1.00
    oracle_beam_pct: 0.00
    oracle_bang_bang_pct: 0.00
  - delay: 26
    plant: cartpole
    reachable_pct: 1.00
    oracle_beam_pct: 0.00
    oracle_bang_bang_pct: 0.00
  - delay: 27
    plant: cartpole
    reachable_pct: 1.00
    oracle_beam_pct: 0.00
    oracle_bang_bang_pct: 0.00
floors:
  - delay: 1
    constant_low_pct: 5.00
    constant_high_pct: 0.00
    random_pct: 5.00
    null_pct: 0.00
    best_floor_pct: 5.00
  - delay: 2
    constant_low_pct: 4.00
    constant_high_pct: 0.00
    random_pct: 3.00
    null_pct: 0.00
    best_floor_pct: 4.00
  - delay: 3
    constant_low_pct: 4.00
    constant_high_pct: 1.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 4.00
  - delay: 4
    constant_low_pct: 2.00
    constant_high_pct: 2.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 2.00
  - delay: 5
    constant_low_pct: 3.00
    constant_high_pct: 1.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 3.00
  - delay: 6
    constant_low_pct: 1.00
    constant_high_pct: 3.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 3.00
  - delay: 7
    constant_low_pct: 0.00
    constant_high_pct: 3.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 3.00
  - delay: 8
    constant_low_pct: 0.00
    constant_high_pct: 1.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 1.00
  - delay: 9
    constant_low_pct: 1.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 1.00
  - delay: 10
    constant_low_pct: 0.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 0.00
  - delay: 11
    constant_low_pct: 0.00
    constant_high_pct: 1.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 1.00
  - delay: 12
    constant_low_pct: 0.00
    constant_high_pct: 1.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 1.00
  - delay: 13
    constant_low_pct: 0.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 0.00
  - delay: 14
    constant_low_pct: 0.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 0.00
  - delay: 15
    constant_low_pct: 0.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 0.00
  - delay: 16
    constant_low_pct: 0.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 0.00
  - delay: 17
    constant_low_pct: 0.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 0.00
  - delay: 18
    constant_low_pct: 0.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 0.00
  - delay: 19
    constant_low_pct: 0.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 0.00
  - delay: 20
    constant_low_pct: 0.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 0.00
  - delay: 21
    constant_low_pct: 0.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 0.00
  - delay: 22
    constant_low_pct: 0.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 0.00
  - delay: 23
    constant_low_pct: 0.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 0.00
  - delay: 24
    constant_low_pct: 0.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 0.00
  - delay: 25
    constant_low_pct: 0.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 0.00
  - delay: 26
    constant_low_pct: 0.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 0.00
  - delay: 27
    constant_low_pct: 0.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 0.00
bootstrap_means:
  - learner: esfq
    delay: 1
    seeds: 2
    mean_max_goal_reach_pct: 6.50
    ci95_low: 6.00
    ci95_high: 7.00
  - learner: esfq
    delay: 3
    seeds: 2
    mean_max_goal_reach_pct: 7.00
    ci95_low: 6.00
    ci95_high: 8.00
  - learner: esfq
    delay: 5
    seeds: 2
    mean_max_goal_reach_pct: 3.50
    ci95_low: 3.00
    ci95_high: 4.00
  - learner: esfq
    delay: 10
    seeds: 2
    mean_max_goal_reach_pct: 0.50
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq
    delay: 20
    seeds: 2
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    delay: 27
    seeds: 2
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    delay: 1
    seeds: 2
    mean_max_goal_reach_pct: 7.50
    ci95_low: 5.00
    ci95_high: 10.00
  - learner: esfq-action-feedback
    delay: 3
    seeds: 2
    mean_max_goal_reach_pct: 6.50
    ci95_low: 5.00
    ci95_high: 8.00
  - learner: esfq-action-feedback
    delay: 5
    seeds: 2
    mean_max_goal_reach_pct: 3.00
    ci95_low: 3.00
    ci95_high: 3.00
  - learner: esfq-action-feedback
    delay: 10
    seeds: 2
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: esfq-action-feedback
    delay: 20
    seeds: 2
    mean_max_goal_reach_pct: 0.50
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-action-feedback
    delay: 27
    seeds: 2
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    delay: 1
    seeds: 2
    mean_max_goal_reach_pct: 6.50
    ci95_low: 5.00
    ci95_high: 8.00
  - learner: esfq-searched
    delay: 3
    seeds: 2
    mean_max_goal_reach_pct: 4.00
    ci95_low: 4.00
    ci95_high: 4.00
  - learner: esfq-searched
    delay: 5
    seeds: 2
    mean_max_goal_reach_pct: 2.00
    ci95_low: 1.00
    ci95_high: 3.00
  - learner: esfq-searched
    delay: 10
    seeds: 2
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: esfq-searched
    delay: 20
    seeds: 2
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: esfq-searched
    delay: 27
    seeds: 2
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    delay: 1
    seeds: 2
    mean_max_goal_reach_pct: 6.00
    ci95_low: 5.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 3
    seeds: 2
    mean_max_goal_reach_pct: 6.00
    ci95_low: 4.00
    ci95_high: 8.00
  - learner: esfq-washout-1
    delay: 5
    seeds: 2
    mean_max_goal_reach_pct: 3.50
    ci95_low: 3.00
    ci95_high: 4.00
  - learner: esfq-washout-1
    delay: 10
    seeds: 2
    mean_max_goal_reach_pct: 0.50
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-washout-1
    delay: 20
    seeds: 2
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: esfq-washout-1
    delay: 27
    seeds: 2
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    delay: 1
    seeds: 2
    mean_max_goal_reach_pct: 43.00
    ci95_low: 23.00
    ci95_high: 63.00
  - learner: nfq-augmented
    delay: 3
    seeds: 2
    mean_max_goal_reach_pct: 9.50
    ci95_low: 9.00
    ci95_high: 10.00
  - learner: nfq-augmented
    delay: 5
    seeds: 2
    mean_max_goal_reach_pct: 7.50
    ci95_low: 6.00
    ci95_high: 9.00
  - learner: nfq-augmented
    delay: 10
    seeds: 2
    mean_max_goal_reach_pct: 1.50
    ci95_low: 1.00
    ci95_high: 2.00
  - learner: nfq-augmented
    delay: 20
    seeds: 2
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: nfq-augmented
    delay: 27
    seeds: 2
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    delay: 1
    seeds: 2
    mean_max_goal_reach_pct: 9.50
    ci95_low: 9.00
    ci95_high: 10.00
  - learner: nfq-delay-line
    delay: 3
    seeds: 2
    mean_max_goal_reach_pct: 8.50
    ci95_low: 8.00
    ci95_high: 9.00
  - learner: nfq-delay-line
    delay: 5
    seeds: 2
    mean_max_goal_reach_pct: 6.50
    ci95_low: 6.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 10
    seeds: 2
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: nfq-delay-line
    delay: 20
    seeds: 2
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: nfq-delay-line
    delay: 27
    seeds: 2
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
bootstrap_differences:
  - learner: esfq
    versus: nfq-delay-line
    delay: 1
    difference_pct: -3.00
    ci95_low: -4.00
    ci95_high: -2.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 3
    difference_pct: -1.50
    ci95_low: -3.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 5
    difference_pct: -3.00
    ci95_low: -4.00
    ci95_high: -2.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 10
    difference_pct: -0.50
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 20
    difference_pct: -1.00
    ci95_low: -1.00
    ci95_high: -1.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 1
    difference_pct: -2.00
    ci95_low: -5.00
    ci95_high: 1.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 3
    difference_pct: -2.00
    ci95_low: -4.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 5
    difference_pct: -3.50
    ci95_low: -4.00
    ci95_high: -3.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 20
    difference_pct: -0.50
    ci95_low: -1.00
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
    difference_pct: -3.00
    ci95_low: -5.00
    ci95_high: -1.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 3
    difference_pct: -4.50
    ci95_low: -5.00
    ci95_high: -4.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 5
    difference_pct: -4.50
    ci95_low: -6.00
    ci95_high: -3.00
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
    difference_pct: -3.50
    ci95_low: -5.00
    ci95_high: -2.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 3
    difference_pct: -2.50
    ci95_low: -5.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 5
    difference_pct: -3.00
    ci95_low: -4.00
    ci95_high: -2.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 10
    difference_pct: -0.50
    ci95_low: -1.00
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
    difference_pct: 33.50
    ci95_low: 13.00
    ci95_high: 54.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 3
    difference_pct: 1.00
    ci95_low: 0.00
    ci95_high: 2.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 5
    difference_pct: 1.00
    ci95_low: -1.00
    ci95_high: 3.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 10
    difference_pct: 0.50
    ci95_low: 0.00
    ci95_high: 1.00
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
    difference_pct: -36.50
    ci95_low: -57.00
    ci95_high: -16.00
  - learner: esfq
    versus: nfq-augmented
    delay: 3
    difference_pct: -2.50
    ci95_low: -4.00
    ci95_high: -1.00
  - learner: esfq
    versus: nfq-augmented
    delay: 5
    difference_pct: -4.00
    ci95_low: -6.00
    ci95_high: -2.00
  - learner: esfq
    versus: nfq-augmented
    delay: 10
    difference_pct: -1.00
    ci95_low: -2.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 20
    difference_pct: -1.00
    ci95_low: -1.00
    ci95_high: -1.00
  - learner: esfq
    versus: nfq-augmented
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 1
    difference_pct: -35.50
    ci95_low: -58.00
    ci95_high: -13.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 3
    difference_pct: -3.00
    ci95_low: -5.00
    ci95_high: -1.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 5
    difference_pct: -4.50
    ci95_low: -6.00
    ci95_high: -3.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 10
    difference_pct: -0.50
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 20
    difference_pct: -0.50
    ci95_low: -1.00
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
    difference_pct: -36.50
    ci95_low: -58.00
    ci95_high: -15.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 3
    difference_pct: -5.50
    ci95_low: -6.00
    ci95_high: -5.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 5
    difference_pct: -5.50
    ci95_low: -8.00
    ci95_high: -3.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 10
    difference_pct: -0.50
    ci95_low: -1.00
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
    difference_pct: -37.00
    ci95_low: -58.00
    ci95_high: -16.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 3
    difference_pct: -3.50
    ci95_low: -6.00
    ci95_high: -1.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 5
    difference_pct: -4.00
    ci95_low: -6.00
    ci95_high: -2.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 10
    difference_pct: -1.00
    ci95_low: -2.00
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
    difference_pct: -33.50
    ci95_low: -54.00
    ci95_high: -13.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 3
    difference_pct: -1.00
    ci95_low: -2.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 5
    difference_pct: -1.00
    ci95_low: -3.00
    ci95_high: 1.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 10
    difference_pct: -0.50
    ci95_low: -1.00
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
    max_over_seeds: 7.00
    mean_over_seeds: 6.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 5.00
    mean_over_episodes_and_seeds: 4.65
    mean_held_out_best: 6.60
    mean_held_out_last: 2.10
  - learner: esfq
    delay: 3
    seeds: 2
    max_over_seeds: 8.00
    mean_over_seeds: 7.00
    std_over_seeds: 1.41
    mean_final_over_seeds: 2.00
    mean_over_episodes_and_seeds: 3.24
    mean_held_out_best: 3.85
    mean_held_out_last: 1.70
  - learner: esfq
    delay: 5
    seeds: 2
    max_over_seeds: 4.00
    mean_over_seeds: 3.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 3.00
    mean_over_episodes_and_seeds: 2.84
    mean_held_out_best: 1.75
    mean_held_out_last: 2.20
  - learner: esfq
    delay: 10
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.35
    mean_held_out_last: 0.25
  - learner: esfq
    delay: 20
    seeds: 2
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.10
    mean_held_out_last: 0.10
  - learner: esfq
    delay: 27
    seeds: 2
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-action-feedback
    delay: 1
    seeds: 2
    max_over_seeds: 10.00
    mean_over_seeds: 7.50
    std_over_seeds: 3.54
    mean_final_over_seeds: 5.00
    mean_over_episodes_and_seeds: 4.52
    mean_held_out_best: 2.90
    mean_held_out_last: 2.10
  - learner: esfq-action-feedback
    delay: 3
    seeds: 2
    max_over_seeds: 8.00
    mean_over_seeds: 6.50
    std_over_seeds: 2.12
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 3.87
    mean_held_out_best: 3.00
    mean_held_out_last: 2.10
  - learner: esfq-action-feedback
    delay: 5
    seeds: 2
    max_over_seeds: 3.00
    mean_over_seeds: 3.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.00
    mean_over_episodes_and_seeds: 2.84
    mean_held_out_best: 2.20
    mean_held_out_last: 2.20
  - learner: esfq-action-feedback
    delay: 10
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.50
    mean_held_out_last: 0.20
  - learner: esfq-action-feedback
    delay: 20
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.05
    mean_held_out_last: 0.10
  - learner: esfq-action-feedback
    delay: 27
    seeds: 2
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-searched
    delay: 1
    seeds: 2
    max_over_seeds: 8.00
    mean_over_seeds: 6.50
    std_over_seeds: 2.12
    mean_final_over_seeds: 5.00
    mean_over_episodes_and_seeds: 4.69
    mean_held_out_best: 3.15
    mean_held_out_last: 2.10
  - learner: esfq-searched
    delay: 3
    seeds: 2
    max_over_seeds: 4.00
    mean_over_seeds: 4.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.00
    mean_over_episodes_and_seeds: 2.03
    mean_held_out_best: 2.10
    mean_held_out_last: 1.75
  - learner: esfq-searched
    delay: 5
    seeds: 2
    max_over_seeds: 3.00
    mean_over_seeds: 2.00
    std_over_seeds: 1.41
    mean_final_over_seeds: 2.00
    mean_over_episodes_and_seeds: 1.96
    mean_held_out_best: 1.85
    mean_held_out_last: 1.85
  - learner: esfq-searched
    delay: 10
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.02
    mean_held_out_best: 0.65
    mean_held_out_last: 0.25
  - learner: esfq-searched
    delay: 20
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.03
    mean_held_out_best: 0.10
    mean_held_out_last: 0.00
  - learner: esfq-searched
    delay: 27
    seeds: 2
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-washout-1
    delay: 1
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 6.00
    std_over_seeds: 1.41
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 3.61
    mean_held_out_best: 2.40
    mean_held_out_last: 2.10
  - learner: esfq-washout-1
    delay: 3
    seeds: 2
    max_over_seeds: 8.00
    mean_over_seeds: 6.00
    std_over_seeds: 2.83
    mean_final_over_seeds: 1.00
    mean_over_episodes_and_seeds: 0.95
    mean_held_out_best: 3.35
    mean_held_out_last: 2.00
  - learner: esfq-washout-1
    delay: 5
    seeds: 2
    max_over_seeds: 4.00
    mean_over_seeds: 3.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 3.00
    mean_over_episodes_and_seeds: 2.71
    mean_held_out_best: 2.05
    mean_held_out_last: 2.50
  - learner: esfq-washout-1
    delay: 10
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.30
    mean_held_out_last: 0.20
  - learner: esfq-washout-1
    delay: 20
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.15
    mean_held_out_last: 0.10
  - learner: esfq-washout-1
    delay: 27
    seeds: 2
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: nfq-augmented
    delay: 1
    seeds: 2
    max_over_seeds: 63.00
    mean_over_seeds: 43.00
    std_over_seeds: 28.28
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 7.52
    mean_held_out_best: 38.35
    mean_held_out_last: 6.15
  - learner: nfq-augmented
    delay: 3
    seeds: 2
    max_over_seeds: 10.00
    mean_over_seeds: 9.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 2.00
    mean_over_episodes_and_seeds: 3.20
    mean_held_out_best: 4.15
    mean_held_out_last: 1.30
  - learner: nfq-augmented
    delay: 5
    seeds: 2
    max_over_seeds: 9.00
    mean_over_seeds: 7.50
    std_over_seeds: 2.12
    mean_final_over_seeds: 5.00
    mean_over_episodes_and_seeds: 2.24
    mean_held_out_best: 2.30
    mean_held_out_last: 2.55
  - learner: nfq-augmented
    delay: 10
    seeds: 2
    max_over_seeds: 2.00
    mean_over_seeds: 1.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.14
    mean_held_out_best: 0.45
    mean_held_out_last: 0.30
  - learner: nfq-augmented
    delay: 20
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.19
    mean_held_out_best: 0.00
    mean_held_out_last: 0.15
  - learner: nfq-augmented
    delay: 27
    seeds: 2
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.05
  - learner: nfq-delay-line
    delay: 1
    seeds: 2
    max_over_seeds: 10.00
    mean_over_seeds: 9.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 5.00
    mean_over_episodes_and_seeds: 3.73
    mean_held_out_best: 5.45
    mean_held_out_last: 4.80
  - learner: nfq-delay-line
    delay: 3
    seeds: 2
    max_over_seeds: 9.00
    mean_over_seeds: 8.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 2.50
    mean_over_episodes_and_seeds: 2.94
    mean_held_out_best: 3.00
    mean_held_out_last: 1.70
  - learner: nfq-delay-line
    delay: 5
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 6.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 1.50
    mean_over_episodes_and_seeds: 2.25
    mean_held_out_best: 2.70
    mean_held_out_last: 1.00
  - learner: nfq-delay-line
    delay: 10
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.50
    mean_over_episodes_and_seeds: 0.13
    mean_held_out_best: 0.30
    mean_held_out_last: 0.35
  - learner: nfq-delay-line
    delay: 20
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.13
    mean_held_out_best: 0.05
    mean_held_out_last: 0.00
  - learner: nfq-delay-line
    delay: 27
    seeds: 2
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
