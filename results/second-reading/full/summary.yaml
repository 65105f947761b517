# second-reading (full profile): the numbers its figure shows; floats to 2 decimals
target: second-reading
profile: full
upper_bound:
  - delay: 0
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 92.00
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
  - delay: 28
    plant: cartpole
    reachable_pct: 7.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
  - delay: 29
    plant: cartpole
    reachable_pct: 7.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
  - delay: 30
    plant: cartpole
    reachable_pct: 7.00
    oracle_beam_pct: 7.00
    oracle_bang_bang_pct: 7.00
floors:
  - delay: 0
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 4.00
    null_pct: 0.00
    best_floor_pct: 7.00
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
  - delay: 28
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 29
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
  - delay: 30
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 7.00
bootstrap_means:
  - learner: esfq
    delay: 0
    seeds: 10
    mean_max_goal_reach_pct: 74.90
    ci95_low: 22.04
    ci95_high: 90.57
  - learner: esfq
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 12.90
    ci95_low: 11.14
    ci95_high: 14.03
  - learner: esfq
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 9.50
    ci95_low: 8.84
    ci95_high: 10.53
  - learner: esfq
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 8.80
    ci95_low: 8.20
    ci95_high: 9.29
  - learner: esfq
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 7.90
    ci95_low: 7.00
    ci95_high: 8.00
  - learner: esfq
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 7.40
    ci95_low: 7.08
    ci95_high: 7.89
  - learner: esfq
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 7.10
    ci95_low: 7.00
    ci95_high: 8.00
  - learner: esfq
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 0
    seeds: 10
    mean_max_goal_reach_pct: 100.00
    ci95_low: 100.00
    ci95_high: 100.00
  - learner: esfq-action-feedback
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 97.90
    ci95_low: 86.00
    ci95_high: 99.91
  - learner: esfq-action-feedback
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 67.90
    ci95_low: 53.40
    ci95_high: 74.54
  - learner: esfq-action-feedback
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 16.70
    ci95_low: 12.98
    ci95_high: 31.18
  - learner: esfq-action-feedback
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 8.00
    ci95_low: 7.71
    ci95_high: 8.29
  - learner: esfq-action-feedback
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 7.60
    ci95_low: 7.11
    ci95_high: 7.92
  - learner: esfq-action-feedback
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-action-feedback
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 0
    seeds: 10
    mean_max_goal_reach_pct: 100.00
    ci95_low: 100.00
    ci95_high: 100.00
  - learner: esfq-extended
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 25.10
    ci95_low: 20.76
    ci95_high: 30.75
  - learner: esfq-extended
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 10.00
    ci95_low: 9.59
    ci95_high: 10.47
  - learner: esfq-extended
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 9.00
    ci95_low: 8.53
    ci95_high: 9.47
  - learner: esfq-extended
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 8.00
    ci95_low: 7.53
    ci95_high: 8.47
  - learner: esfq-extended
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 0
    seeds: 10
    mean_max_goal_reach_pct: 100.00
    ci95_low: 100.00
    ci95_high: 100.00
  - learner: esfq-extended-action-feedback
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 99.70
    ci95_low: 97.00
    ci95_high: 100.00
  - learner: esfq-extended-action-feedback
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 79.10
    ci95_low: 66.06
    ci95_high: 87.40
  - learner: esfq-extended-action-feedback
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 14.40
    ci95_low: 12.32
    ci95_high: 17.63
  - learner: esfq-extended-action-feedback
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 8.10
    ci95_low: 8.00
    ci95_high: 9.00
  - learner: esfq-extended-action-feedback
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 7.20
    ci95_low: 7.00
    ci95_high: 8.00
  - learner: esfq-extended-action-feedback
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 7.10
    ci95_low: 7.00
    ci95_high: 8.00
  - learner: esfq-extended-action-feedback
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-extended-action-feedback
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 0
    seeds: 10
    mean_max_goal_reach_pct: 42.60
    ci95_low: 16.92
    ci95_high: 80.57
  - learner: esfq-searched
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 11.30
    ci95_low: 8.88
    ci95_high: 14.52
  - learner: esfq-searched
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 7.20
    ci95_low: 7.00
    ci95_high: 8.00
  - learner: esfq-searched
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 9.10
    ci95_low: 8.77
    ci95_high: 10.00
  - learner: esfq-searched
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 7.10
    ci95_low: 7.00
    ci95_high: 8.00
  - learner: esfq-searched
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 7.30
    ci95_low: 7.02
    ci95_high: 8.00
  - learner: esfq-searched
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 7.10
    ci95_low: 7.00
    ci95_high: 8.00
  - learner: esfq-searched
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 0
    seeds: 10
    mean_max_goal_reach_pct: 100.00
    ci95_low: 100.00
    ci95_high: 100.00
  - learner: esfq-washout-1
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 19.60
    ci95_low: 16.67
    ci95_high: 27.33
  - learner: esfq-washout-1
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 10.00
    ci95_low: 9.71
    ci95_high: 10.29
  - learner: esfq-washout-1
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 9.60
    ci95_low: 9.12
    ci95_high: 10.40
  - learner: esfq-washout-1
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 7.50
    ci95_low: 7.12
    ci95_high: 7.88
  - learner: esfq-washout-1
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 7.30
    ci95_low: 7.02
    ci95_high: 8.00
  - learner: esfq-washout-1
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 7.10
    ci95_low: 7.00
    ci95_high: 8.00
  - learner: esfq-washout-1
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 0
    seeds: 10
    mean_max_goal_reach_pct: 100.00
    ci95_low: 100.00
    ci95_high: 100.00
  - learner: nfq-augmented
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 100.00
    ci95_low: 100.00
    ci95_high: 100.00
  - learner: nfq-augmented
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 94.20
    ci95_low: 91.39
    ci95_high: 97.03
  - learner: nfq-augmented
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 61.70
    ci95_low: 44.85
    ci95_high: 66.32
  - learner: nfq-augmented
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 35.50
    ci95_low: 27.54
    ci95_high: 39.55
  - learner: nfq-augmented
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 12.20
    ci95_low: 10.70
    ci95_high: 14.59
  - learner: nfq-augmented
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 7.60
    ci95_low: 7.18
    ci95_high: 8.26
  - learner: nfq-augmented
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-augmented
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 0
    seeds: 10
    mean_max_goal_reach_pct: 100.00
    ci95_low: 100.00
    ci95_high: 100.00
  - learner: nfq-delay-line
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 46.40
    ci95_low: 39.81
    ci95_high: 52.76
  - learner: nfq-delay-line
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 12.40
    ci95_low: 11.72
    ci95_high: 13.31
  - learner: nfq-delay-line
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 10.40
    ci95_low: 9.84
    ci95_high: 11.77
  - learner: nfq-delay-line
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 8.10
    ci95_low: 8.00
    ci95_high: 9.00
  - learner: nfq-delay-line
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 7.60
    ci95_low: 7.11
    ci95_high: 7.92
  - learner: nfq-delay-line
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 7.10
    ci95_low: 7.00
    ci95_high: 8.00
  - learner: nfq-delay-line
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-delay-line
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 0
    seeds: 10
    mean_max_goal_reach_pct: 100.00
    ci95_low: 100.00
    ci95_high: 100.00
  - learner: nfq-memoryless
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 48.90
    ci95_low: 38.89
    ci95_high: 54.86
  - learner: nfq-memoryless
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 11.80
    ci95_low: 10.73
    ci95_high: 13.12
  - learner: nfq-memoryless
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 9.50
    ci95_low: 9.12
    ci95_high: 9.88
  - learner: nfq-memoryless
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 8.10
    ci95_low: 8.00
    ci95_high: 9.00
  - learner: nfq-memoryless
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 7.30
    ci95_low: 7.02
    ci95_high: 8.00
  - learner: nfq-memoryless
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
bootstrap_differences:
  - learner: esfq
    versus: nfq-delay-line
    delay: 0
    difference_pct: -25.10
    ci95_low: -77.96
    ci95_high: -9.43
  - learner: esfq
    versus: nfq-delay-line
    delay: 1
    difference_pct: -33.50
    ci95_low: -39.91
    ci95_high: -26.84
  - learner: esfq
    versus: nfq-delay-line
    delay: 2
    difference_pct: -2.90
    ci95_low: -3.87
    ci95_high: -1.92
  - learner: esfq
    versus: nfq-delay-line
    delay: 3
    difference_pct: -1.60
    ci95_low: -2.52
    ci95_high: -0.88
  - learner: esfq
    versus: nfq-delay-line
    delay: 4
    difference_pct: -0.20
    ci95_low: -2.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 5
    difference_pct: -0.20
    ci95_low: -0.64
    ci95_high: 0.31
  - learner: esfq
    versus: nfq-delay-line
    delay: 6
    difference_pct: 0.00
    ci95_low: -0.28
    ci95_high: 0.28
  - learner: esfq
    versus: nfq-delay-line
    delay: 7
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 8
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 9
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 11
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 12
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 13
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 14
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 15
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 16
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 17
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 18
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 19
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
    delay: 21
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 22
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 23
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 24
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 25
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 26
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 28
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 29
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 30
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 0
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 1
    difference_pct: 51.50
    ci95_low: 44.22
    ci95_high: 58.01
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 2
    difference_pct: 55.50
    ci95_low: 41.32
    ci95_high: 62.15
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 3
    difference_pct: 6.30
    ci95_low: 2.54
    ci95_high: 19.38
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 4
    difference_pct: -0.10
    ci95_low: -2.00
    ci95_high: 0.19
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 5
    difference_pct: 0.00
    ci95_low: -0.48
    ci95_high: 0.48
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 6
    difference_pct: -0.10
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 7
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 8
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 9
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 11
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 12
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 13
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 14
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 15
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 16
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 17
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 18
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 19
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
    delay: 21
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 22
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 23
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 24
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 25
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 26
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 28
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 29
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 30
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 0
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 1
    difference_pct: -21.30
    ci95_low: -28.76
    ci95_high: -13.74
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 2
    difference_pct: -2.40
    ci95_low: -3.31
    ci95_high: -1.60
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 3
    difference_pct: -1.40
    ci95_low: -2.31
    ci95_high: -0.68
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 4
    difference_pct: -0.10
    ci95_low: -0.63
    ci95_high: 0.36
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 5
    difference_pct: -0.60
    ci95_low: -0.92
    ci95_high: -0.11
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 6
    difference_pct: -0.10
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 7
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 8
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 9
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 11
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 12
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 13
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 14
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 15
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 16
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 17
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 18
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 19
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 20
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 21
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 22
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 23
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 24
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 25
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 26
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 28
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 29
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 30
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 0
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 1
    difference_pct: 53.30
    ci95_low: 46.98
    ci95_high: 59.94
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 2
    difference_pct: 66.70
    ci95_low: 53.61
    ci95_high: 75.05
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 3
    difference_pct: 4.00
    ci95_low: 1.84
    ci95_high: 7.25
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 4
    difference_pct: 0.00
    ci95_low: -0.22
    ci95_high: 0.28
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 5
    difference_pct: -0.40
    ci95_low: -0.79
    ci95_high: 0.20
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 6
    difference_pct: 0.00
    ci95_low: -0.22
    ci95_high: 0.22
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 7
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 8
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 9
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 11
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 12
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 13
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 14
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 15
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 16
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 17
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 18
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 19
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 20
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 21
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 22
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 23
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 24
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 25
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 26
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 28
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 29
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 30
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 0
    difference_pct: -57.40
    ci95_low: -83.08
    ci95_high: -19.43
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 1
    difference_pct: -35.10
    ci95_low: -41.61
    ci95_high: -28.14
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 2
    difference_pct: -5.20
    ci95_low: -6.07
    ci95_high: -4.45
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 3
    difference_pct: -1.30
    ci95_low: -2.19
    ci95_high: -0.61
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 4
    difference_pct: -1.00
    ci95_low: -1.22
    ci95_high: -0.72
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 5
    difference_pct: -0.30
    ci95_low: -0.70
    ci95_high: 0.24
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 6
    difference_pct: 0.00
    ci95_low: -0.28
    ci95_high: 0.22
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 7
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 8
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 9
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 11
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 12
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 13
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 14
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 15
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 16
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 17
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 18
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 19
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
    delay: 21
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 22
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 23
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 24
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 25
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 26
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 28
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 29
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 30
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 0
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 1
    difference_pct: -26.80
    ci95_low: -33.52
    ci95_high: -19.07
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 2
    difference_pct: -2.40
    ci95_low: -3.29
    ci95_high: -1.65
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 3
    difference_pct: -0.80
    ci95_low: -1.66
    ci95_high: 0.05
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 4
    difference_pct: -0.60
    ci95_low: -1.15
    ci95_high: -0.24
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 5
    difference_pct: -0.30
    ci95_low: -0.70
    ci95_high: 0.24
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 6
    difference_pct: 0.00
    ci95_low: -0.22
    ci95_high: 0.22
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 7
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 8
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 9
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 11
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 12
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 13
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 14
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 15
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 16
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 17
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 18
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 19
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
    delay: 21
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 22
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 23
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 24
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 25
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 26
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 28
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 29
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 30
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 0
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 1
    difference_pct: 53.60
    ci95_low: 47.25
    ci95_high: 60.19
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 2
    difference_pct: 81.80
    ci95_low: 78.91
    ci95_high: 84.74
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 3
    difference_pct: 51.30
    ci95_low: 35.31
    ci95_high: 55.98
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 4
    difference_pct: 27.40
    ci95_low: 19.40
    ci95_high: 31.45
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 5
    difference_pct: 4.60
    ci95_low: 3.10
    ci95_high: 6.90
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 6
    difference_pct: 0.50
    ci95_low: -0.03
    ci95_high: 1.08
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 7
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 8
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 9
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 11
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 12
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 13
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 14
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 15
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 16
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 17
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 18
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 19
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
    delay: 21
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 22
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 23
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 24
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 25
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 26
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 28
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 29
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 30
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 0
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 1
    difference_pct: 2.50
    ci95_low: -7.82
    ci95_high: 10.74
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 2
    difference_pct: -0.60
    ci95_low: -1.83
    ci95_high: 0.80
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 3
    difference_pct: -0.90
    ci95_low: -1.80
    ci95_high: -0.22
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 4
    difference_pct: 0.00
    ci95_low: -0.28
    ci95_high: 0.22
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 5
    difference_pct: -0.30
    ci95_low: -0.74
    ci95_high: 0.24
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 6
    difference_pct: -0.10
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 7
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 8
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 9
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 11
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 12
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 13
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 14
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 15
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 16
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 17
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 18
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 19
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 20
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 21
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 22
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 23
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 24
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 25
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 26
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 28
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 29
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 30
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 0
    difference_pct: -25.10
    ci95_low: -77.96
    ci95_high: -9.43
  - learner: esfq
    versus: nfq-augmented
    delay: 1
    difference_pct: -87.10
    ci95_low: -88.86
    ci95_high: -85.97
  - learner: esfq
    versus: nfq-augmented
    delay: 2
    difference_pct: -84.70
    ci95_low: -87.59
    ci95_high: -81.85
  - learner: esfq
    versus: nfq-augmented
    delay: 3
    difference_pct: -52.90
    ci95_low: -57.54
    ci95_high: -36.49
  - learner: esfq
    versus: nfq-augmented
    delay: 4
    difference_pct: -27.60
    ci95_low: -31.65
    ci95_high: -19.59
  - learner: esfq
    versus: nfq-augmented
    delay: 5
    difference_pct: -4.80
    ci95_low: -7.07
    ci95_high: -3.28
  - learner: esfq
    versus: nfq-augmented
    delay: 6
    difference_pct: -0.50
    ci95_low: -1.08
    ci95_high: 0.04
  - learner: esfq
    versus: nfq-augmented
    delay: 7
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 8
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 9
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 11
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 12
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 13
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 14
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 15
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 16
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 17
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 18
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 19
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
    delay: 21
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 22
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 23
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 24
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 25
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 26
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 28
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 29
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 30
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 0
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 1
    difference_pct: -2.10
    ci95_low: -14.00
    ci95_high: -0.09
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 2
    difference_pct: -26.30
    ci95_low: -39.22
    ci95_high: -19.21
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 3
    difference_pct: -45.00
    ci95_low: -51.04
    ci95_high: -30.62
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 4
    difference_pct: -27.50
    ci95_low: -31.54
    ci95_high: -19.64
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 5
    difference_pct: -4.60
    ci95_low: -6.94
    ci95_high: -3.09
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 6
    difference_pct: -0.60
    ci95_low: -1.26
    ci95_high: -0.18
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 7
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 8
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 9
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 11
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 12
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 13
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 14
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 15
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 16
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 17
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 18
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 19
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
    delay: 21
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 22
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 23
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 24
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 25
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 26
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 28
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 29
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 30
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 0
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 1
    difference_pct: -74.90
    ci95_low: -79.24
    ci95_high: -69.25
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 2
    difference_pct: -84.20
    ci95_low: -87.05
    ci95_high: -81.40
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 3
    difference_pct: -52.70
    ci95_low: -57.31
    ci95_high: -36.28
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 4
    difference_pct: -27.50
    ci95_low: -31.56
    ci95_high: -19.77
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 5
    difference_pct: -5.20
    ci95_low: -7.59
    ci95_high: -3.70
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 6
    difference_pct: -0.60
    ci95_low: -1.26
    ci95_high: -0.18
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 7
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 8
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 9
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 11
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 12
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 13
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 14
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 15
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 16
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 17
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 18
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 19
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 20
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 21
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 22
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 23
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 24
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 25
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 26
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 28
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 29
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 30
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 0
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 1
    difference_pct: -0.30
    ci95_low: -3.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 2
    difference_pct: -15.10
    ci95_low: -27.55
    ci95_high: -6.65
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 3
    difference_pct: -47.30
    ci95_low: -52.41
    ci95_high: -35.74
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 4
    difference_pct: -27.40
    ci95_low: -31.46
    ci95_high: -19.47
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 5
    difference_pct: -5.00
    ci95_low: -7.31
    ci95_high: -3.48
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 6
    difference_pct: -0.50
    ci95_low: -1.08
    ci95_high: 0.04
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 7
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 8
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 9
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 11
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 12
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 13
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 14
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 15
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 16
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 17
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 18
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 19
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 20
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 21
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 22
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 23
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 24
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 25
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 26
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 28
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 29
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 30
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 0
    difference_pct: -57.40
    ci95_low: -83.08
    ci95_high: -19.43
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 1
    difference_pct: -88.70
    ci95_low: -91.12
    ci95_high: -85.48
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 2
    difference_pct: -87.00
    ci95_low: -89.86
    ci95_high: -84.23
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 3
    difference_pct: -52.60
    ci95_low: -57.21
    ci95_high: -35.94
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 4
    difference_pct: -28.40
    ci95_low: -32.45
    ci95_high: -20.37
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 5
    difference_pct: -4.90
    ci95_low: -7.21
    ci95_high: -3.37
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 6
    difference_pct: -0.50
    ci95_low: -1.08
    ci95_high: 0.04
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 7
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 8
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 9
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 11
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 12
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 13
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 14
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 15
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 16
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 17
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 18
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 19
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
    delay: 21
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 22
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 23
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 24
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 25
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 26
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 28
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 29
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 30
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 0
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 1
    difference_pct: -80.40
    ci95_low: -83.33
    ci95_high: -72.67
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 2
    difference_pct: -84.20
    ci95_low: -87.06
    ci95_high: -81.42
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 3
    difference_pct: -52.10
    ci95_low: -56.73
    ci95_high: -36.25
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 4
    difference_pct: -28.00
    ci95_low: -32.05
    ci95_high: -20.13
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 5
    difference_pct: -4.90
    ci95_low: -7.17
    ci95_high: -3.37
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 6
    difference_pct: -0.50
    ci95_low: -1.08
    ci95_high: 0.03
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 7
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 8
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 9
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 11
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 12
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 13
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 14
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 15
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 16
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 17
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 18
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 19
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
    delay: 21
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 22
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 23
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 24
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 25
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 26
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 28
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 29
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 30
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 0
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 1
    difference_pct: -53.60
    ci95_low: -60.19
    ci95_high: -47.24
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 2
    difference_pct: -81.80
    ci95_low: -84.74
    ci95_high: -78.91
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 3
    difference_pct: -51.30
    ci95_low: -55.98
    ci95_high: -35.28
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 4
    difference_pct: -27.40
    ci95_low: -31.44
    ci95_high: -19.36
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 5
    difference_pct: -4.60
    ci95_low: -6.90
    ci95_high: -3.10
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 6
    difference_pct: -0.50
    ci95_low: -1.08
    ci95_high: 0.03
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 7
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 8
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 9
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 11
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 12
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 13
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 14
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 15
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 16
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 17
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 18
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 19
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
    delay: 21
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 22
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 23
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 24
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 25
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 26
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 28
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 29
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 30
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 0
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 1
    difference_pct: -51.10
    ci95_low: -61.11
    ci95_high: -45.14
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 2
    difference_pct: -82.40
    ci95_low: -85.32
    ci95_high: -79.52
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 3
    difference_pct: -52.20
    ci95_low: -56.82
    ci95_high: -35.67
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 4
    difference_pct: -27.40
    ci95_low: -31.45
    ci95_high: -19.53
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 5
    difference_pct: -4.90
    ci95_low: -7.20
    ci95_high: -3.38
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 6
    difference_pct: -0.60
    ci95_low: -1.26
    ci95_high: -0.18
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 7
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 8
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 9
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 10
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 11
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 12
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 13
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 14
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 15
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 16
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 17
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 18
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 19
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 20
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 21
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 22
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 23
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 24
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 25
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 26
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 27
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 28
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 29
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 30
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
max_goal_reach:
  - learner: esfq
    delay: 0
    seeds: 10
    max_over_seeds: 100.00
    mean_over_seeds: 74.90
    std_over_seeds: 28.09
    mean_final_over_seeds: 18.10
    mean_over_episodes_and_seeds: 19.59
    mean_held_out_best: 71.41
    mean_held_out_last: 17.63
  - learner: esfq
    delay: 1
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 12.90
    std_over_seeds: 1.79
    mean_final_over_seeds: 5.10
    mean_over_episodes_and_seeds: 4.16
    mean_held_out_best: 6.46
    mean_held_out_last: 3.25
  - learner: esfq
    delay: 2
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 9.50
    std_over_seeds: 0.97
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 4.38
    mean_held_out_best: 5.61
    mean_held_out_last: 4.39
  - learner: esfq
    delay: 3
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 8.80
    std_over_seeds: 0.63
    mean_final_over_seeds: 5.10
    mean_over_episodes_and_seeds: 4.39
    mean_held_out_best: 5.81
    mean_held_out_last: 3.79
  - learner: esfq
    delay: 4
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.90
    std_over_seeds: 0.32
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 3.87
    mean_held_out_best: 4.57
    mean_held_out_last: 3.35
  - learner: esfq
    delay: 5
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.40
    std_over_seeds: 0.52
    mean_final_over_seeds: 2.80
    mean_over_episodes_and_seeds: 4.09
    mean_held_out_best: 4.22
    mean_held_out_last: 3.64
  - learner: esfq
    delay: 6
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 2.30
    mean_over_episodes_and_seeds: 4.23
    mean_held_out_best: 4.03
    mean_held_out_last: 4.06
  - learner: esfq
    delay: 7
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.40
    mean_over_episodes_and_seeds: 4.37
    mean_held_out_best: 3.90
    mean_held_out_last: 3.92
  - learner: esfq
    delay: 8
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 4.07
    mean_held_out_best: 3.64
    mean_held_out_last: 3.75
  - learner: esfq
    delay: 9
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.90
    mean_over_episodes_and_seeds: 4.14
    mean_held_out_best: 3.97
    mean_held_out_last: 3.23
  - learner: esfq
    delay: 10
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.70
    mean_over_episodes_and_seeds: 4.10
    mean_held_out_best: 3.73
    mean_held_out_last: 3.69
  - learner: esfq
    delay: 11
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.40
    mean_over_episodes_and_seeds: 4.46
    mean_held_out_best: 4.50
    mean_held_out_last: 3.85
  - learner: esfq
    delay: 12
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.40
    mean_over_episodes_and_seeds: 4.32
    mean_held_out_best: 4.88
    mean_held_out_last: 4.12
  - learner: esfq
    delay: 13
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.80
    mean_over_episodes_and_seeds: 3.97
    mean_held_out_best: 3.77
    mean_held_out_last: 3.91
  - learner: esfq
    delay: 14
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 3.96
    mean_held_out_best: 3.97
    mean_held_out_last: 3.59
  - learner: esfq
    delay: 15
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 4.16
    mean_held_out_best: 4.40
    mean_held_out_last: 3.40
  - learner: esfq
    delay: 16
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.90
    mean_over_episodes_and_seeds: 4.46
    mean_held_out_best: 3.64
    mean_held_out_last: 3.51
  - learner: esfq
    delay: 17
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.10
    mean_over_episodes_and_seeds: 4.07
    mean_held_out_best: 4.27
    mean_held_out_last: 4.19
  - learner: esfq
    delay: 18
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 4.02
    mean_held_out_best: 4.13
    mean_held_out_last: 3.97
  - learner: esfq
    delay: 19
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.80
    mean_over_episodes_and_seeds: 4.28
    mean_held_out_best: 4.10
    mean_held_out_last: 4.13
  - learner: esfq
    delay: 20
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.50
    mean_over_episodes_and_seeds: 4.09
    mean_held_out_best: 3.94
    mean_held_out_last: 3.83
  - learner: esfq
    delay: 21
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.20
    mean_over_episodes_and_seeds: 3.94
    mean_held_out_best: 3.85
    mean_held_out_last: 3.72
  - learner: esfq
    delay: 22
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.70
    mean_over_episodes_and_seeds: 4.23
    mean_held_out_best: 3.71
    mean_held_out_last: 3.67
  - learner: esfq
    delay: 23
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.60
    mean_over_episodes_and_seeds: 4.29
    mean_held_out_best: 3.84
    mean_held_out_last: 3.62
  - learner: esfq
    delay: 24
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.80
    mean_over_episodes_and_seeds: 4.08
    mean_held_out_best: 4.22
    mean_held_out_last: 3.53
  - learner: esfq
    delay: 25
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.30
    mean_over_episodes_and_seeds: 3.85
    mean_held_out_best: 3.67
    mean_held_out_last: 3.53
  - learner: esfq
    delay: 26
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 4.16
    mean_held_out_best: 4.24
    mean_held_out_last: 3.64
  - learner: esfq
    delay: 27
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 4.15
    mean_held_out_best: 4.13
    mean_held_out_last: 3.90
  - learner: esfq
    delay: 28
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.00
    mean_over_episodes_and_seeds: 4.15
    mean_held_out_best: 4.18
    mean_held_out_last: 4.25
  - learner: esfq
    delay: 29
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.10
    mean_over_episodes_and_seeds: 3.93
    mean_held_out_best: 3.73
    mean_held_out_last: 2.91
  - learner: esfq
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.60
    mean_over_episodes_and_seeds: 4.17
    mean_held_out_best: 3.78
    mean_held_out_last: 3.53
  - learner: esfq-action-feedback
    delay: 0
    seeds: 10
    max_over_seeds: 100.00
    mean_over_seeds: 100.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 84.60
    mean_over_episodes_and_seeds: 57.72
    mean_held_out_best: 99.06
    mean_held_out_last: 83.72
  - learner: esfq-action-feedback
    delay: 1
    seeds: 10
    max_over_seeds: 100.00
    mean_over_seeds: 97.90
    std_over_seeds: 4.38
    mean_final_over_seeds: 67.50
    mean_over_episodes_and_seeds: 32.85
    mean_held_out_best: 96.38
    mean_held_out_last: 69.08
  - learner: esfq-action-feedback
    delay: 2
    seeds: 10
    max_over_seeds: 83.00
    mean_over_seeds: 67.90
    std_over_seeds: 12.06
    mean_final_over_seeds: 13.00
    mean_over_episodes_and_seeds: 12.57
    mean_held_out_best: 67.70
    mean_held_out_last: 16.09
  - learner: esfq-action-feedback
    delay: 3
    seeds: 10
    max_over_seeds: 36.00
    mean_over_seeds: 16.70
    std_over_seeds: 7.51
    mean_final_over_seeds: 6.50
    mean_over_episodes_and_seeds: 5.28
    mean_held_out_best: 14.13
    mean_held_out_last: 6.26
  - learner: esfq-action-feedback
    delay: 4
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 8.00
    std_over_seeds: 0.47
    mean_final_over_seeds: 1.50
    mean_over_episodes_and_seeds: 3.49
    mean_held_out_best: 5.89
    mean_held_out_last: 2.89
  - learner: esfq-action-feedback
    delay: 5
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.60
    std_over_seeds: 0.52
    mean_final_over_seeds: 3.70
    mean_over_episodes_and_seeds: 3.83
    mean_held_out_best: 3.86
    mean_held_out_last: 4.03
  - learner: esfq-action-feedback
    delay: 6
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 1.20
    mean_over_episodes_and_seeds: 3.74
    mean_held_out_best: 4.06
    mean_held_out_last: 3.69
  - learner: esfq-action-feedback
    delay: 7
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 3.53
    mean_held_out_best: 4.00
    mean_held_out_last: 4.36
  - learner: esfq-action-feedback
    delay: 8
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.50
    mean_over_episodes_and_seeds: 3.91
    mean_held_out_best: 4.08
    mean_held_out_last: 3.45
  - learner: esfq-action-feedback
    delay: 9
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 3.90
    mean_held_out_best: 4.31
    mean_held_out_last: 3.99
  - learner: esfq-action-feedback
    delay: 10
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.00
    mean_over_episodes_and_seeds: 3.90
    mean_held_out_best: 4.21
    mean_held_out_last: 4.21
  - learner: esfq-action-feedback
    delay: 11
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.20
    mean_over_episodes_and_seeds: 3.89
    mean_held_out_best: 4.31
    mean_held_out_last: 3.55
  - learner: esfq-action-feedback
    delay: 12
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.40
    mean_over_episodes_and_seeds: 3.81
    mean_held_out_best: 3.88
    mean_held_out_last: 3.60
  - learner: esfq-action-feedback
    delay: 13
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.80
    mean_over_episodes_and_seeds: 3.76
    mean_held_out_best: 4.10
    mean_held_out_last: 4.47
  - learner: esfq-action-feedback
    delay: 14
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.10
    mean_over_episodes_and_seeds: 3.79
    mean_held_out_best: 4.66
    mean_held_out_last: 4.21
  - learner: esfq-action-feedback
    delay: 15
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.90
    mean_over_episodes_and_seeds: 4.12
    mean_held_out_best: 4.21
    mean_held_out_last: 3.91
  - learner: esfq-action-feedback
    delay: 16
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.00
    mean_over_episodes_and_seeds: 3.99
    mean_held_out_best: 3.84
    mean_held_out_last: 3.38
  - learner: esfq-action-feedback
    delay: 17
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.10
    mean_over_episodes_and_seeds: 3.78
    mean_held_out_best: 4.42
    mean_held_out_last: 5.29
  - learner: esfq-action-feedback
    delay: 18
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.60
    mean_over_episodes_and_seeds: 4.01
    mean_held_out_best: 3.96
    mean_held_out_last: 3.75
  - learner: esfq-action-feedback
    delay: 19
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.60
    mean_over_episodes_and_seeds: 3.74
    mean_held_out_best: 4.44
    mean_held_out_last: 3.77
  - learner: esfq-action-feedback
    delay: 20
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.30
    mean_over_episodes_and_seeds: 3.78
    mean_held_out_best: 3.82
    mean_held_out_last: 4.46
  - learner: esfq-action-feedback
    delay: 21
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.20
    mean_over_episodes_and_seeds: 3.83
    mean_held_out_best: 4.00
    mean_held_out_last: 4.51
  - learner: esfq-action-feedback
    delay: 22
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 3.57
    mean_held_out_best: 3.70
    mean_held_out_last: 4.02
  - learner: esfq-action-feedback
    delay: 23
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.80
    mean_over_episodes_and_seeds: 4.00
    mean_held_out_best: 4.30
    mean_held_out_last: 3.87
  - learner: esfq-action-feedback
    delay: 24
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.60
    mean_over_episodes_and_seeds: 4.02
    mean_held_out_best: 4.08
    mean_held_out_last: 3.40
  - learner: esfq-action-feedback
    delay: 25
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 3.88
    mean_held_out_best: 3.89
    mean_held_out_last: 3.93
  - learner: esfq-action-feedback
    delay: 26
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.40
    mean_over_episodes_and_seeds: 3.83
    mean_held_out_best: 3.76
    mean_held_out_last: 4.05
  - learner: esfq-action-feedback
    delay: 27
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.00
    mean_over_episodes_and_seeds: 3.85
    mean_held_out_best: 4.33
    mean_held_out_last: 3.50
  - learner: esfq-action-feedback
    delay: 28
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.60
    mean_over_episodes_and_seeds: 4.00
    mean_held_out_best: 4.22
    mean_held_out_last: 2.87
  - learner: esfq-action-feedback
    delay: 29
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 3.91
    mean_held_out_best: 4.10
    mean_held_out_last: 4.75
  - learner: esfq-action-feedback
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.90
    mean_over_episodes_and_seeds: 3.54
    mean_held_out_best: 4.26
    mean_held_out_last: 3.98
  - learner: esfq-extended
    delay: 0
    seeds: 10
    max_over_seeds: 100.00
    mean_over_seeds: 100.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 92.20
    mean_over_episodes_and_seeds: 68.35
    mean_held_out_best: 98.77
    mean_held_out_last: 93.05
  - learner: esfq-extended
    delay: 1
    seeds: 10
    max_over_seeds: 33.00
    mean_over_seeds: 25.10
    std_over_seeds: 6.54
    mean_final_over_seeds: 10.00
    mean_over_episodes_and_seeds: 7.05
    mean_held_out_best: 20.43
    mean_held_out_last: 9.50
  - learner: esfq-extended
    delay: 2
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 10.00
    std_over_seeds: 0.67
    mean_final_over_seeds: 5.00
    mean_over_episodes_and_seeds: 3.85
    mean_held_out_best: 5.70
    mean_held_out_last: 4.95
  - learner: esfq-extended
    delay: 3
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 9.00
    std_over_seeds: 0.67
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.94
    mean_held_out_best: 6.19
    mean_held_out_last: 3.97
  - learner: esfq-extended
    delay: 4
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 8.00
    std_over_seeds: 0.67
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.62
    mean_held_out_best: 5.16
    mean_held_out_last: 3.89
  - learner: esfq-extended
    delay: 5
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.70
    mean_over_episodes_and_seeds: 3.84
    mean_held_out_best: 4.37
    mean_held_out_last: 4.28
  - learner: esfq-extended
    delay: 6
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 3.65
    mean_held_out_best: 4.61
    mean_held_out_last: 3.98
  - learner: esfq-extended
    delay: 7
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.10
    mean_over_episodes_and_seeds: 3.89
    mean_held_out_best: 4.14
    mean_held_out_last: 3.47
  - learner: esfq-extended
    delay: 8
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 1.90
    mean_over_episodes_and_seeds: 4.20
    mean_held_out_best: 4.36
    mean_held_out_last: 3.75
  - learner: esfq-extended
    delay: 9
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.80
    mean_over_episodes_and_seeds: 3.91
    mean_held_out_best: 3.66
    mean_held_out_last: 3.81
  - learner: esfq-extended
    delay: 10
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.82
    mean_held_out_best: 4.17
    mean_held_out_last: 3.57
  - learner: esfq-extended
    delay: 11
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.00
    mean_over_episodes_and_seeds: 4.14
    mean_held_out_best: 3.93
    mean_held_out_last: 3.68
  - learner: esfq-extended
    delay: 12
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 4.08
    mean_held_out_best: 4.66
    mean_held_out_last: 4.26
  - learner: esfq-extended
    delay: 13
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.90
    mean_over_episodes_and_seeds: 4.01
    mean_held_out_best: 4.10
    mean_held_out_last: 4.43
  - learner: esfq-extended
    delay: 14
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.90
    mean_over_episodes_and_seeds: 3.94
    mean_held_out_best: 4.31
    mean_held_out_last: 3.74
  - learner: esfq-extended
    delay: 15
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.40
    mean_over_episodes_and_seeds: 4.16
    mean_held_out_best: 4.37
    mean_held_out_last: 4.09
  - learner: esfq-extended
    delay: 16
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 4.17
    mean_held_out_best: 3.96
    mean_held_out_last: 3.93
  - learner: esfq-extended
    delay: 17
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.70
    mean_over_episodes_and_seeds: 4.14
    mean_held_out_best: 3.97
    mean_held_out_last: 3.44
  - learner: esfq-extended
    delay: 18
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 3.89
    mean_held_out_best: 4.04
    mean_held_out_last: 4.62
  - learner: esfq-extended
    delay: 19
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 3.82
    mean_held_out_best: 4.50
    mean_held_out_last: 3.83
  - learner: esfq-extended
    delay: 20
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.20
    mean_over_episodes_and_seeds: 4.14
    mean_held_out_best: 3.92
    mean_held_out_last: 3.81
  - learner: esfq-extended
    delay: 21
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.40
    mean_over_episodes_and_seeds: 3.71
    mean_held_out_best: 4.56
    mean_held_out_last: 3.30
  - learner: esfq-extended
    delay: 22
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.10
    mean_over_episodes_and_seeds: 3.80
    mean_held_out_best: 3.84
    mean_held_out_last: 4.87
  - learner: esfq-extended
    delay: 23
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.30
    mean_over_episodes_and_seeds: 3.87
    mean_held_out_best: 4.24
    mean_held_out_last: 4.35
  - learner: esfq-extended
    delay: 24
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.40
    mean_over_episodes_and_seeds: 4.13
    mean_held_out_best: 4.55
    mean_held_out_last: 3.87
  - learner: esfq-extended
    delay: 25
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.90
    mean_over_episodes_and_seeds: 4.00
    mean_held_out_best: 4.51
    mean_held_out_last: 4.00
  - learner: esfq-extended
    delay: 26
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.40
    mean_over_episodes_and_seeds: 3.77
    mean_held_out_best: 5.33
    mean_held_out_last: 3.98
  - learner: esfq-extended
    delay: 27
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.20
    mean_over_episodes_and_seeds: 4.05
    mean_held_out_best: 3.82
    mean_held_out_last: 4.44
  - learner: esfq-extended
    delay: 28
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.40
    mean_over_episodes_and_seeds: 4.13
    mean_held_out_best: 3.98
    mean_held_out_last: 4.51
  - learner: esfq-extended
    delay: 29
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.90
    mean_over_episodes_and_seeds: 4.08
    mean_held_out_best: 4.21
    mean_held_out_last: 3.71
  - learner: esfq-extended
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.92
    mean_held_out_best: 4.80
    mean_held_out_last: 3.31
  - learner: esfq-extended-action-feedback
    delay: 0
    seeds: 10
    max_over_seeds: 100.00
    mean_over_seeds: 100.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 90.00
    mean_over_episodes_and_seeds: 54.41
    mean_held_out_best: 98.26
    mean_held_out_last: 88.57
  - learner: esfq-extended-action-feedback
    delay: 1
    seeds: 10
    max_over_seeds: 100.00
    mean_over_seeds: 99.70
    std_over_seeds: 0.95
    mean_final_over_seeds: 65.80
    mean_over_episodes_and_seeds: 38.70
    mean_held_out_best: 98.98
    mean_held_out_last: 64.53
  - learner: esfq-extended-action-feedback
    delay: 2
    seeds: 10
    max_over_seeds: 96.00
    mean_over_seeds: 79.10
    std_over_seeds: 13.92
    mean_final_over_seeds: 33.80
    mean_over_episodes_and_seeds: 15.51
    mean_held_out_best: 76.50
    mean_held_out_last: 33.15
  - learner: esfq-extended-action-feedback
    delay: 3
    seeds: 10
    max_over_seeds: 20.00
    mean_over_seeds: 14.40
    std_over_seeds: 3.41
    mean_final_over_seeds: 7.40
    mean_over_episodes_and_seeds: 5.04
    mean_held_out_best: 11.36
    mean_held_out_last: 6.00
  - learner: esfq-extended-action-feedback
    delay: 4
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 8.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 2.60
    mean_over_episodes_and_seeds: 3.66
    mean_held_out_best: 5.38
    mean_held_out_last: 3.24
  - learner: esfq-extended-action-feedback
    delay: 5
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.20
    std_over_seeds: 0.42
    mean_final_over_seeds: 3.90
    mean_over_episodes_and_seeds: 3.46
    mean_held_out_best: 4.72
    mean_held_out_last: 3.69
  - learner: esfq-extended-action-feedback
    delay: 6
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 5.10
    mean_over_episodes_and_seeds: 3.85
    mean_held_out_best: 4.62
    mean_held_out_last: 4.36
  - learner: esfq-extended-action-feedback
    delay: 7
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.30
    mean_over_episodes_and_seeds: 3.71
    mean_held_out_best: 4.36
    mean_held_out_last: 4.61
  - learner: esfq-extended-action-feedback
    delay: 8
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.90
    mean_over_episodes_and_seeds: 3.87
    mean_held_out_best: 4.88
    mean_held_out_last: 4.10
  - learner: esfq-extended-action-feedback
    delay: 9
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.80
    mean_over_episodes_and_seeds: 3.81
    mean_held_out_best: 4.09
    mean_held_out_last: 3.43
  - learner: esfq-extended-action-feedback
    delay: 10
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.60
    mean_over_episodes_and_seeds: 3.79
    mean_held_out_best: 4.06
    mean_held_out_last: 4.00
  - learner: esfq-extended-action-feedback
    delay: 11
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.60
    mean_over_episodes_and_seeds: 3.74
    mean_held_out_best: 4.25
    mean_held_out_last: 3.82
  - learner: esfq-extended-action-feedback
    delay: 12
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.78
    mean_held_out_best: 3.70
    mean_held_out_last: 4.29
  - learner: esfq-extended-action-feedback
    delay: 13
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.30
    mean_over_episodes_and_seeds: 3.96
    mean_held_out_best: 4.18
    mean_held_out_last: 4.48
  - learner: esfq-extended-action-feedback
    delay: 14
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 3.89
    mean_held_out_best: 4.66
    mean_held_out_last: 4.19
  - learner: esfq-extended-action-feedback
    delay: 15
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 1.90
    mean_over_episodes_and_seeds: 3.74
    mean_held_out_best: 4.70
    mean_held_out_last: 2.76
  - learner: esfq-extended-action-feedback
    delay: 16
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.60
    mean_over_episodes_and_seeds: 3.83
    mean_held_out_best: 3.95
    mean_held_out_last: 4.90
  - learner: esfq-extended-action-feedback
    delay: 17
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.80
    mean_over_episodes_and_seeds: 3.79
    mean_held_out_best: 4.76
    mean_held_out_last: 4.26
  - learner: esfq-extended-action-feedback
    delay: 18
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 4.11
    mean_held_out_best: 4.81
    mean_held_out_last: 3.58
  - learner: esfq-extended-action-feedback
    delay: 19
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.70
    mean_over_episodes_and_seeds: 3.97
    mean_held_out_best: 4.09
    mean_held_out_last: 3.71
  - learner: esfq-extended-action-feedback
    delay: 20
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.80
    mean_over_episodes_and_seeds: 3.84
    mean_held_out_best: 4.17
    mean_held_out_last: 4.74
  - learner: esfq-extended-action-feedback
    delay: 21
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.70
    mean_over_episodes_and_seeds: 3.85
    mean_held_out_best: 4.97
    mean_held_out_last: 3.71
  - learner: esfq-extended-action-feedback
    delay: 22
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 3.77
    mean_held_out_best: 4.46
    mean_held_out_last: 4.54
  - learner: esfq-extended-action-feedback
    delay: 23
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.40
    mean_over_episodes_and_seeds: 3.98
    mean_held_out_best: 4.48
    mean_held_out_last: 3.25
  - learner: esfq-extended-action-feedback
    delay: 24
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.20
    mean_over_episodes_and_seeds: 4.03
    mean_held_out_best: 4.16
    mean_held_out_last: 5.03
  - learner: esfq-extended-action-feedback
    delay: 25
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 3.76
    mean_held_out_best: 4.29
    mean_held_out_last: 3.68
  - learner: esfq-extended-action-feedback
    delay: 26
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.40
    mean_over_episodes_and_seeds: 3.83
    mean_held_out_best: 4.46
    mean_held_out_last: 3.36
  - learner: esfq-extended-action-feedback
    delay: 27
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.10
    mean_over_episodes_and_seeds: 3.94
    mean_held_out_best: 4.50
    mean_held_out_last: 3.99
  - learner: esfq-extended-action-feedback
    delay: 28
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.30
    mean_over_episodes_and_seeds: 3.93
    mean_held_out_best: 4.23
    mean_held_out_last: 4.54
  - learner: esfq-extended-action-feedback
    delay: 29
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.80
    mean_over_episodes_and_seeds: 3.66
    mean_held_out_best: 4.97
    mean_held_out_last: 4.72
  - learner: esfq-extended-action-feedback
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.30
    mean_over_episodes_and_seeds: 3.79
    mean_held_out_best: 3.98
    mean_held_out_last: 3.23
  - learner: esfq-searched
    delay: 0
    seeds: 10
    max_over_seeds: 100.00
    mean_over_seeds: 42.60
    std_over_seeds: 40.05
    mean_final_over_seeds: 25.80
    mean_over_episodes_and_seeds: 14.19
    mean_held_out_best: 38.99
    mean_held_out_last: 22.71
  - learner: esfq-searched
    delay: 1
    seeds: 10
    max_over_seeds: 17.00
    mean_over_seeds: 11.30
    std_over_seeds: 3.68
    mean_final_over_seeds: 5.00
    mean_over_episodes_and_seeds: 5.70
    mean_held_out_best: 7.63
    mean_held_out_last: 4.16
  - learner: esfq-searched
    delay: 2
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.20
    std_over_seeds: 0.42
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 6.99
    mean_held_out_best: 3.69
    mean_held_out_last: 3.70
  - learner: esfq-searched
    delay: 3
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 9.10
    std_over_seeds: 0.57
    mean_final_over_seeds: 6.80
    mean_over_episodes_and_seeds: 6.59
    mean_held_out_best: 4.22
    mean_held_out_last: 3.60
  - learner: esfq-searched
    delay: 4
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 6.30
    mean_over_episodes_and_seeds: 6.26
    mean_held_out_best: 3.70
    mean_held_out_last: 3.72
  - learner: esfq-searched
    delay: 5
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.30
    std_over_seeds: 0.48
    mean_final_over_seeds: 5.60
    mean_over_episodes_and_seeds: 6.25
    mean_held_out_best: 3.69
    mean_held_out_last: 3.73
  - learner: esfq-searched
    delay: 6
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 3.70
    mean_over_episodes_and_seeds: 3.72
    mean_held_out_best: 4.64
    mean_held_out_last: 3.42
  - learner: esfq-searched
    delay: 7
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.70
    mean_over_episodes_and_seeds: 3.49
    mean_held_out_best: 4.55
    mean_held_out_last: 3.97
  - learner: esfq-searched
    delay: 8
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.90
    mean_over_episodes_and_seeds: 5.49
    mean_held_out_best: 3.70
    mean_held_out_last: 3.76
  - learner: esfq-searched
    delay: 9
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 6.97
    mean_held_out_best: 3.70
    mean_held_out_last: 3.70
  - learner: esfq-searched
    delay: 10
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.60
    mean_over_episodes_and_seeds: 3.70
    mean_held_out_best: 4.44
    mean_held_out_last: 4.40
  - learner: esfq-searched
    delay: 11
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.80
    mean_over_episodes_and_seeds: 3.80
    mean_held_out_best: 3.70
    mean_held_out_last: 3.82
  - learner: esfq-searched
    delay: 12
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 6.45
    mean_held_out_best: 3.70
    mean_held_out_last: 3.70
  - learner: esfq-searched
    delay: 13
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.20
    mean_over_episodes_and_seeds: 3.72
    mean_held_out_best: 4.61
    mean_held_out_last: 3.79
  - learner: esfq-searched
    delay: 14
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.60
    mean_over_episodes_and_seeds: 3.52
    mean_held_out_best: 5.56
    mean_held_out_last: 4.74
  - learner: esfq-searched
    delay: 15
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 3.45
    mean_held_out_best: 4.24
    mean_held_out_last: 3.82
  - learner: esfq-searched
    delay: 16
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 4.48
    mean_held_out_best: 3.97
    mean_held_out_last: 3.87
  - learner: esfq-searched
    delay: 17
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.10
    mean_over_episodes_and_seeds: 3.55
    mean_held_out_best: 5.52
    mean_held_out_last: 3.94
  - learner: esfq-searched
    delay: 18
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 1.70
    mean_over_episodes_and_seeds: 3.68
    mean_held_out_best: 4.78
    mean_held_out_last: 3.39
  - learner: esfq-searched
    delay: 19
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 4.02
    mean_held_out_best: 4.00
    mean_held_out_last: 3.91
  - learner: esfq-searched
    delay: 20
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.80
    mean_over_episodes_and_seeds: 5.97
    mean_held_out_best: 4.64
    mean_held_out_last: 4.45
  - learner: esfq-searched
    delay: 21
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.00
    mean_over_episodes_and_seeds: 3.38
    mean_held_out_best: 3.81
    mean_held_out_last: 4.31
  - learner: esfq-searched
    delay: 22
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.20
    mean_over_episodes_and_seeds: 3.49
    mean_held_out_best: 4.95
    mean_held_out_last: 3.25
  - learner: esfq-searched
    delay: 23
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 3.73
    mean_held_out_best: 4.66
    mean_held_out_last: 3.84
  - learner: esfq-searched
    delay: 24
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 4.04
    mean_held_out_best: 3.88
    mean_held_out_last: 4.18
  - learner: esfq-searched
    delay: 25
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.40
    mean_over_episodes_and_seeds: 3.60
    mean_held_out_best: 5.69
    mean_held_out_last: 3.41
  - learner: esfq-searched
    delay: 26
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.80
    mean_over_episodes_and_seeds: 3.96
    mean_held_out_best: 4.35
    mean_held_out_last: 3.69
  - learner: esfq-searched
    delay: 27
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 1.80
    mean_over_episodes_and_seeds: 3.40
    mean_held_out_best: 5.17
    mean_held_out_last: 2.95
  - learner: esfq-searched
    delay: 28
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.60
    mean_over_episodes_and_seeds: 3.66
    mean_held_out_best: 4.61
    mean_held_out_last: 4.34
  - learner: esfq-searched
    delay: 29
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.80
    mean_over_episodes_and_seeds: 3.89
    mean_held_out_best: 5.24
    mean_held_out_last: 3.53
  - learner: esfq-searched
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 3.55
    mean_held_out_best: 5.64
    mean_held_out_last: 4.61
  - learner: esfq-washout-1
    delay: 0
    seeds: 10
    max_over_seeds: 100.00
    mean_over_seeds: 100.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 91.30
    mean_over_episodes_and_seeds: 62.14
    mean_held_out_best: 99.01
    mean_held_out_last: 90.20
  - learner: esfq-washout-1
    delay: 1
    seeds: 10
    max_over_seeds: 34.00
    mean_over_seeds: 19.60
    std_over_seeds: 5.82
    mean_final_over_seeds: 8.60
    mean_over_episodes_and_seeds: 5.46
    mean_held_out_best: 13.15
    mean_held_out_last: 8.49
  - learner: esfq-washout-1
    delay: 2
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 10.00
    std_over_seeds: 0.47
    mean_final_over_seeds: 5.60
    mean_over_episodes_and_seeds: 3.59
    mean_held_out_best: 6.47
    mean_held_out_last: 3.78
  - learner: esfq-washout-1
    delay: 3
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 9.60
    std_over_seeds: 0.84
    mean_final_over_seeds: 3.20
    mean_over_episodes_and_seeds: 3.62
    mean_held_out_best: 7.44
    mean_held_out_last: 3.82
  - learner: esfq-washout-1
    delay: 4
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.50
    std_over_seeds: 0.53
    mean_final_over_seeds: 6.50
    mean_over_episodes_and_seeds: 3.88
    mean_held_out_best: 4.53
    mean_held_out_last: 4.20
  - learner: esfq-washout-1
    delay: 5
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.30
    std_over_seeds: 0.48
    mean_final_over_seeds: 3.10
    mean_over_episodes_and_seeds: 4.01
    mean_held_out_best: 4.23
    mean_held_out_last: 4.42
  - learner: esfq-washout-1
    delay: 6
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 2.30
    mean_over_episodes_and_seeds: 3.86
    mean_held_out_best: 4.15
    mean_held_out_last: 3.85
  - learner: esfq-washout-1
    delay: 7
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.60
    mean_over_episodes_and_seeds: 4.13
    mean_held_out_best: 4.44
    mean_held_out_last: 3.26
  - learner: esfq-washout-1
    delay: 8
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.70
    mean_over_episodes_and_seeds: 4.19
    mean_held_out_best: 3.98
    mean_held_out_last: 3.87
  - learner: esfq-washout-1
    delay: 9
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.20
    mean_over_episodes_and_seeds: 3.99
    mean_held_out_best: 3.70
    mean_held_out_last: 3.65
  - learner: esfq-washout-1
    delay: 10
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.90
    mean_over_episodes_and_seeds: 3.88
    mean_held_out_best: 4.41
    mean_held_out_last: 3.35
  - learner: esfq-washout-1
    delay: 11
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.30
    mean_over_episodes_and_seeds: 3.77
    mean_held_out_best: 3.70
    mean_held_out_last: 4.00
  - learner: esfq-washout-1
    delay: 12
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.20
    mean_over_episodes_and_seeds: 3.74
    mean_held_out_best: 3.75
    mean_held_out_last: 4.57
  - learner: esfq-washout-1
    delay: 13
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.40
    mean_over_episodes_and_seeds: 3.75
    mean_held_out_best: 3.92
    mean_held_out_last: 2.98
  - learner: esfq-washout-1
    delay: 14
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.60
    mean_over_episodes_and_seeds: 3.94
    mean_held_out_best: 4.43
    mean_held_out_last: 3.68
  - learner: esfq-washout-1
    delay: 15
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.60
    mean_over_episodes_and_seeds: 4.19
    mean_held_out_best: 4.30
    mean_held_out_last: 3.44
  - learner: esfq-washout-1
    delay: 16
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.70
    mean_over_episodes_and_seeds: 4.23
    mean_held_out_best: 3.90
    mean_held_out_last: 4.47
  - learner: esfq-washout-1
    delay: 17
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.60
    mean_over_episodes_and_seeds: 4.02
    mean_held_out_best: 3.98
    mean_held_out_last: 4.00
  - learner: esfq-washout-1
    delay: 18
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.90
    mean_over_episodes_and_seeds: 4.03
    mean_held_out_best: 3.70
    mean_held_out_last: 4.18
  - learner: esfq-washout-1
    delay: 19
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.90
    mean_over_episodes_and_seeds: 3.94
    mean_held_out_best: 4.19
    mean_held_out_last: 4.48
  - learner: esfq-washout-1
    delay: 20
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.10
    mean_over_episodes_and_seeds: 4.12
    mean_held_out_best: 4.31
    mean_held_out_last: 4.14
  - learner: esfq-washout-1
    delay: 21
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.92
    mean_held_out_best: 3.70
    mean_held_out_last: 3.76
  - learner: esfq-washout-1
    delay: 22
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.60
    mean_over_episodes_and_seeds: 3.90
    mean_held_out_best: 4.02
    mean_held_out_last: 4.03
  - learner: esfq-washout-1
    delay: 23
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.10
    mean_over_episodes_and_seeds: 3.84
    mean_held_out_best: 3.84
    mean_held_out_last: 3.46
  - learner: esfq-washout-1
    delay: 24
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.40
    mean_over_episodes_and_seeds: 4.07
    mean_held_out_best: 4.13
    mean_held_out_last: 3.75
  - learner: esfq-washout-1
    delay: 25
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.70
    mean_over_episodes_and_seeds: 4.04
    mean_held_out_best: 4.08
    mean_held_out_last: 2.96
  - learner: esfq-washout-1
    delay: 26
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.90
    mean_over_episodes_and_seeds: 4.03
    mean_held_out_best: 3.75
    mean_held_out_last: 4.56
  - learner: esfq-washout-1
    delay: 27
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.60
    mean_over_episodes_and_seeds: 3.92
    mean_held_out_best: 4.25
    mean_held_out_last: 3.97
  - learner: esfq-washout-1
    delay: 28
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.80
    mean_over_episodes_and_seeds: 4.11
    mean_held_out_best: 3.70
    mean_held_out_last: 4.12
  - learner: esfq-washout-1
    delay: 29
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.80
    mean_over_episodes_and_seeds: 4.14
    mean_held_out_best: 4.17
    mean_held_out_last: 3.75
  - learner: esfq-washout-1
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 3.96
    mean_held_out_best: 3.77
    mean_held_out_last: 4.51
  - learner: nfq-augmented
    delay: 0
    seeds: 10
    max_over_seeds: 100.00
    mean_over_seeds: 100.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 88.30
    mean_over_episodes_and_seeds: 74.34
    mean_held_out_best: 99.19
    mean_held_out_last: 88.94
  - learner: nfq-augmented
    delay: 1
    seeds: 10
    max_over_seeds: 100.00
    mean_over_seeds: 100.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 72.20
    mean_over_episodes_and_seeds: 52.59
    mean_held_out_best: 98.99
    mean_held_out_last: 72.76
  - learner: nfq-augmented
    delay: 2
    seeds: 10
    max_over_seeds: 100.00
    mean_over_seeds: 94.20
    std_over_seeds: 3.82
    mean_final_over_seeds: 42.20
    mean_over_episodes_and_seeds: 27.49
    mean_held_out_best: 91.20
    mean_held_out_last: 42.68
  - learner: nfq-augmented
    delay: 3
    seeds: 10
    max_over_seeds: 69.00
    mean_over_seeds: 61.70
    std_over_seeds: 8.74
    mean_final_over_seeds: 21.40
    mean_over_episodes_and_seeds: 15.51
    mean_held_out_best: 63.42
    mean_held_out_last: 21.31
  - learner: nfq-augmented
    delay: 4
    seeds: 10
    max_over_seeds: 45.00
    mean_over_seeds: 35.50
    std_over_seeds: 6.70
    mean_final_over_seeds: 15.40
    mean_over_episodes_and_seeds: 9.07
    mean_held_out_best: 34.07
    mean_held_out_last: 17.38
  - learner: nfq-augmented
    delay: 5
    seeds: 10
    max_over_seeds: 17.00
    mean_over_seeds: 12.20
    std_over_seeds: 2.49
    mean_final_over_seeds: 7.80
    mean_over_episodes_and_seeds: 6.41
    mean_held_out_best: 12.32
    mean_held_out_last: 8.37
  - learner: nfq-augmented
    delay: 6
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 7.60
    std_over_seeds: 0.70
    mean_final_over_seeds: 6.80
    mean_over_episodes_and_seeds: 5.89
    mean_held_out_best: 6.50
    mean_held_out_last: 6.94
  - learner: nfq-augmented
    delay: 7
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.20
    mean_over_episodes_and_seeds: 5.69
    mean_held_out_best: 5.14
    mean_held_out_last: 6.89
  - learner: nfq-augmented
    delay: 8
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.70
    mean_over_episodes_and_seeds: 6.02
    mean_held_out_best: 4.72
    mean_held_out_last: 7.23
  - learner: nfq-augmented
    delay: 9
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.80
    mean_over_episodes_and_seeds: 6.07
    mean_held_out_best: 5.59
    mean_held_out_last: 6.85
  - learner: nfq-augmented
    delay: 10
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.20
    mean_over_episodes_and_seeds: 6.11
    mean_held_out_best: 5.76
    mean_held_out_last: 6.84
  - learner: nfq-augmented
    delay: 11
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.70
    mean_over_episodes_and_seeds: 5.98
    mean_held_out_best: 4.77
    mean_held_out_last: 6.97
  - learner: nfq-augmented
    delay: 12
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 6.03
    mean_held_out_best: 5.29
    mean_held_out_last: 7.24
  - learner: nfq-augmented
    delay: 13
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.90
    mean_over_episodes_and_seeds: 6.03
    mean_held_out_best: 4.97
    mean_held_out_last: 7.22
  - learner: nfq-augmented
    delay: 14
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.30
    mean_over_episodes_and_seeds: 5.98
    mean_held_out_best: 4.67
    mean_held_out_last: 6.95
  - learner: nfq-augmented
    delay: 15
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.70
    mean_over_episodes_and_seeds: 6.01
    mean_held_out_best: 4.91
    mean_held_out_last: 6.67
  - learner: nfq-augmented
    delay: 16
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.30
    mean_over_episodes_and_seeds: 5.73
    mean_held_out_best: 5.58
    mean_held_out_last: 6.80
  - learner: nfq-augmented
    delay: 17
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 6.03
    mean_held_out_best: 5.52
    mean_held_out_last: 6.93
  - learner: nfq-augmented
    delay: 18
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.20
    mean_over_episodes_and_seeds: 5.97
    mean_held_out_best: 4.98
    mean_held_out_last: 6.74
  - learner: nfq-augmented
    delay: 19
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.70
    mean_over_episodes_and_seeds: 5.96
    mean_held_out_best: 5.32
    mean_held_out_last: 6.84
  - learner: nfq-augmented
    delay: 20
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.80
    mean_over_episodes_and_seeds: 5.89
    mean_held_out_best: 4.67
    mean_held_out_last: 7.35
  - learner: nfq-augmented
    delay: 21
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.40
    mean_over_episodes_and_seeds: 5.60
    mean_held_out_best: 6.13
    mean_held_out_last: 6.74
  - learner: nfq-augmented
    delay: 22
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.90
    mean_over_episodes_and_seeds: 6.16
    mean_held_out_best: 6.13
    mean_held_out_last: 6.80
  - learner: nfq-augmented
    delay: 23
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.80
    mean_over_episodes_and_seeds: 6.31
    mean_held_out_best: 5.06
    mean_held_out_last: 6.74
  - learner: nfq-augmented
    delay: 24
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.60
    mean_over_episodes_and_seeds: 6.02
    mean_held_out_best: 4.56
    mean_held_out_last: 7.16
  - learner: nfq-augmented
    delay: 25
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 6.19
    mean_held_out_best: 4.79
    mean_held_out_last: 6.90
  - learner: nfq-augmented
    delay: 26
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.60
    mean_over_episodes_and_seeds: 6.09
    mean_held_out_best: 5.38
    mean_held_out_last: 7.23
  - learner: nfq-augmented
    delay: 27
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.10
    mean_over_episodes_and_seeds: 5.66
    mean_held_out_best: 5.74
    mean_held_out_last: 6.92
  - learner: nfq-augmented
    delay: 28
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.40
    mean_over_episodes_and_seeds: 5.73
    mean_held_out_best: 4.61
    mean_held_out_last: 6.92
  - learner: nfq-augmented
    delay: 29
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.70
    mean_over_episodes_and_seeds: 5.88
    mean_held_out_best: 5.47
    mean_held_out_last: 7.18
  - learner: nfq-augmented
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.20
    mean_over_episodes_and_seeds: 5.78
    mean_held_out_best: 4.88
    mean_held_out_last: 7.02
  - learner: nfq-delay-line
    delay: 0
    seeds: 10
    max_over_seeds: 100.00
    mean_over_seeds: 100.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 94.10
    mean_over_episodes_and_seeds: 73.95
    mean_held_out_best: 99.04
    mean_held_out_last: 94.57
  - learner: nfq-delay-line
    delay: 1
    seeds: 10
    max_over_seeds: 61.00
    mean_over_seeds: 46.40
    std_over_seeds: 8.80
    mean_final_over_seeds: 22.50
    mean_over_episodes_and_seeds: 15.26
    mean_held_out_best: 42.55
    mean_held_out_last: 20.83
  - learner: nfq-delay-line
    delay: 2
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 12.40
    std_over_seeds: 1.07
    mean_final_over_seeds: 7.30
    mean_over_episodes_and_seeds: 6.58
    mean_held_out_best: 9.27
    mean_held_out_last: 7.98
  - learner: nfq-delay-line
    delay: 3
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 10.40
    std_over_seeds: 0.97
    mean_final_over_seeds: 7.20
    mean_over_episodes_and_seeds: 6.43
    mean_held_out_best: 7.85
    mean_held_out_last: 7.11
  - learner: nfq-delay-line
    delay: 4
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 8.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 6.20
    mean_over_episodes_and_seeds: 5.92
    mean_held_out_best: 7.01
    mean_held_out_last: 7.17
  - learner: nfq-delay-line
    delay: 5
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.60
    std_over_seeds: 0.52
    mean_final_over_seeds: 6.20
    mean_over_episodes_and_seeds: 5.75
    mean_held_out_best: 6.11
    mean_held_out_last: 6.64
  - learner: nfq-delay-line
    delay: 6
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 6.20
    mean_over_episodes_and_seeds: 5.56
    mean_held_out_best: 5.94
    mean_held_out_last: 6.63
  - learner: nfq-delay-line
    delay: 7
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.80
    mean_over_episodes_and_seeds: 5.70
    mean_held_out_best: 5.14
    mean_held_out_last: 6.84
  - learner: nfq-delay-line
    delay: 8
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.70
    mean_over_episodes_and_seeds: 5.46
    mean_held_out_best: 5.09
    mean_held_out_last: 6.44
  - learner: nfq-delay-line
    delay: 9
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.50
    mean_over_episodes_and_seeds: 5.33
    mean_held_out_best: 5.40
    mean_held_out_last: 7.32
  - learner: nfq-delay-line
    delay: 10
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.30
    mean_over_episodes_and_seeds: 5.23
    mean_held_out_best: 4.88
    mean_held_out_last: 6.58
  - learner: nfq-delay-line
    delay: 11
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.40
    mean_over_episodes_and_seeds: 5.37
    mean_held_out_best: 4.46
    mean_held_out_last: 6.74
  - learner: nfq-delay-line
    delay: 12
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.80
    mean_over_episodes_and_seeds: 5.23
    mean_held_out_best: 5.53
    mean_held_out_last: 6.30
  - learner: nfq-delay-line
    delay: 13
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.00
    mean_over_episodes_and_seeds: 5.48
    mean_held_out_best: 5.04
    mean_held_out_last: 6.86
  - learner: nfq-delay-line
    delay: 14
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.30
    mean_over_episodes_and_seeds: 5.36
    mean_held_out_best: 4.98
    mean_held_out_last: 6.51
  - learner: nfq-delay-line
    delay: 15
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.10
    mean_over_episodes_and_seeds: 5.35
    mean_held_out_best: 5.67
    mean_held_out_last: 6.59
  - learner: nfq-delay-line
    delay: 16
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.80
    mean_over_episodes_and_seeds: 5.41
    mean_held_out_best: 4.64
    mean_held_out_last: 7.19
  - learner: nfq-delay-line
    delay: 17
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.30
    mean_over_episodes_and_seeds: 5.56
    mean_held_out_best: 4.65
    mean_held_out_last: 6.88
  - learner: nfq-delay-line
    delay: 18
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.40
    mean_over_episodes_and_seeds: 5.06
    mean_held_out_best: 5.64
    mean_held_out_last: 6.52
  - learner: nfq-delay-line
    delay: 19
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.10
    mean_over_episodes_and_seeds: 5.13
    mean_held_out_best: 4.56
    mean_held_out_last: 6.45
  - learner: nfq-delay-line
    delay: 20
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.20
    mean_over_episodes_and_seeds: 5.26
    mean_held_out_best: 5.61
    mean_held_out_last: 6.31
  - learner: nfq-delay-line
    delay: 21
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.60
    mean_over_episodes_and_seeds: 5.11
    mean_held_out_best: 5.32
    mean_held_out_last: 6.50
  - learner: nfq-delay-line
    delay: 22
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.20
    mean_over_episodes_and_seeds: 5.28
    mean_held_out_best: 5.44
    mean_held_out_last: 6.68
  - learner: nfq-delay-line
    delay: 23
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.00
    mean_over_episodes_and_seeds: 5.19
    mean_held_out_best: 4.88
    mean_held_out_last: 5.86
  - learner: nfq-delay-line
    delay: 24
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.70
    mean_over_episodes_and_seeds: 5.22
    mean_held_out_best: 5.56
    mean_held_out_last: 6.31
  - learner: nfq-delay-line
    delay: 25
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.10
    mean_over_episodes_and_seeds: 5.01
    mean_held_out_best: 5.17
    mean_held_out_last: 6.45
  - learner: nfq-delay-line
    delay: 26
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.90
    mean_over_episodes_and_seeds: 5.25
    mean_held_out_best: 4.60
    mean_held_out_last: 6.61
  - learner: nfq-delay-line
    delay: 27
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.70
    mean_over_episodes_and_seeds: 4.84
    mean_held_out_best: 4.61
    mean_held_out_last: 6.34
  - learner: nfq-delay-line
    delay: 28
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.20
    mean_over_episodes_and_seeds: 5.10
    mean_held_out_best: 5.26
    mean_held_out_last: 6.48
  - learner: nfq-delay-line
    delay: 29
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.10
    mean_over_episodes_and_seeds: 5.22
    mean_held_out_best: 5.06
    mean_held_out_last: 6.13
  - learner: nfq-delay-line
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.10
    mean_over_episodes_and_seeds: 5.15
    mean_held_out_best: 4.41
    mean_held_out_last: 6.22
  - learner: nfq-memoryless
    delay: 0
    seeds: 10
    max_over_seeds: 100.00
    mean_over_seeds: 100.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 94.50
    mean_over_episodes_and_seeds: 72.45
    mean_held_out_best: 99.50
    mean_held_out_last: 93.82
  - learner: nfq-memoryless
    delay: 1
    seeds: 10
    max_over_seeds: 61.00
    mean_over_seeds: 48.90
    std_over_seeds: 10.44
    mean_final_over_seeds: 20.40
    mean_over_episodes_and_seeds: 15.87
    mean_held_out_best: 44.78
    mean_held_out_last: 19.76
  - learner: nfq-memoryless
    delay: 2
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 11.80
    std_over_seeds: 1.62
    mean_final_over_seeds: 7.50
    mean_over_episodes_and_seeds: 6.36
    mean_held_out_best: 9.62
    mean_held_out_last: 7.89
  - learner: nfq-memoryless
    delay: 3
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 9.50
    std_over_seeds: 0.53
    mean_final_over_seeds: 6.30
    mean_over_episodes_and_seeds: 5.99
    mean_held_out_best: 7.74
    mean_held_out_last: 7.14
  - learner: nfq-memoryless
    delay: 4
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 8.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 6.10
    mean_over_episodes_and_seeds: 5.83
    mean_held_out_best: 7.02
    mean_held_out_last: 7.05
  - learner: nfq-memoryless
    delay: 5
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.30
    std_over_seeds: 0.48
    mean_final_over_seeds: 6.20
    mean_over_episodes_and_seeds: 5.72
    mean_held_out_best: 6.20
    mean_held_out_last: 6.52
  - learner: nfq-memoryless
    delay: 6
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.40
    mean_over_episodes_and_seeds: 5.53
    mean_held_out_best: 4.86
    mean_held_out_last: 6.50
  - learner: nfq-memoryless
    delay: 7
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.60
    mean_over_episodes_and_seeds: 5.51
    mean_held_out_best: 6.12
    mean_held_out_last: 6.61
  - learner: nfq-memoryless
    delay: 8
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.90
    mean_over_episodes_and_seeds: 5.70
    mean_held_out_best: 5.94
    mean_held_out_last: 6.92
  - learner: nfq-memoryless
    delay: 9
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.50
    mean_over_episodes_and_seeds: 5.61
    mean_held_out_best: 5.63
    mean_held_out_last: 6.90
  - learner: nfq-memoryless
    delay: 10
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.90
    mean_over_episodes_and_seeds: 5.58
    mean_held_out_best: 5.86
    mean_held_out_last: 6.59
  - learner: nfq-memoryless
    delay: 11
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.90
    mean_over_episodes_and_seeds: 5.61
    mean_held_out_best: 5.97
    mean_held_out_last: 6.62
  - learner: nfq-memoryless
    delay: 12
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.40
    mean_over_episodes_and_seeds: 5.61
    mean_held_out_best: 5.85
    mean_held_out_last: 6.59
  - learner: nfq-memoryless
    delay: 13
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.40
    mean_over_episodes_and_seeds: 5.51
    mean_held_out_best: 5.29
    mean_held_out_last: 6.71
  - learner: nfq-memoryless
    delay: 14
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.50
    mean_over_episodes_and_seeds: 5.52
    mean_held_out_best: 6.15
    mean_held_out_last: 6.91
  - learner: nfq-memoryless
    delay: 15
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.20
    mean_over_episodes_and_seeds: 5.61
    mean_held_out_best: 5.46
    mean_held_out_last: 6.65
  - learner: nfq-memoryless
    delay: 16
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.90
    mean_over_episodes_and_seeds: 5.76
    mean_held_out_best: 5.10
    mean_held_out_last: 7.25
  - learner: nfq-memoryless
    delay: 17
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.20
    mean_over_episodes_and_seeds: 5.54
    mean_held_out_best: 6.33
    mean_held_out_last: 7.01
  - learner: nfq-memoryless
    delay: 18
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.10
    mean_over_episodes_and_seeds: 5.61
    mean_held_out_best: 5.39
    mean_held_out_last: 6.74
  - learner: nfq-memoryless
    delay: 19
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.60
    mean_over_episodes_and_seeds: 5.74
    mean_held_out_best: 5.04
    mean_held_out_last: 7.05
  - learner: nfq-memoryless
    delay: 20
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.40
    mean_over_episodes_and_seeds: 5.49
    mean_held_out_best: 5.55
    mean_held_out_last: 6.77
  - learner: nfq-memoryless
    delay: 21
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.00
    mean_over_episodes_and_seeds: 5.69
    mean_held_out_best: 5.62
    mean_held_out_last: 6.86
  - learner: nfq-memoryless
    delay: 22
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.20
    mean_over_episodes_and_seeds: 5.72
    mean_held_out_best: 6.59
    mean_held_out_last: 6.92
  - learner: nfq-memoryless
    delay: 23
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.20
    mean_over_episodes_and_seeds: 5.51
    mean_held_out_best: 5.48
    mean_held_out_last: 7.07
  - learner: nfq-memoryless
    delay: 24
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.20
    mean_over_episodes_and_seeds: 5.59
    mean_held_out_best: 5.90
    mean_held_out_last: 7.07
  - learner: nfq-memoryless
    delay: 25
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.30
    mean_over_episodes_and_seeds: 5.74
    mean_held_out_best: 6.77
    mean_held_out_last: 6.89
  - learner: nfq-memoryless
    delay: 26
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.20
    mean_over_episodes_and_seeds: 5.86
    mean_held_out_best: 5.35
    mean_held_out_last: 6.56
  - learner: nfq-memoryless
    delay: 27
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.60
    mean_over_episodes_and_seeds: 5.59
    mean_held_out_best: 5.36
    mean_held_out_last: 6.77
  - learner: nfq-memoryless
    delay: 28
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.90
    mean_over_episodes_and_seeds: 5.66
    mean_held_out_best: 5.77
    mean_held_out_last: 6.49
  - learner: nfq-memoryless
    delay: 29
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.90
    mean_over_episodes_and_seeds: 5.61
    mean_held_out_best: 5.08
    mean_held_out_last: 6.57
  - learner: nfq-memoryless
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.20
    mean_over_episodes_and_seeds: 5.60
    mean_held_out_best: 6.39
    mean_held_out_last: 6.76
episodes_to_80:
  - learner: esfq
    delay: 0
    seeds: 10
    seeds_reached: 5
    mean_first_episode_80: 107.20
  - learner: esfq
    delay: 1
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 2
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 3
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 4
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 5
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 6
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 7
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 8
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 9
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 10
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 11
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 12
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 13
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 14
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 15
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 16
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 17
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 18
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 19
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 20
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 21
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 22
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 23
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 24
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 25
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 26
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 27
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 28
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 29
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 30
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 0
    seeds: 10
    seeds_reached: 10
    mean_first_episode_80: 62.40
  - learner: esfq-action-feedback
    delay: 1
    seeds: 10
    seeds_reached: 9
    mean_first_episode_80: 91.22
  - learner: esfq-action-feedback
    delay: 2
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 3
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 4
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 5
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 6
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 7
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 8
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 9
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 10
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 11
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 12
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 13
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 14
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 15
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 16
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 17
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 18
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 19
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 20
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 21
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 22
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 23
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 24
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 25
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 26
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 27
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 28
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 29
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 30
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 0
    seeds: 10
    seeds_reached: 10
    mean_first_episode_80: 52.10
  - learner: esfq-extended
    delay: 1
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 2
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 3
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 4
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 5
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 6
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 7
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 8
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 9
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 10
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 11
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 12
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 13
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 14
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 15
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 16
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 17
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 18
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 19
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 20
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 21
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 22
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 23
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 24
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 25
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 26
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 27
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 28
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 29
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 30
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 0
    seeds: 10
    seeds_reached: 10
    mean_first_episode_80: 55.90
  - learner: esfq-extended-action-feedback
    delay: 1
    seeds: 10
    seeds_reached: 10
    mean_first_episode_80: 81.50
  - learner: esfq-extended-action-feedback
    delay: 2
    seeds: 10
    seeds_reached: 1
    mean_first_episode_80: 104.00
  - learner: esfq-extended-action-feedback
    delay: 3
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 4
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 5
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 6
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 7
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 8
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 9
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 10
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 11
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 12
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 13
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 14
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 15
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 16
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 17
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 18
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 19
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 20
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 21
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 22
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 23
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 24
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 25
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 26
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 27
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 28
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 29
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 30
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 0
    seeds: 10
    seeds_reached: 2
    mean_first_episode_80: 99.50
  - learner: esfq-searched
    delay: 1
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 2
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 3
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 4
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 5
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 6
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 7
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 8
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 9
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 10
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 11
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 12
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 13
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 14
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 15
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 16
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 17
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 18
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 19
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 20
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 21
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 22
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 23
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 24
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 25
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 26
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 27
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 28
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 29
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 30
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 0
    seeds: 10
    seeds_reached: 10
    mean_first_episode_80: 58.20
  - learner: esfq-washout-1
    delay: 1
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 2
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 3
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 4
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 5
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 6
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 7
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 8
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 9
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 10
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 11
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 12
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 13
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 14
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 15
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 16
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 17
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 18
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 19
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 20
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 21
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 22
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 23
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 24
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 25
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 26
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 27
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 28
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 29
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 30
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 0
    seeds: 10
    seeds_reached: 10
    mean_first_episode_80: 36.90
  - learner: nfq-augmented
    delay: 1
    seeds: 10
    seeds_reached: 10
    mean_first_episode_80: 56.40
  - learner: nfq-augmented
    delay: 2
    seeds: 10
    seeds_reached: 7
    mean_first_episode_80: 98.29
  - learner: nfq-augmented
    delay: 3
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 4
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 5
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 6
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 7
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 8
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 9
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 10
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 11
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 12
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 13
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 14
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 15
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 16
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 17
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 18
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 19
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 20
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 21
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 22
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 23
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 24
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 25
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 26
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 27
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 28
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 29
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 30
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 0
    seeds: 10
    seeds_reached: 10
    mean_first_episode_80: 40.00
  - learner: nfq-delay-line
    delay: 1
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 2
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 3
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 4
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 5
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 6
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 7
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 8
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 9
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 10
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 11
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 12
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 13
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 14
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 15
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 16
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 17
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 18
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 19
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 20
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 21
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 22
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 23
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 24
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 25
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 26
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 27
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 28
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 29
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 30
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 0
    seeds: 10
    seeds_reached: 10
    mean_first_episode_80: 41.10
  - learner: nfq-memoryless
    delay: 1
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 2
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 3
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 4
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 5
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 6
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 7
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 8
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 9
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 10
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 11
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 12
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 13
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 14
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 15
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 16
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 17
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 18
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 19
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 20
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 21
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 22
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 23
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 24
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 25
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 26
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 27
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 28
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 29
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 30
    seeds: 10
    seeds_reached: 0
    mean_first_episode_80: null
