# narrow-starts (full profile): the numbers its figure shows; floats to 2 decimals
target: narrow-starts
profile: full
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
  - delay: 28
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 87.00
    oracle_bang_bang_pct: 62.00
  - delay: 29
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 70.00
    oracle_bang_bang_pct: 53.00
  - delay: 30
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 58.00
    oracle_bang_bang_pct: 41.00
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
  - delay: 28
    constant_low_pct: 6.00
    constant_high_pct: 1.00
    random_pct: 1.00
    null_pct: 0.00
    best_floor_pct: 6.00
  - delay: 29
    constant_low_pct: 3.00
    constant_high_pct: 1.00
    random_pct: 2.00
    null_pct: 0.00
    best_floor_pct: 3.00
  - delay: 30
    constant_low_pct: 1.00
    constant_high_pct: 2.00
    random_pct: 3.00
    null_pct: 0.00
    best_floor_pct: 3.00
bootstrap_means:
  - learner: esfq
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 0.10
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 0.70
    ci95_low: 0.00
    ci95_high: 0.98
  - learner: esfq
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 0.50
    ci95_low: 0.12
    ci95_high: 0.88
  - learner: esfq
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 0.80
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 11.70
    ci95_low: 7.11
    ci95_high: 16.34
  - learner: esfq
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 8.30
    ci95_low: 4.92
    ci95_high: 10.88
  - learner: esfq
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 9.30
    ci95_low: 4.00
    ci95_high: 10.39
  - learner: esfq
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 8.50
    ci95_low: 6.21
    ci95_high: 9.85
  - learner: esfq
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 10.90
    ci95_low: 9.61
    ci95_high: 13.66
  - learner: esfq
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 9.40
    ci95_low: 5.77
    ci95_high: 14.93
  - learner: esfq
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 8.70
    ci95_low: 6.56
    ci95_high: 9.99
  - learner: esfq
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 4.75
    ci95_high: 8.86
  - learner: esfq
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 7.80
    ci95_low: 5.60
    ci95_high: 10.20
  - learner: esfq
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 11.00
    ci95_low: 8.87
    ci95_high: 13.37
  - learner: esfq
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 9.70
    ci95_low: 6.13
    ci95_high: 11.49
  - learner: esfq
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 10.90
    ci95_low: 8.09
    ci95_high: 12.23
  - learner: esfq
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 12.00
    ci95_low: 11.00
    ci95_high: 16.00
  - learner: esfq
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 10.70
    ci95_low: 8.44
    ci95_high: 12.35
  - learner: esfq
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 13.20
    ci95_low: 8.00
    ci95_high: 14.00
  - learner: esfq
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 11.00
    ci95_low: 7.22
    ci95_high: 12.38
  - learner: esfq
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 11.30
    ci95_low: 9.26
    ci95_high: 12.39
  - learner: esfq
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 10.80
    ci95_low: 10.00
    ci95_high: 11.91
  - learner: esfq
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 9.20
    ci95_low: 8.17
    ci95_high: 10.35
  - learner: esfq
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 7.50
    ci95_low: 5.39
    ci95_high: 8.51
  - learner: esfq
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 7.60
    ci95_low: 6.64
    ci95_high: 8.57
  - learner: esfq
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 6.40
    ci95_low: 5.45
    ci95_high: 7.02
  - learner: esfq
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 6.60
    ci95_low: 5.07
    ci95_high: 7.16
  - learner: esfq
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 6.40
    ci95_low: 6.05
    ci95_high: 8.00
  - learner: esfq
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 4.80
    ci95_low: 4.08
    ci95_high: 5.68
  - learner: esfq
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 4.30
    ci95_low: 3.31
    ci95_high: 5.18
  - learner: esfq-action-feedback
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 14.40
    ci95_low: 9.75
    ci95_high: 22.58
  - learner: esfq-action-feedback
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 21.30
    ci95_low: 15.66
    ci95_high: 34.29
  - learner: esfq-action-feedback
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 11.90
    ci95_low: 6.84
    ci95_high: 15.04
  - learner: esfq-action-feedback
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 14.40
    ci95_low: 7.97
    ci95_high: 19.35
  - learner: esfq-action-feedback
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 11.40
    ci95_low: 8.21
    ci95_high: 15.48
  - learner: esfq-action-feedback
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 9.40
    ci95_low: 5.37
    ci95_high: 13.41
  - learner: esfq-action-feedback
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 10.20
    ci95_low: 6.29
    ci95_high: 14.51
  - learner: esfq-action-feedback
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 9.40
    ci95_low: 6.81
    ci95_high: 12.77
  - learner: esfq-action-feedback
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 11.70
    ci95_low: 8.79
    ci95_high: 18.32
  - learner: esfq-action-feedback
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 8.60
    ci95_low: 4.70
    ci95_high: 11.51
  - learner: esfq-action-feedback
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 8.80
    ci95_low: 6.21
    ci95_high: 12.54
  - learner: esfq-action-feedback
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 9.70
    ci95_low: 8.09
    ci95_high: 10.99
  - learner: esfq-action-feedback
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 8.60
    ci95_low: 5.83
    ci95_high: 13.71
  - learner: esfq-action-feedback
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 10.20
    ci95_low: 5.20
    ci95_high: 12.94
  - learner: esfq-action-feedback
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 11.10
    ci95_low: 8.82
    ci95_high: 12.76
  - learner: esfq-action-feedback
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 11.20
    ci95_low: 9.95
    ci95_high: 12.90
  - learner: esfq-action-feedback
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 11.80
    ci95_low: 10.96
    ci95_high: 13.24
  - learner: esfq-action-feedback
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 11.80
    ci95_low: 11.02
    ci95_high: 16.00
  - learner: esfq-action-feedback
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 11.80
    ci95_low: 10.17
    ci95_high: 13.25
  - learner: esfq-action-feedback
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 10.50
    ci95_low: 8.86
    ci95_high: 11.79
  - learner: esfq-action-feedback
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 12.30
    ci95_low: 11.21
    ci95_high: 13.66
  - learner: esfq-action-feedback
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 10.90
    ci95_low: 10.06
    ci95_high: 12.30
  - learner: esfq-action-feedback
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 9.10
    ci95_low: 7.39
    ci95_high: 10.46
  - learner: esfq-action-feedback
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 7.50
    ci95_low: 5.82
    ci95_high: 9.41
  - learner: esfq-action-feedback
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 6.70
    ci95_low: 5.00
    ci95_high: 7.39
  - learner: esfq-action-feedback
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 6.90
    ci95_low: 6.27
    ci95_high: 7.56
  - learner: esfq-action-feedback
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 6.70
    ci95_low: 5.85
    ci95_high: 7.64
  - learner: esfq-action-feedback
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 6.60
    ci95_low: 5.43
    ci95_high: 7.69
  - learner: esfq-action-feedback
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 4.10
    ci95_low: 3.36
    ci95_high: 5.46
  - learner: esfq-action-feedback
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 4.10
    ci95_low: 3.25
    ci95_high: 4.59
  - learner: esfq-extended
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 21.10
    ci95_low: 16.97
    ci95_high: 23.36
  - learner: esfq-extended
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 14.30
    ci95_low: 10.93
    ci95_high: 18.80
  - learner: esfq-extended
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 11.90
    ci95_low: 9.97
    ci95_high: 13.35
  - learner: esfq-extended
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 11.60
    ci95_low: 8.48
    ci95_high: 14.44
  - learner: esfq-extended
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 11.20
    ci95_low: 8.70
    ci95_high: 14.66
  - learner: esfq-extended
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 12.00
    ci95_low: 10.60
    ci95_high: 13.78
  - learner: esfq-extended
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 9.20
    ci95_low: 8.16
    ci95_high: 9.98
  - learner: esfq-extended
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 9.70
    ci95_low: 8.59
    ci95_high: 10.40
  - learner: esfq-extended
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 9.10
    ci95_low: 8.19
    ci95_high: 9.93
  - learner: esfq-extended
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 8.50
    ci95_low: 7.05
    ci95_high: 9.56
  - learner: esfq-extended
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 9.40
    ci95_low: 8.34
    ci95_high: 10.51
  - learner: esfq-extended
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 9.50
    ci95_low: 8.27
    ci95_high: 11.33
  - learner: esfq-extended
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 8.70
    ci95_low: 7.83
    ci95_high: 9.79
  - learner: esfq-extended
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 8.90
    ci95_low: 8.06
    ci95_high: 9.53
  - learner: esfq-extended
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 9.70
    ci95_low: 8.79
    ci95_high: 10.78
  - learner: esfq-extended
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 9.90
    ci95_low: 9.12
    ci95_high: 10.81
  - learner: esfq-extended
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 10.90
    ci95_low: 10.37
    ci95_high: 11.46
  - learner: esfq-extended
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 12.80
    ci95_low: 11.54
    ci95_high: 14.74
  - learner: esfq-extended
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 13.00
    ci95_low: 12.11
    ci95_high: 13.54
  - learner: esfq-extended
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 13.10
    ci95_low: 11.97
    ci95_high: 14.05
  - learner: esfq-extended
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 12.50
    ci95_low: 11.78
    ci95_high: 13.85
  - learner: esfq-extended
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 13.50
    ci95_low: 12.91
    ci95_high: 14.65
  - learner: esfq-extended
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 12.50
    ci95_low: 11.51
    ci95_high: 14.10
  - learner: esfq-extended
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 10.60
    ci95_low: 9.77
    ci95_high: 11.70
  - learner: esfq-extended
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 9.70
    ci95_low: 9.27
    ci95_high: 10.26
  - learner: esfq-extended
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 8.60
    ci95_low: 8.12
    ci95_high: 9.93
  - learner: esfq-extended
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 6.40
    ci95_low: 6.05
    ci95_high: 8.00
  - learner: esfq-extended
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 8.10
    ci95_low: 8.00
    ci95_high: 9.00
  - learner: esfq-extended
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 6.30
    ci95_low: 5.65
    ci95_high: 7.05
  - learner: esfq-extended
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 5.50
    ci95_low: 4.91
    ci95_high: 6.65
  - learner: esfq-extended-action-feedback
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 48.80
    ci95_low: 36.80
    ci95_high: 71.04
  - learner: esfq-extended-action-feedback
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 30.20
    ci95_low: 17.73
    ci95_high: 89.00
  - learner: esfq-extended-action-feedback
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 12.60
    ci95_low: 10.50
    ci95_high: 14.87
  - learner: esfq-extended-action-feedback
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 12.80
    ci95_low: 10.64
    ci95_high: 15.28
  - learner: esfq-extended-action-feedback
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 9.10
    ci95_low: 6.27
    ci95_high: 11.09
  - learner: esfq-extended-action-feedback
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 11.40
    ci95_low: 8.79
    ci95_high: 14.70
  - learner: esfq-extended-action-feedback
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 10.80
    ci95_low: 9.93
    ci95_high: 11.36
  - learner: esfq-extended-action-feedback
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 10.00
    ci95_low: 8.71
    ci95_high: 11.14
  - learner: esfq-extended-action-feedback
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 9.60
    ci95_low: 8.11
    ci95_high: 10.84
  - learner: esfq-extended-action-feedback
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 8.70
    ci95_low: 6.31
    ci95_high: 10.12
  - learner: esfq-extended-action-feedback
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 8.70
    ci95_low: 7.44
    ci95_high: 10.34
  - learner: esfq-extended-action-feedback
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 8.10
    ci95_low: 7.19
    ci95_high: 8.95
  - learner: esfq-extended-action-feedback
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 8.70
    ci95_low: 7.65
    ci95_high: 9.94
  - learner: esfq-extended-action-feedback
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 8.10
    ci95_low: 6.89
    ci95_high: 9.03
  - learner: esfq-extended-action-feedback
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 10.90
    ci95_low: 9.86
    ci95_high: 12.49
  - learner: esfq-extended-action-feedback
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 10.40
    ci95_low: 9.44
    ci95_high: 11.49
  - learner: esfq-extended-action-feedback
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 11.50
    ci95_low: 10.70
    ci95_high: 12.46
  - learner: esfq-extended-action-feedback
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 10.60
    ci95_low: 9.55
    ci95_high: 11.73
  - learner: esfq-extended-action-feedback
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 13.10
    ci95_low: 12.08
    ci95_high: 15.19
  - learner: esfq-extended-action-feedback
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 12.30
    ci95_low: 10.29
    ci95_high: 12.89
  - learner: esfq-extended-action-feedback
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 12.70
    ci95_low: 11.74
    ci95_high: 13.47
  - learner: esfq-extended-action-feedback
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 14.40
    ci95_low: 13.54
    ci95_high: 15.68
  - learner: esfq-extended-action-feedback
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 13.80
    ci95_low: 12.69
    ci95_high: 14.96
  - learner: esfq-extended-action-feedback
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 10.50
    ci95_low: 9.47
    ci95_high: 11.10
  - learner: esfq-extended-action-feedback
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 8.90
    ci95_low: 8.31
    ci95_high: 9.86
  - learner: esfq-extended-action-feedback
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 8.90
    ci95_low: 8.18
    ci95_high: 9.70
  - learner: esfq-extended-action-feedback
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 6.80
    ci95_low: 6.30
    ci95_high: 7.41
  - learner: esfq-extended-action-feedback
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 9.10
    ci95_low: 8.47
    ci95_high: 9.94
  - learner: esfq-extended-action-feedback
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 6.80
    ci95_low: 5.80
    ci95_high: 8.82
  - learner: esfq-extended-action-feedback
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 5.60
    ci95_low: 4.86
    ci95_high: 6.14
  - learner: esfq-washout-1
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 11.90
    ci95_low: 7.47
    ci95_high: 19.59
  - learner: esfq-washout-1
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 9.60
    ci95_low: 4.69
    ci95_high: 12.78
  - learner: esfq-washout-1
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 13.50
    ci95_low: 10.94
    ci95_high: 17.79
  - learner: esfq-washout-1
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 11.60
    ci95_low: 1.00
    ci95_high: 14.32
  - learner: esfq-washout-1
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 11.90
    ci95_low: 6.46
    ci95_high: 13.99
  - learner: esfq-washout-1
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 9.00
    ci95_low: 3.61
    ci95_high: 12.45
  - learner: esfq-washout-1
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 8.60
    ci95_low: 0.00
    ci95_high: 10.42
  - learner: esfq-washout-1
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 6.70
    ci95_low: 2.35
    ci95_high: 9.01
  - learner: esfq-washout-1
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 8.90
    ci95_low: 6.36
    ci95_high: 10.96
  - learner: esfq-washout-1
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 7.90
    ci95_low: 4.58
    ci95_high: 10.22
  - learner: esfq-washout-1
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 9.50
    ci95_low: 6.07
    ci95_high: 10.49
  - learner: esfq-washout-1
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 8.30
    ci95_low: 7.24
    ci95_high: 9.03
  - learner: esfq-washout-1
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 9.90
    ci95_low: 8.24
    ci95_high: 11.71
  - learner: esfq-washout-1
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 9.10
    ci95_low: 5.81
    ci95_high: 11.16
  - learner: esfq-washout-1
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 11.00
    ci95_low: 7.83
    ci95_high: 13.05
  - learner: esfq-washout-1
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 10.20
    ci95_low: 7.57
    ci95_high: 11.68
  - learner: esfq-washout-1
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 11.30
    ci95_low: 9.89
    ci95_high: 12.00
  - learner: esfq-washout-1
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 11.50
    ci95_low: 10.40
    ci95_high: 12.60
  - learner: esfq-washout-1
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 12.10
    ci95_low: 2.00
    ci95_high: 13.90
  - learner: esfq-washout-1
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 11.40
    ci95_low: 8.98
    ci95_high: 12.91
  - learner: esfq-washout-1
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 11.70
    ci95_low: 10.35
    ci95_high: 12.85
  - learner: esfq-washout-1
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 9.10
    ci95_low: 7.31
    ci95_high: 10.51
  - learner: esfq-washout-1
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 9.60
    ci95_low: 8.04
    ci95_high: 10.39
  - learner: esfq-washout-1
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 9.20
    ci95_low: 7.74
    ci95_high: 11.02
  - learner: esfq-washout-1
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 7.80
    ci95_low: 6.64
    ci95_high: 9.01
  - learner: esfq-washout-1
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 7.20
    ci95_low: 6.59
    ci95_high: 7.70
  - learner: esfq-washout-1
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 6.80
    ci95_low: 5.68
    ci95_high: 7.52
  - learner: esfq-washout-1
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 6.33
    ci95_high: 7.67
  - learner: esfq-washout-1
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 4.70
    ci95_low: 4.22
    ci95_high: 5.26
  - learner: esfq-washout-1
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 4.40
    ci95_low: 2.23
    ci95_high: 5.40
  - learner: nfq-augmented
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 47.60
    ci95_low: 32.61
    ci95_high: 89.23
  - learner: nfq-augmented
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 36.30
    ci95_low: 23.17
    ci95_high: 90.00
  - learner: nfq-augmented
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 31.70
    ci95_low: 21.85
    ci95_high: 46.16
  - learner: nfq-augmented
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 30.20
    ci95_low: 18.33
    ci95_high: 65.03
  - learner: nfq-augmented
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 22.00
    ci95_low: 14.68
    ci95_high: 35.12
  - learner: nfq-augmented
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 15.00
    ci95_low: 11.62
    ci95_high: 17.43
  - learner: nfq-augmented
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 15.10
    ci95_low: 10.85
    ci95_high: 21.58
  - learner: nfq-augmented
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 14.40
    ci95_low: 11.33
    ci95_high: 22.83
  - learner: nfq-augmented
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 19.70
    ci95_low: 13.13
    ci95_high: 52.45
  - learner: nfq-augmented
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 18.40
    ci95_low: 12.54
    ci95_high: 31.86
  - learner: nfq-augmented
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 16.50
    ci95_low: 12.71
    ci95_high: 29.04
  - learner: nfq-augmented
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 14.80
    ci95_low: 11.21
    ci95_high: 22.84
  - learner: nfq-augmented
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 13.70
    ci95_low: 11.69
    ci95_high: 17.19
  - learner: nfq-augmented
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 12.60
    ci95_low: 10.63
    ci95_high: 15.18
  - learner: nfq-augmented
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 12.30
    ci95_low: 11.15
    ci95_high: 13.83
  - learner: nfq-augmented
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 12.50
    ci95_low: 10.86
    ci95_high: 15.14
  - learner: nfq-augmented
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 12.60
    ci95_low: 11.09
    ci95_high: 13.69
  - learner: nfq-augmented
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 12.20
    ci95_low: 11.71
    ci95_high: 12.80
  - learner: nfq-augmented
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 13.00
    ci95_low: 11.55
    ci95_high: 13.64
  - learner: nfq-augmented
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 13.80
    ci95_low: 12.49
    ci95_high: 15.98
  - learner: nfq-augmented
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 14.00
    ci95_low: 12.97
    ci95_high: 17.69
  - learner: nfq-augmented
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 14.70
    ci95_low: 12.73
    ci95_high: 15.87
  - learner: nfq-augmented
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 12.40
    ci95_low: 10.56
    ci95_high: 13.86
  - learner: nfq-augmented
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 10.70
    ci95_low: 9.35
    ci95_high: 12.49
  - learner: nfq-augmented
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 10.20
    ci95_low: 8.75
    ci95_high: 14.62
  - learner: nfq-augmented
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 8.00
    ci95_low: 7.15
    ci95_high: 9.23
  - learner: nfq-augmented
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 8.90
    ci95_low: 6.79
    ci95_high: 19.69
  - learner: nfq-augmented
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 7.90
    ci95_low: 7.05
    ci95_high: 8.81
  - learner: nfq-augmented
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 6.60
    ci95_low: 6.13
    ci95_high: 8.13
  - learner: nfq-augmented
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 5.70
    ci95_low: 4.85
    ci95_high: 7.07
  - learner: nfq-delay-line
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 17.40
    ci95_low: 13.65
    ci95_high: 21.53
  - learner: nfq-delay-line
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 7.30
    ci95_low: 6.48
    ci95_high: 8.41
  - learner: nfq-delay-line
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 6.60
    ci95_low: 5.80
    ci95_high: 7.70
  - learner: nfq-delay-line
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 6.10
    ci95_low: 5.00
    ci95_high: 7.96
  - learner: nfq-delay-line
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 5.88
    ci95_high: 8.36
  - learner: nfq-delay-line
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 5.70
    ci95_low: 4.97
    ci95_high: 6.92
  - learner: nfq-delay-line
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 6.20
    ci95_low: 5.48
    ci95_high: 6.97
  - learner: nfq-delay-line
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 6.50
    ci95_low: 4.80
    ci95_high: 8.82
  - learner: nfq-delay-line
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 4.90
    ci95_low: 4.02
    ci95_high: 6.12
  - learner: nfq-delay-line
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 4.90
    ci95_low: 3.95
    ci95_high: 5.94
  - learner: nfq-delay-line
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 5.30
    ci95_low: 4.13
    ci95_high: 7.13
  - learner: nfq-delay-line
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 4.30
    ci95_low: 3.65
    ci95_high: 4.99
  - learner: nfq-delay-line
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 4.60
    ci95_low: 3.95
    ci95_high: 5.37
  - learner: nfq-delay-line
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 5.90
    ci95_low: 5.06
    ci95_high: 6.53
  - learner: nfq-delay-line
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 5.70
    ci95_low: 5.27
    ci95_high: 6.26
  - learner: nfq-delay-line
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 6.70
    ci95_low: 6.22
    ci95_high: 7.26
  - learner: nfq-delay-line
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 8.80
    ci95_low: 7.65
    ci95_high: 9.71
  - learner: nfq-delay-line
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 9.20
    ci95_low: 8.64
    ci95_high: 10.07
  - learner: nfq-delay-line
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 8.80
    ci95_low: 7.93
    ci95_high: 9.36
  - learner: nfq-delay-line
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 10.00
    ci95_low: 9.42
    ci95_high: 10.58
  - learner: nfq-delay-line
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 9.90
    ci95_low: 9.24
    ci95_high: 10.97
  - learner: nfq-delay-line
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 13.30
    ci95_low: 12.74
    ci95_high: 13.73
  - learner: nfq-delay-line
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 12.50
    ci95_low: 11.60
    ci95_high: 13.31
  - learner: nfq-delay-line
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 10.80
    ci95_low: 9.00
    ci95_high: 11.22
  - learner: nfq-delay-line
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 9.40
    ci95_low: 8.67
    ci95_high: 10.35
  - learner: nfq-delay-line
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 8.90
    ci95_low: 8.37
    ci95_high: 9.46
  - learner: nfq-delay-line
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 5.40
    ci95_low: 5.08
    ci95_high: 5.89
  - learner: nfq-delay-line
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 7.60
    ci95_low: 6.00
    ci95_high: 7.95
  - learner: nfq-delay-line
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 5.90
    ci95_low: 5.37
    ci95_high: 6.46
  - learner: nfq-delay-line
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 5.40
    ci95_low: 4.72
    ci95_high: 6.31
bootstrap_differences:
  - learner: esfq
    versus: nfq-delay-line
    delay: 1
    difference_pct: -17.30
    ci95_low: -21.39
    ci95_high: -13.53
  - learner: esfq
    versus: nfq-delay-line
    delay: 2
    difference_pct: -6.60
    ci95_low: -7.74
    ci95_high: -5.76
  - learner: esfq
    versus: nfq-delay-line
    delay: 3
    difference_pct: -6.10
    ci95_low: -7.16
    ci95_high: -5.24
  - learner: esfq
    versus: nfq-delay-line
    delay: 4
    difference_pct: -5.30
    ci95_low: -7.14
    ci95_high: -4.19
  - learner: esfq
    versus: nfq-delay-line
    delay: 5
    difference_pct: 4.70
    ci95_low: 0.06
    ci95_high: 9.25
  - learner: esfq
    versus: nfq-delay-line
    delay: 6
    difference_pct: 2.60
    ci95_low: -0.71
    ci95_high: 5.24
  - learner: esfq
    versus: nfq-delay-line
    delay: 7
    difference_pct: 3.10
    ci95_low: 0.16
    ci95_high: 4.35
  - learner: esfq
    versus: nfq-delay-line
    delay: 8
    difference_pct: 2.00
    ci95_low: -0.77
    ci95_high: 4.22
  - learner: esfq
    versus: nfq-delay-line
    delay: 9
    difference_pct: 6.00
    ci95_low: 4.45
    ci95_high: 8.21
  - learner: esfq
    versus: nfq-delay-line
    delay: 10
    difference_pct: 4.50
    ci95_low: 0.81
    ci95_high: 10.01
  - learner: esfq
    versus: nfq-delay-line
    delay: 11
    difference_pct: 3.40
    ci95_low: 1.30
    ci95_high: 5.07
  - learner: esfq
    versus: nfq-delay-line
    delay: 12
    difference_pct: 2.70
    ci95_low: 0.45
    ci95_high: 4.63
  - learner: esfq
    versus: nfq-delay-line
    delay: 13
    difference_pct: 3.20
    ci95_low: 0.96
    ci95_high: 5.59
  - learner: esfq
    versus: nfq-delay-line
    delay: 14
    difference_pct: 5.10
    ci95_low: 2.84
    ci95_high: 7.41
  - learner: esfq
    versus: nfq-delay-line
    delay: 15
    difference_pct: 4.00
    ci95_low: 0.73
    ci95_high: 5.81
  - learner: esfq
    versus: nfq-delay-line
    delay: 16
    difference_pct: 4.20
    ci95_low: 1.60
    ci95_high: 5.60
  - learner: esfq
    versus: nfq-delay-line
    delay: 17
    difference_pct: 3.20
    ci95_low: 1.90
    ci95_high: 5.58
  - learner: esfq
    versus: nfq-delay-line
    delay: 18
    difference_pct: 1.50
    ci95_low: -0.81
    ci95_high: 3.25
  - learner: esfq
    versus: nfq-delay-line
    delay: 19
    difference_pct: 4.40
    ci95_low: 2.12
    ci95_high: 5.40
  - learner: esfq
    versus: nfq-delay-line
    delay: 20
    difference_pct: 1.00
    ci95_low: -2.07
    ci95_high: 2.45
  - learner: esfq
    versus: nfq-delay-line
    delay: 21
    difference_pct: 1.40
    ci95_low: -0.75
    ci95_high: 2.68
  - learner: esfq
    versus: nfq-delay-line
    delay: 22
    difference_pct: -2.50
    ci95_low: -3.40
    ci95_high: -1.44
  - learner: esfq
    versus: nfq-delay-line
    delay: 23
    difference_pct: -3.30
    ci95_low: -4.55
    ci95_high: -2.01
  - learner: esfq
    versus: nfq-delay-line
    delay: 24
    difference_pct: -3.30
    ci95_low: -4.98
    ci95_high: -2.13
  - learner: esfq
    versus: nfq-delay-line
    delay: 25
    difference_pct: -1.80
    ci95_low: -2.97
    ci95_high: -0.66
  - learner: esfq
    versus: nfq-delay-line
    delay: 26
    difference_pct: -2.50
    ci95_low: -3.47
    ci95_high: -1.72
  - learner: esfq
    versus: nfq-delay-line
    delay: 27
    difference_pct: 1.20
    ci95_low: 0.07
    ci95_high: 1.86
  - learner: esfq
    versus: nfq-delay-line
    delay: 28
    difference_pct: -1.20
    ci95_low: -1.73
    ci95_high: -0.26
  - learner: esfq
    versus: nfq-delay-line
    delay: 29
    difference_pct: -1.10
    ci95_low: -2.00
    ci95_high: -0.12
  - learner: esfq
    versus: nfq-delay-line
    delay: 30
    difference_pct: -1.10
    ci95_low: -2.30
    ci95_high: -0.06
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 1
    difference_pct: -3.00
    ci95_low: -8.68
    ci95_high: 3.99
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 2
    difference_pct: 14.00
    ci95_low: 8.42
    ci95_high: 26.58
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 3
    difference_pct: 5.30
    ci95_low: 0.41
    ci95_high: 8.51
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 4
    difference_pct: 8.30
    ci95_low: 1.90
    ci95_high: 13.31
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 5
    difference_pct: 4.40
    ci95_low: 1.07
    ci95_high: 8.31
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 6
    difference_pct: 3.70
    ci95_low: -0.35
    ci95_high: 7.77
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 7
    difference_pct: 4.00
    ci95_low: 0.10
    ci95_high: 8.32
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 8
    difference_pct: 2.90
    ci95_low: -0.31
    ci95_high: 6.32
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 9
    difference_pct: 6.80
    ci95_low: 3.79
    ci95_high: 12.19
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 10
    difference_pct: 3.70
    ci95_low: -0.21
    ci95_high: 6.71
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 11
    difference_pct: 3.50
    ci95_low: 0.65
    ci95_high: 7.19
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 12
    difference_pct: 5.40
    ci95_low: 3.82
    ci95_high: 6.79
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 13
    difference_pct: 4.00
    ci95_low: 1.17
    ci95_high: 8.90
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 14
    difference_pct: 4.30
    ci95_low: -0.61
    ci95_high: 7.09
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 15
    difference_pct: 5.40
    ci95_low: 3.13
    ci95_high: 7.08
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 16
    difference_pct: 4.50
    ci95_low: 3.17
    ci95_high: 6.17
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 17
    difference_pct: 3.00
    ci95_low: 1.79
    ci95_high: 4.50
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 18
    difference_pct: 2.60
    ci95_low: 1.63
    ci95_high: 4.44
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 19
    difference_pct: 3.00
    ci95_low: 1.30
    ci95_high: 4.53
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 20
    difference_pct: 0.50
    ci95_low: -1.16
    ci95_high: 1.86
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 21
    difference_pct: 2.40
    ci95_low: 1.06
    ci95_high: 3.77
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 22
    difference_pct: -2.40
    ci95_low: -3.33
    ci95_high: -1.04
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 23
    difference_pct: -3.40
    ci95_low: -5.11
    ci95_high: -1.87
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 24
    difference_pct: -3.30
    ci95_low: -5.01
    ci95_high: -1.33
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 25
    difference_pct: -2.70
    ci95_low: -4.04
    ci95_high: -1.74
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 26
    difference_pct: -2.00
    ci95_low: -2.74
    ci95_high: -1.21
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 27
    difference_pct: 1.30
    ci95_low: 0.38
    ci95_high: 2.28
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 28
    difference_pct: -1.00
    ci95_low: -2.28
    ci95_high: 0.25
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 29
    difference_pct: -1.80
    ci95_low: -2.69
    ci95_high: -0.71
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 30
    difference_pct: -1.30
    ci95_low: -2.37
    ci95_high: -0.45
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 1
    difference_pct: 3.70
    ci95_low: -1.27
    ci95_high: 7.98
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 2
    difference_pct: 7.00
    ci95_low: 3.55
    ci95_high: 11.45
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 3
    difference_pct: 5.30
    ci95_low: 3.26
    ci95_high: 6.91
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 4
    difference_pct: 5.50
    ci95_low: 2.17
    ci95_high: 8.44
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 5
    difference_pct: 4.20
    ci95_low: 1.50
    ci95_high: 7.59
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 6
    difference_pct: 6.30
    ci95_low: 4.75
    ci95_high: 8.11
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 7
    difference_pct: 3.00
    ci95_low: 1.86
    ci95_high: 4.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 8
    difference_pct: 3.20
    ci95_low: 0.76
    ci95_high: 5.05
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 9
    difference_pct: 4.20
    ci95_low: 2.89
    ci95_high: 5.34
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 10
    difference_pct: 3.60
    ci95_low: 1.97
    ci95_high: 4.97
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 11
    difference_pct: 4.10
    ci95_low: 2.30
    ci95_high: 5.59
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 12
    difference_pct: 5.20
    ci95_low: 3.85
    ci95_high: 6.94
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 13
    difference_pct: 4.10
    ci95_low: 3.01
    ci95_high: 5.26
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 14
    difference_pct: 3.00
    ci95_low: 2.07
    ci95_high: 3.94
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 15
    difference_pct: 4.00
    ci95_low: 3.01
    ci95_high: 5.08
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 16
    difference_pct: 3.20
    ci95_low: 2.29
    ci95_high: 4.15
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 17
    difference_pct: 2.10
    ci95_low: 1.08
    ci95_high: 3.27
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 18
    difference_pct: 3.60
    ci95_low: 2.21
    ci95_high: 5.37
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 19
    difference_pct: 4.20
    ci95_low: 3.28
    ci95_high: 5.06
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 20
    difference_pct: 3.10
    ci95_low: 1.93
    ci95_high: 4.19
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 21
    difference_pct: 2.60
    ci95_low: 1.51
    ci95_high: 3.75
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 22
    difference_pct: 0.20
    ci95_low: -0.52
    ci95_high: 1.29
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 23
    difference_pct: 0.00
    ci95_low: -1.22
    ci95_high: 1.58
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 24
    difference_pct: -0.20
    ci95_low: -1.11
    ci95_high: 0.94
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 25
    difference_pct: 0.30
    ci95_low: -0.62
    ci95_high: 1.14
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 26
    difference_pct: -0.30
    ci95_low: -0.95
    ci95_high: 0.52
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 27
    difference_pct: 1.00
    ci95_low: 0.52
    ci95_high: 1.72
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 28
    difference_pct: 0.50
    ci95_low: 0.09
    ci95_high: 1.47
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 29
    difference_pct: 0.40
    ci95_low: -0.41
    ci95_high: 1.22
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 30
    difference_pct: 0.10
    ci95_low: -0.86
    ci95_high: 1.16
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 1
    difference_pct: 31.40
    ci95_low: 19.09
    ci95_high: 52.56
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 2
    difference_pct: 22.90
    ci95_low: 10.48
    ci95_high: 83.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 3
    difference_pct: 6.00
    ci95_low: 3.80
    ci95_high: 8.29
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 4
    difference_pct: 6.70
    ci95_low: 4.24
    ci95_high: 9.21
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 5
    difference_pct: 2.10
    ci95_low: -0.71
    ci95_high: 4.38
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 6
    difference_pct: 5.70
    ci95_low: 3.07
    ci95_high: 8.92
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 7
    difference_pct: 4.60
    ci95_low: 3.61
    ci95_high: 5.48
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 8
    difference_pct: 3.50
    ci95_low: 1.08
    ci95_high: 5.51
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 9
    difference_pct: 4.70
    ci95_low: 3.04
    ci95_high: 6.18
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 10
    difference_pct: 3.80
    ci95_low: 1.69
    ci95_high: 5.44
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 11
    difference_pct: 3.40
    ci95_low: 1.53
    ci95_high: 5.16
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 12
    difference_pct: 3.80
    ci95_low: 2.75
    ci95_high: 4.80
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 13
    difference_pct: 4.10
    ci95_low: 2.93
    ci95_high: 5.33
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 14
    difference_pct: 2.20
    ci95_low: 0.94
    ci95_high: 3.36
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 15
    difference_pct: 5.20
    ci95_low: 4.07
    ci95_high: 6.70
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 16
    difference_pct: 3.70
    ci95_low: 2.66
    ci95_high: 4.82
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 17
    difference_pct: 2.70
    ci95_low: 1.55
    ci95_high: 3.99
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 18
    difference_pct: 1.40
    ci95_low: 0.24
    ci95_high: 2.67
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 19
    difference_pct: 4.30
    ci95_low: 3.16
    ci95_high: 6.16
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 20
    difference_pct: 2.30
    ci95_low: 1.21
    ci95_high: 3.09
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 21
    difference_pct: 2.80
    ci95_low: 1.58
    ci95_high: 3.79
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 22
    difference_pct: 1.10
    ci95_low: 0.17
    ci95_high: 2.33
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 23
    difference_pct: 1.30
    ci95_low: 0.01
    ci95_high: 2.59
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 24
    difference_pct: -0.30
    ci95_low: -1.14
    ci95_high: 0.54
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 25
    difference_pct: -0.50
    ci95_low: -1.42
    ci95_high: 0.51
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 26
    difference_pct: 0.00
    ci95_low: -0.84
    ci95_high: 0.88
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 27
    difference_pct: 1.40
    ci95_low: 0.80
    ci95_high: 2.07
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 28
    difference_pct: 1.50
    ci95_low: 0.78
    ci95_high: 2.49
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 29
    difference_pct: 0.90
    ci95_low: -0.18
    ci95_high: 2.54
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 30
    difference_pct: 0.20
    ci95_low: -0.78
    ci95_high: 1.07
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 1
    difference_pct: -5.50
    ci95_low: -11.04
    ci95_high: 1.77
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 2
    difference_pct: 2.30
    ci95_low: -2.50
    ci95_high: 5.52
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 3
    difference_pct: 6.90
    ci95_low: 4.15
    ci95_high: 10.86
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 4
    difference_pct: 5.50
    ci95_low: -2.57
    ci95_high: 8.36
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 5
    difference_pct: 4.90
    ci95_low: 1.17
    ci95_high: 7.22
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 6
    difference_pct: 3.30
    ci95_low: -1.87
    ci95_high: 6.76
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 7
    difference_pct: 2.40
    ci95_low: -4.97
    ci95_high: 4.31
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 8
    difference_pct: 0.20
    ci95_low: -3.67
    ci95_high: 3.02
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 9
    difference_pct: 4.00
    ci95_low: 1.45
    ci95_high: 6.14
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 10
    difference_pct: 3.00
    ci95_low: -0.27
    ci95_high: 5.49
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 11
    difference_pct: 4.20
    ci95_low: 1.50
    ci95_high: 5.72
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 12
    difference_pct: 4.00
    ci95_low: 2.92
    ci95_high: 4.93
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 13
    difference_pct: 5.30
    ci95_low: 3.55
    ci95_high: 7.20
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 14
    difference_pct: 3.20
    ci95_low: 0.04
    ci95_high: 5.34
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 15
    difference_pct: 5.30
    ci95_low: 2.10
    ci95_high: 7.40
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 16
    difference_pct: 3.50
    ci95_low: 1.02
    ci95_high: 5.01
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 17
    difference_pct: 2.50
    ci95_low: 1.10
    ci95_high: 3.70
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 18
    difference_pct: 2.30
    ci95_low: 0.98
    ci95_high: 3.54
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 19
    difference_pct: 3.30
    ci95_low: -3.85
    ci95_high: 5.22
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 20
    difference_pct: 1.40
    ci95_low: -1.00
    ci95_high: 2.99
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 21
    difference_pct: 1.80
    ci95_low: 0.24
    ci95_high: 3.09
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 22
    difference_pct: -4.20
    ci95_low: -6.02
    ci95_high: -2.73
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 23
    difference_pct: -2.90
    ci95_low: -4.32
    ci95_high: -1.79
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 24
    difference_pct: -1.60
    ci95_low: -3.13
    ci95_high: 0.20
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 25
    difference_pct: -1.60
    ci95_low: -2.93
    ci95_high: -0.26
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 26
    difference_pct: -1.70
    ci95_low: -2.46
    ci95_high: -1.02
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 27
    difference_pct: 1.40
    ci95_low: 0.38
    ci95_high: 2.17
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 28
    difference_pct: -0.60
    ci95_low: -1.34
    ci95_high: 0.27
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 29
    difference_pct: -1.20
    ci95_low: -1.86
    ci95_high: -0.52
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 30
    difference_pct: -1.00
    ci95_low: -2.67
    ci95_high: 0.20
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 1
    difference_pct: 30.20
    ci95_low: 14.76
    ci95_high: 66.65
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 2
    difference_pct: 29.00
    ci95_low: 15.93
    ci95_high: 84.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 3
    difference_pct: 25.10
    ci95_low: 15.26
    ci95_high: 39.41
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 4
    difference_pct: 24.10
    ci95_low: 12.18
    ci95_high: 58.12
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 5
    difference_pct: 15.00
    ci95_low: 7.68
    ci95_high: 27.29
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 6
    difference_pct: 9.30
    ci95_low: 5.97
    ci95_high: 11.81
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 7
    difference_pct: 8.90
    ci95_low: 4.64
    ci95_high: 15.22
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 8
    difference_pct: 7.90
    ci95_low: 4.41
    ci95_high: 13.93
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 9
    difference_pct: 14.80
    ci95_low: 8.19
    ci95_high: 43.68
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 10
    difference_pct: 13.50
    ci95_low: 7.65
    ci95_high: 26.73
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 11
    difference_pct: 11.20
    ci95_low: 7.25
    ci95_high: 21.79
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 12
    difference_pct: 10.50
    ci95_low: 6.84
    ci95_high: 18.47
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 13
    difference_pct: 9.10
    ci95_low: 6.99
    ci95_high: 12.48
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 14
    difference_pct: 6.70
    ci95_low: 4.65
    ci95_high: 9.35
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 15
    difference_pct: 6.60
    ci95_low: 5.39
    ci95_high: 8.20
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 16
    difference_pct: 5.80
    ci95_low: 4.09
    ci95_high: 8.32
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 17
    difference_pct: 3.80
    ci95_low: 2.16
    ci95_high: 5.24
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 18
    difference_pct: 3.00
    ci95_low: 2.18
    ci95_high: 3.67
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 19
    difference_pct: 4.20
    ci95_low: 2.96
    ci95_high: 5.10
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 20
    difference_pct: 3.80
    ci95_low: 2.42
    ci95_high: 5.86
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 21
    difference_pct: 4.10
    ci95_low: 2.86
    ci95_high: 6.18
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 22
    difference_pct: 1.40
    ci95_low: -0.45
    ci95_high: 2.66
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 23
    difference_pct: -0.10
    ci95_low: -1.85
    ci95_high: 1.53
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 24
    difference_pct: -0.10
    ci95_low: -1.45
    ci95_high: 1.78
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 25
    difference_pct: 0.80
    ci95_low: -0.80
    ci95_high: 4.29
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 26
    difference_pct: -0.90
    ci95_low: -1.87
    ci95_high: 0.35
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 27
    difference_pct: 3.50
    ci95_low: 1.38
    ci95_high: 12.85
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 28
    difference_pct: 0.30
    ci95_low: -0.56
    ci95_high: 1.34
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 29
    difference_pct: 0.70
    ci95_low: 0.01
    ci95_high: 1.73
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 30
    difference_pct: 0.30
    ci95_low: -0.82
    ci95_high: 1.67
  - learner: esfq
    versus: nfq-augmented
    delay: 1
    difference_pct: -47.50
    ci95_low: -89.04
    ci95_high: -32.51
  - learner: esfq
    versus: nfq-augmented
    delay: 2
    difference_pct: -35.60
    ci95_low: -90.00
    ci95_high: -22.49
  - learner: esfq
    versus: nfq-augmented
    delay: 3
    difference_pct: -31.20
    ci95_low: -45.54
    ci95_high: -21.37
  - learner: esfq
    versus: nfq-augmented
    delay: 4
    difference_pct: -29.40
    ci95_low: -64.08
    ci95_high: -17.49
  - learner: esfq
    versus: nfq-augmented
    delay: 5
    difference_pct: -10.30
    ci95_low: -21.35
    ci95_high: -2.06
  - learner: esfq
    versus: nfq-augmented
    delay: 6
    difference_pct: -6.70
    ci95_low: -10.40
    ci95_high: -3.08
  - learner: esfq
    versus: nfq-augmented
    delay: 7
    difference_pct: -5.80
    ci95_low: -12.09
    ci95_high: -1.37
  - learner: esfq
    versus: nfq-augmented
    delay: 8
    difference_pct: -5.90
    ci95_low: -12.71
    ci95_high: -2.52
  - learner: esfq
    versus: nfq-augmented
    delay: 9
    difference_pct: -8.80
    ci95_low: -33.87
    ci95_high: -2.09
  - learner: esfq
    versus: nfq-augmented
    delay: 10
    difference_pct: -9.00
    ci95_low: -19.84
    ci95_high: -1.82
  - learner: esfq
    versus: nfq-augmented
    delay: 11
    difference_pct: -7.80
    ci95_low: -18.32
    ci95_high: -3.81
  - learner: esfq
    versus: nfq-augmented
    delay: 12
    difference_pct: -7.80
    ci95_low: -14.92
    ci95_high: -3.77
  - learner: esfq
    versus: nfq-augmented
    delay: 13
    difference_pct: -5.90
    ci95_low: -9.40
    ci95_high: -3.05
  - learner: esfq
    versus: nfq-augmented
    delay: 14
    difference_pct: -1.60
    ci95_low: -4.80
    ci95_high: 1.26
  - learner: esfq
    versus: nfq-augmented
    delay: 15
    difference_pct: -2.60
    ci95_low: -5.69
    ci95_high: -0.46
  - learner: esfq
    versus: nfq-augmented
    delay: 16
    difference_pct: -1.60
    ci95_low: -4.69
    ci95_high: 0.51
  - learner: esfq
    versus: nfq-augmented
    delay: 17
    difference_pct: -0.60
    ci95_low: -2.03
    ci95_high: 1.75
  - learner: esfq
    versus: nfq-augmented
    delay: 18
    difference_pct: -1.50
    ci95_low: -3.79
    ci95_high: 0.23
  - learner: esfq
    versus: nfq-augmented
    delay: 19
    difference_pct: 0.20
    ci95_low: -1.70
    ci95_high: 1.36
  - learner: esfq
    versus: nfq-augmented
    delay: 20
    difference_pct: -2.80
    ci95_low: -5.91
    ci95_high: -0.83
  - learner: esfq
    versus: nfq-augmented
    delay: 21
    difference_pct: -2.70
    ci95_low: -5.91
    ci95_high: -1.19
  - learner: esfq
    versus: nfq-augmented
    delay: 22
    difference_pct: -3.90
    ci95_low: -5.30
    ci95_high: -1.88
  - learner: esfq
    versus: nfq-augmented
    delay: 23
    difference_pct: -3.20
    ci95_low: -4.88
    ci95_high: -1.32
  - learner: esfq
    versus: nfq-augmented
    delay: 24
    difference_pct: -3.20
    ci95_low: -5.34
    ci95_high: -1.57
  - learner: esfq
    versus: nfq-augmented
    delay: 25
    difference_pct: -2.60
    ci95_low: -6.09
    ci95_high: -0.94
  - learner: esfq
    versus: nfq-augmented
    delay: 26
    difference_pct: -1.60
    ci95_low: -2.99
    ci95_high: -0.56
  - learner: esfq
    versus: nfq-augmented
    delay: 27
    difference_pct: -2.30
    ci95_low: -11.26
    ci95_high: -0.06
  - learner: esfq
    versus: nfq-augmented
    delay: 28
    difference_pct: -1.50
    ci95_low: -2.44
    ci95_high: -0.54
  - learner: esfq
    versus: nfq-augmented
    delay: 29
    difference_pct: -1.80
    ci95_low: -2.86
    ci95_high: -0.88
  - learner: esfq
    versus: nfq-augmented
    delay: 30
    difference_pct: -1.40
    ci95_low: -2.89
    ci95_high: -0.23
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 1
    difference_pct: -33.20
    ci95_low: -66.50
    ci95_high: -17.50
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 2
    difference_pct: -15.00
    ci95_low: -48.27
    ci95_high: -0.71
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 3
    difference_pct: -19.80
    ci95_low: -34.08
    ci95_high: -9.34
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 4
    difference_pct: -15.80
    ci95_low: -45.19
    ci95_high: -3.10
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 5
    difference_pct: -10.60
    ci95_low: -22.13
    ci95_high: -2.67
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 6
    difference_pct: -5.60
    ci95_low: -10.10
    ci95_high: -0.84
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 7
    difference_pct: -4.90
    ci95_low: -11.33
    ci95_high: 0.74
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 8
    difference_pct: -5.00
    ci95_low: -10.63
    ci95_high: -0.91
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 9
    difference_pct: -8.00
    ci95_low: -25.34
    ci95_high: -0.80
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 10
    difference_pct: -9.80
    ci95_low: -21.71
    ci95_high: -3.28
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 11
    difference_pct: -7.70
    ci95_low: -16.26
    ci95_high: -2.95
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 12
    difference_pct: -5.10
    ci95_low: -12.58
    ci95_high: -1.32
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 13
    difference_pct: -5.10
    ci95_low: -8.77
    ci95_high: -0.89
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 14
    difference_pct: -2.40
    ci95_low: -7.31
    ci95_high: 0.98
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 15
    difference_pct: -1.20
    ci95_low: -3.87
    ci95_high: 0.75
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 16
    difference_pct: -1.30
    ci95_low: -3.70
    ci95_high: 0.79
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 17
    difference_pct: -0.80
    ci95_low: -2.18
    ci95_high: 1.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 18
    difference_pct: -0.40
    ci95_low: -1.29
    ci95_high: 1.93
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 19
    difference_pct: -1.20
    ci95_low: -2.90
    ci95_high: 0.47
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 20
    difference_pct: -3.30
    ci95_low: -5.64
    ci95_high: -1.54
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 21
    difference_pct: -1.70
    ci95_low: -3.63
    ci95_high: -0.24
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 22
    difference_pct: -3.80
    ci95_low: -5.25
    ci95_high: -1.66
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 23
    difference_pct: -3.30
    ci95_low: -5.28
    ci95_high: -1.29
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 24
    difference_pct: -3.20
    ci95_low: -5.32
    ci95_high: -1.06
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 25
    difference_pct: -3.50
    ci95_low: -7.33
    ci95_high: -1.89
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 26
    difference_pct: -1.10
    ci95_low: -2.35
    ci95_high: -0.08
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 27
    difference_pct: -2.20
    ci95_low: -9.51
    ci95_high: 0.02
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 28
    difference_pct: -1.30
    ci95_low: -2.77
    ci95_high: 0.02
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 29
    difference_pct: -2.50
    ci95_low: -3.54
    ci95_high: -1.46
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 30
    difference_pct: -1.60
    ci95_low: -3.11
    ci95_high: -0.59
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 1
    difference_pct: -26.50
    ci95_low: -65.31
    ci95_high: -11.25
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 2
    difference_pct: -22.00
    ci95_low: -70.70
    ci95_high: -8.54
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 3
    difference_pct: -19.80
    ci95_low: -33.86
    ci95_high: -9.83
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 4
    difference_pct: -18.60
    ci95_low: -50.60
    ci95_high: -6.46
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 5
    difference_pct: -10.80
    ci95_low: -22.54
    ci95_high: -3.11
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 6
    difference_pct: -3.00
    ci95_low: -5.77
    ci95_high: 0.47
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 7
    difference_pct: -5.90
    ci95_low: -12.11
    ci95_high: -1.62
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 8
    difference_pct: -4.70
    ci95_low: -12.45
    ci95_high: -1.54
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 9
    difference_pct: -10.60
    ci95_low: -40.57
    ci95_high: -4.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 10
    difference_pct: -9.90
    ci95_low: -22.92
    ci95_high: -4.01
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 11
    difference_pct: -7.10
    ci95_low: -18.24
    ci95_high: -3.15
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 12
    difference_pct: -5.30
    ci95_low: -12.68
    ci95_high: -1.53
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 13
    difference_pct: -5.00
    ci95_low: -8.38
    ci95_high: -2.82
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 14
    difference_pct: -3.70
    ci95_low: -6.32
    ci95_high: -1.62
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 15
    difference_pct: -2.60
    ci95_low: -4.24
    ci95_high: -1.15
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 16
    difference_pct: -2.60
    ci95_low: -4.99
    ci95_high: -0.81
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 17
    difference_pct: -1.70
    ci95_low: -2.88
    ci95_high: -0.18
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 18
    difference_pct: 0.60
    ci95_low: -0.73
    ci95_high: 2.42
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 19
    difference_pct: 0.00
    ci95_low: -0.90
    ci95_high: 1.19
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 20
    difference_pct: -0.70
    ci95_low: -2.89
    ci95_high: 0.87
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 21
    difference_pct: -1.50
    ci95_low: -3.48
    ci95_high: -0.15
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 22
    difference_pct: -1.20
    ci95_low: -2.53
    ci95_high: 0.85
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 23
    difference_pct: 0.10
    ci95_low: -1.58
    ci95_high: 2.11
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 24
    difference_pct: -0.10
    ci95_low: -1.89
    ci95_high: 1.43
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 25
    difference_pct: -0.50
    ci95_low: -4.34
    ci95_high: 1.01
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 26
    difference_pct: 0.60
    ci95_low: -0.60
    ci95_high: 1.63
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 27
    difference_pct: -2.50
    ci95_low: -10.97
    ci95_high: -0.33
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 28
    difference_pct: 0.20
    ci95_low: -0.73
    ci95_high: 1.04
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 29
    difference_pct: -0.30
    ci95_low: -1.34
    ci95_high: 0.50
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 30
    difference_pct: -0.20
    ci95_low: -1.51
    ci95_high: 0.95
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 1
    difference_pct: 1.20
    ci95_low: -24.70
    ci95_high: 22.55
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 2
    difference_pct: -6.10
    ci95_low: -28.82
    ci95_high: 16.60
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 3
    difference_pct: -19.10
    ci95_low: -33.32
    ci95_high: -9.04
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 4
    difference_pct: -17.40
    ci95_low: -49.94
    ci95_high: -5.30
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 5
    difference_pct: -12.90
    ci95_low: -25.07
    ci95_high: -5.32
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 6
    difference_pct: -3.60
    ci95_low: -7.05
    ci95_high: 0.29
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 7
    difference_pct: -4.30
    ci95_low: -10.56
    ci95_high: 0.01
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 8
    difference_pct: -4.40
    ci95_low: -11.45
    ci95_high: -1.18
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 9
    difference_pct: -10.10
    ci95_low: -37.47
    ci95_high: -3.50
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 10
    difference_pct: -9.70
    ci95_low: -22.65
    ci95_high: -3.77
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 11
    difference_pct: -7.80
    ci95_low: -18.39
    ci95_high: -3.79
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 12
    difference_pct: -6.70
    ci95_low: -14.62
    ci95_high: -3.02
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 13
    difference_pct: -5.00
    ci95_low: -8.30
    ci95_high: -2.79
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 14
    difference_pct: -4.50
    ci95_low: -7.26
    ci95_high: -2.32
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 15
    difference_pct: -1.40
    ci95_low: -3.10
    ci95_high: 0.20
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 16
    difference_pct: -2.10
    ci95_low: -4.48
    ci95_high: -0.21
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 17
    difference_pct: -1.10
    ci95_low: -2.39
    ci95_high: 0.52
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 18
    difference_pct: -1.60
    ci95_low: -2.67
    ci95_high: -0.36
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 19
    difference_pct: 0.10
    ci95_low: -1.12
    ci95_high: 2.16
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 20
    difference_pct: -1.50
    ci95_low: -3.68
    ci95_high: -0.07
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 21
    difference_pct: -1.30
    ci95_low: -3.55
    ci95_high: -0.05
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 22
    difference_pct: -0.30
    ci95_low: -1.74
    ci95_high: 1.77
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 23
    difference_pct: 1.40
    ci95_low: -0.30
    ci95_high: 3.27
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 24
    difference_pct: -0.20
    ci95_low: -2.07
    ci95_high: 1.16
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 25
    difference_pct: -1.30
    ci95_low: -4.72
    ci95_high: 0.28
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 26
    difference_pct: 0.90
    ci95_low: -0.36
    ci95_high: 1.99
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 27
    difference_pct: -2.10
    ci95_low: -10.39
    ci95_high: 0.07
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 28
    difference_pct: 1.20
    ci95_low: 0.15
    ci95_high: 2.26
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 29
    difference_pct: 0.20
    ci95_low: -0.98
    ci95_high: 1.72
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 30
    difference_pct: -0.10
    ci95_low: -1.49
    ci95_high: 0.91
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 1
    difference_pct: -35.70
    ci95_low: -69.54
    ci95_high: -19.88
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 2
    difference_pct: -26.70
    ci95_low: -76.45
    ci95_high: -13.22
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 3
    difference_pct: -18.20
    ci95_low: -31.98
    ci95_high: -8.09
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 4
    difference_pct: -18.60
    ci95_low: -50.47
    ci95_high: -6.42
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 5
    difference_pct: -10.10
    ci95_low: -22.18
    ci95_high: -2.40
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 6
    difference_pct: -6.00
    ci95_low: -10.80
    ci95_high: -1.65
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 7
    difference_pct: -6.50
    ci95_low: -12.94
    ci95_high: -1.82
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 8
    difference_pct: -7.70
    ci95_low: -14.21
    ci95_high: -3.76
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 9
    difference_pct: -10.80
    ci95_low: -34.95
    ci95_high: -4.07
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 10
    difference_pct: -10.50
    ci95_low: -23.07
    ci95_high: -4.22
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 11
    difference_pct: -7.00
    ci95_low: -18.66
    ci95_high: -2.93
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 12
    difference_pct: -6.50
    ci95_low: -14.37
    ci95_high: -2.81
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 13
    difference_pct: -3.80
    ci95_low: -7.25
    ci95_high: -1.30
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 14
    difference_pct: -3.50
    ci95_low: -7.22
    ci95_high: -0.74
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 15
    difference_pct: -1.30
    ci95_low: -4.57
    ci95_high: 1.02
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 16
    difference_pct: -2.30
    ci95_low: -5.26
    ci95_high: -0.09
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 17
    difference_pct: -1.30
    ci95_low: -2.75
    ci95_high: 0.17
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 18
    difference_pct: -0.70
    ci95_low: -1.90
    ci95_high: 0.49
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 19
    difference_pct: -0.90
    ci95_low: -6.49
    ci95_high: 1.09
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 20
    difference_pct: -2.40
    ci95_low: -5.48
    ci95_high: -0.42
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 21
    difference_pct: -2.30
    ci95_low: -4.58
    ci95_high: -0.82
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 22
    difference_pct: -5.60
    ci95_low: -7.63
    ci95_high: -3.46
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 23
    difference_pct: -2.80
    ci95_low: -4.58
    ci95_high: -1.03
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 24
    difference_pct: -1.50
    ci95_low: -3.53
    ci95_high: 0.45
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 25
    difference_pct: -2.40
    ci95_low: -5.68
    ci95_high: -0.61
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 26
    difference_pct: -0.80
    ci95_low: -2.10
    ci95_high: 0.17
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 27
    difference_pct: -2.10
    ci95_low: -10.00
    ci95_high: 0.13
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 28
    difference_pct: -0.90
    ci95_low: -1.97
    ci95_high: 0.10
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 29
    difference_pct: -1.90
    ci95_low: -2.90
    ci95_high: -1.23
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 30
    difference_pct: -1.30
    ci95_low: -3.23
    ci95_high: 0.02
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 1
    difference_pct: -30.20
    ci95_low: -66.64
    ci95_high: -14.74
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 2
    difference_pct: -29.00
    ci95_low: -84.00
    ci95_high: -15.91
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 3
    difference_pct: -25.10
    ci95_low: -39.39
    ci95_high: -15.24
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 4
    difference_pct: -24.10
    ci95_low: -58.00
    ci95_high: -12.18
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 5
    difference_pct: -15.00
    ci95_low: -27.28
    ci95_high: -7.68
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 6
    difference_pct: -9.30
    ci95_low: -11.80
    ci95_high: -5.97
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 7
    difference_pct: -8.90
    ci95_low: -15.21
    ci95_high: -4.62
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 8
    difference_pct: -7.90
    ci95_low: -13.93
    ci95_high: -4.41
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 9
    difference_pct: -14.80
    ci95_low: -43.68
    ci95_high: -8.18
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 10
    difference_pct: -13.50
    ci95_low: -26.73
    ci95_high: -7.64
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 11
    difference_pct: -11.20
    ci95_low: -21.78
    ci95_high: -7.25
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 12
    difference_pct: -10.50
    ci95_low: -18.45
    ci95_high: -6.84
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 13
    difference_pct: -9.10
    ci95_low: -12.48
    ci95_high: -6.99
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 14
    difference_pct: -6.70
    ci95_low: -9.35
    ci95_high: -4.65
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 15
    difference_pct: -6.60
    ci95_low: -8.20
    ci95_high: -5.39
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 16
    difference_pct: -5.80
    ci95_low: -8.32
    ci95_high: -4.09
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 17
    difference_pct: -3.80
    ci95_low: -5.24
    ci95_high: -2.16
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 18
    difference_pct: -3.00
    ci95_low: -3.67
    ci95_high: -2.18
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 19
    difference_pct: -4.20
    ci95_low: -5.10
    ci95_high: -2.96
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 20
    difference_pct: -3.80
    ci95_low: -5.86
    ci95_high: -2.41
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 21
    difference_pct: -4.10
    ci95_low: -6.18
    ci95_high: -2.86
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 22
    difference_pct: -1.40
    ci95_low: -2.66
    ci95_high: 0.45
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 23
    difference_pct: 0.10
    ci95_low: -1.53
    ci95_high: 1.85
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 24
    difference_pct: 0.10
    ci95_low: -1.78
    ci95_high: 1.46
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 25
    difference_pct: -0.80
    ci95_low: -4.28
    ci95_high: 0.80
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 26
    difference_pct: 0.90
    ci95_low: -0.35
    ci95_high: 1.87
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 27
    difference_pct: -3.50
    ci95_low: -12.85
    ci95_high: -1.37
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 28
    difference_pct: -0.30
    ci95_low: -1.34
    ci95_high: 0.56
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 29
    difference_pct: -0.70
    ci95_low: -1.73
    ci95_high: -0.01
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 30
    difference_pct: -0.30
    ci95_low: -1.67
    ci95_high: 0.82
max_goal_reach:
  - learner: esfq
    delay: 1
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.10
    mean_over_episodes_and_seeds: 0.10
    mean_held_out_best: 1.44
    mean_held_out_last: 1.44
  - learner: esfq
    delay: 2
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.70
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.70
    mean_over_episodes_and_seeds: 0.70
    mean_held_out_best: 1.08
    mean_held_out_last: 1.08
  - learner: esfq
    delay: 3
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.53
    mean_final_over_seeds: 0.50
    mean_over_episodes_and_seeds: 0.50
    mean_held_out_best: 1.20
    mean_held_out_last: 1.20
  - learner: esfq
    delay: 4
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.80
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.80
    mean_over_episodes_and_seeds: 0.80
    mean_held_out_best: 1.02
    mean_held_out_last: 1.02
  - learner: esfq
    delay: 5
    seeds: 10
    max_over_seeds: 21.00
    mean_over_seeds: 11.70
    std_over_seeds: 6.24
    mean_final_over_seeds: 0.40
    mean_over_episodes_and_seeds: 0.69
    mean_held_out_best: 11.58
    mean_held_out_last: 1.86
  - learner: esfq
    delay: 6
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 8.30
    std_over_seeds: 3.92
    mean_final_over_seeds: 0.80
    mean_over_episodes_and_seeds: 0.93
    mean_held_out_best: 8.15
    mean_held_out_last: 2.16
  - learner: esfq
    delay: 7
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 9.30
    std_over_seeds: 2.16
    mean_final_over_seeds: 0.80
    mean_over_episodes_and_seeds: 1.07
    mean_held_out_best: 8.37
    mean_held_out_last: 2.22
  - learner: esfq
    delay: 8
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 8.50
    std_over_seeds: 2.37
    mean_final_over_seeds: 1.00
    mean_over_episodes_and_seeds: 1.00
    mean_held_out_best: 8.07
    mean_held_out_last: 2.12
  - learner: esfq
    delay: 9
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 10.90
    std_over_seeds: 2.33
    mean_final_over_seeds: 1.50
    mean_over_episodes_and_seeds: 1.38
    mean_held_out_best: 9.00
    mean_held_out_last: 2.75
  - learner: esfq
    delay: 10
    seeds: 10
    max_over_seeds: 25.00
    mean_over_seeds: 9.40
    std_over_seeds: 6.48
    mean_final_over_seeds: 0.90
    mean_over_episodes_and_seeds: 0.82
    mean_held_out_best: 8.01
    mean_held_out_last: 2.07
  - learner: esfq
    delay: 11
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 8.70
    std_over_seeds: 2.00
    mean_final_over_seeds: 1.50
    mean_over_episodes_and_seeds: 1.09
    mean_held_out_best: 7.15
    mean_held_out_last: 2.44
  - learner: esfq
    delay: 12
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 7.00
    std_over_seeds: 2.75
    mean_final_over_seeds: 0.60
    mean_over_episodes_and_seeds: 0.81
    mean_held_out_best: 5.76
    mean_held_out_last: 1.89
  - learner: esfq
    delay: 13
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 7.80
    std_over_seeds: 3.08
    mean_final_over_seeds: 0.60
    mean_over_episodes_and_seeds: 1.28
    mean_held_out_best: 6.58
    mean_held_out_last: 1.84
  - learner: esfq
    delay: 14
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 11.00
    std_over_seeds: 3.06
    mean_final_over_seeds: 0.60
    mean_over_episodes_and_seeds: 1.13
    mean_held_out_best: 7.17
    mean_held_out_last: 2.18
  - learner: esfq
    delay: 15
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 9.70
    std_over_seeds: 3.06
    mean_final_over_seeds: 0.40
    mean_over_episodes_and_seeds: 1.21
    mean_held_out_best: 6.02
    mean_held_out_last: 1.93
  - learner: esfq
    delay: 16
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 10.90
    std_over_seeds: 2.51
    mean_final_over_seeds: 2.30
    mean_over_episodes_and_seeds: 2.81
    mean_held_out_best: 6.43
    mean_held_out_last: 3.06
  - learner: esfq
    delay: 17
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 12.00
    std_over_seeds: 1.89
    mean_final_over_seeds: 3.40
    mean_over_episodes_and_seeds: 3.58
    mean_held_out_best: 6.70
    mean_held_out_last: 4.06
  - learner: esfq
    delay: 18
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 10.70
    std_over_seeds: 2.67
    mean_final_over_seeds: 2.50
    mean_over_episodes_and_seeds: 2.99
    mean_held_out_best: 6.12
    mean_held_out_last: 2.87
  - learner: esfq
    delay: 19
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 13.20
    std_over_seeds: 1.87
    mean_final_over_seeds: 2.20
    mean_over_episodes_and_seeds: 3.28
    mean_held_out_best: 5.74
    mean_held_out_last: 2.57
  - learner: esfq
    delay: 20
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 11.00
    std_over_seeds: 2.54
    mean_final_over_seeds: 3.10
    mean_over_episodes_and_seeds: 3.89
    mean_held_out_best: 6.10
    mean_held_out_last: 3.07
  - learner: esfq
    delay: 21
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 11.30
    std_over_seeds: 2.16
    mean_final_over_seeds: 5.00
    mean_over_episodes_and_seeds: 4.59
    mean_held_out_best: 6.07
    mean_held_out_last: 4.21
  - learner: esfq
    delay: 22
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 10.80
    std_over_seeds: 1.23
    mean_final_over_seeds: 4.60
    mean_over_episodes_and_seeds: 5.01
    mean_held_out_best: 6.09
    mean_held_out_last: 4.15
  - learner: esfq
    delay: 23
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 9.20
    std_over_seeds: 1.48
    mean_final_over_seeds: 6.10
    mean_over_episodes_and_seeds: 5.88
    mean_held_out_best: 6.66
    mean_held_out_last: 4.55
  - learner: esfq
    delay: 24
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 7.50
    std_over_seeds: 1.78
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 4.16
    mean_held_out_best: 5.88
    mean_held_out_last: 5.11
  - learner: esfq
    delay: 25
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 7.60
    std_over_seeds: 1.35
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 3.86
    mean_held_out_best: 5.70
    mean_held_out_last: 4.33
  - learner: esfq
    delay: 26
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 6.40
    std_over_seeds: 1.07
    mean_final_over_seeds: 3.70
    mean_over_episodes_and_seeds: 3.75
    mean_held_out_best: 3.68
    mean_held_out_last: 4.27
  - learner: esfq
    delay: 27
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 6.60
    std_over_seeds: 1.07
    mean_final_over_seeds: 2.30
    mean_over_episodes_and_seeds: 2.54
    mean_held_out_best: 3.28
    mean_held_out_last: 2.47
  - learner: esfq
    delay: 28
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 6.40
    std_over_seeds: 0.70
    mean_final_over_seeds: 5.20
    mean_over_episodes_and_seeds: 4.72
    mean_held_out_best: 2.75
    mean_held_out_last: 2.66
  - learner: esfq
    delay: 29
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 4.80
    std_over_seeds: 1.14
    mean_final_over_seeds: 1.90
    mean_over_episodes_and_seeds: 2.08
    mean_held_out_best: 3.24
    mean_held_out_last: 2.29
  - learner: esfq
    delay: 30
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 4.30
    std_over_seeds: 1.25
    mean_final_over_seeds: 1.20
    mean_over_episodes_and_seeds: 1.39
    mean_held_out_best: 1.84
    mean_held_out_last: 1.60
  - learner: esfq-action-feedback
    delay: 1
    seeds: 10
    max_over_seeds: 29.00
    mean_over_seeds: 14.40
    std_over_seeds: 7.60
    mean_final_over_seeds: 0.70
    mean_over_episodes_and_seeds: 0.96
    mean_held_out_best: 14.25
    mean_held_out_last: 1.74
  - learner: esfq-action-feedback
    delay: 2
    seeds: 10
    max_over_seeds: 46.00
    mean_over_seeds: 21.30
    std_over_seeds: 10.54
    mean_final_over_seeds: 2.10
    mean_over_episodes_and_seeds: 2.41
    mean_held_out_best: 20.14
    mean_held_out_last: 3.33
  - learner: esfq-action-feedback
    delay: 3
    seeds: 10
    max_over_seeds: 19.00
    mean_over_seeds: 11.90
    std_over_seeds: 5.38
    mean_final_over_seeds: 0.80
    mean_over_episodes_and_seeds: 0.98
    mean_held_out_best: 10.69
    mean_held_out_last: 2.22
  - learner: esfq-action-feedback
    delay: 4
    seeds: 10
    max_over_seeds: 25.00
    mean_over_seeds: 14.40
    std_over_seeds: 7.63
    mean_final_over_seeds: 1.30
    mean_over_episodes_and_seeds: 1.26
    mean_held_out_best: 14.48
    mean_held_out_last: 2.52
  - learner: esfq-action-feedback
    delay: 5
    seeds: 10
    max_over_seeds: 18.00
    mean_over_seeds: 11.40
    std_over_seeds: 4.74
    mean_final_over_seeds: 0.80
    mean_over_episodes_and_seeds: 1.24
    mean_held_out_best: 11.55
    mean_held_out_last: 2.16
  - learner: esfq-action-feedback
    delay: 6
    seeds: 10
    max_over_seeds: 20.00
    mean_over_seeds: 9.40
    std_over_seeds: 5.66
    mean_final_over_seeds: 1.50
    mean_over_episodes_and_seeds: 1.50
    mean_held_out_best: 8.87
    mean_held_out_last: 2.76
  - learner: esfq-action-feedback
    delay: 7
    seeds: 10
    max_over_seeds: 21.00
    mean_over_seeds: 10.20
    std_over_seeds: 5.71
    mean_final_over_seeds: 2.50
    mean_over_episodes_and_seeds: 1.78
    mean_held_out_best: 9.37
    mean_held_out_last: 3.48
  - learner: esfq-action-feedback
    delay: 8
    seeds: 10
    max_over_seeds: 17.00
    mean_over_seeds: 9.40
    std_over_seeds: 4.01
    mean_final_over_seeds: 1.00
    mean_over_episodes_and_seeds: 1.27
    mean_held_out_best: 8.99
    mean_held_out_last: 2.12
  - learner: esfq-action-feedback
    delay: 9
    seeds: 10
    max_over_seeds: 20.00
    mean_over_seeds: 11.70
    std_over_seeds: 4.90
    mean_final_over_seeds: 1.10
    mean_over_episodes_and_seeds: 1.74
    mean_held_out_best: 11.10
    mean_held_out_last: 1.84
  - learner: esfq-action-feedback
    delay: 10
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 8.60
    std_over_seeds: 4.55
    mean_final_over_seeds: 1.40
    mean_over_episodes_and_seeds: 1.29
    mean_held_out_best: 8.88
    mean_held_out_last: 2.21
  - learner: esfq-action-feedback
    delay: 11
    seeds: 10
    max_over_seeds: 17.00
    mean_over_seeds: 8.80
    std_over_seeds: 4.21
    mean_final_over_seeds: 1.30
    mean_over_episodes_and_seeds: 1.56
    mean_held_out_best: 8.64
    mean_held_out_last: 2.25
  - learner: esfq-action-feedback
    delay: 12
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 9.70
    std_over_seeds: 1.95
    mean_final_over_seeds: 0.20
    mean_over_episodes_and_seeds: 0.85
    mean_held_out_best: 8.29
    mean_held_out_last: 1.40
  - learner: esfq-action-feedback
    delay: 13
    seeds: 10
    max_over_seeds: 17.00
    mean_over_seeds: 8.60
    std_over_seeds: 4.67
    mean_final_over_seeds: 1.00
    mean_over_episodes_and_seeds: 1.45
    mean_held_out_best: 7.61
    mean_held_out_last: 2.18
  - learner: esfq-action-feedback
    delay: 14
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 10.20
    std_over_seeds: 4.89
    mean_final_over_seeds: 0.90
    mean_over_episodes_and_seeds: 1.33
    mean_held_out_best: 7.01
    mean_held_out_last: 2.28
  - learner: esfq-action-feedback
    delay: 15
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 11.10
    std_over_seeds: 2.77
    mean_final_over_seeds: 1.20
    mean_over_episodes_and_seeds: 1.96
    mean_held_out_best: 7.78
    mean_held_out_last: 2.14
  - learner: esfq-action-feedback
    delay: 16
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 11.20
    std_over_seeds: 1.93
    mean_final_over_seeds: 3.70
    mean_over_episodes_and_seeds: 3.25
    mean_held_out_best: 6.55
    mean_held_out_last: 3.12
  - learner: esfq-action-feedback
    delay: 17
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 11.80
    std_over_seeds: 1.40
    mean_final_over_seeds: 3.60
    mean_over_episodes_and_seeds: 3.25
    mean_held_out_best: 6.67
    mean_held_out_last: 2.73
  - learner: esfq-action-feedback
    delay: 18
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 11.80
    std_over_seeds: 1.62
    mean_final_over_seeds: 2.50
    mean_over_episodes_and_seeds: 3.07
    mean_held_out_best: 6.37
    mean_held_out_last: 2.66
  - learner: esfq-action-feedback
    delay: 19
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 11.80
    std_over_seeds: 2.15
    mean_final_over_seeds: 3.30
    mean_over_episodes_and_seeds: 3.94
    mean_held_out_best: 5.60
    mean_held_out_last: 2.77
  - learner: esfq-action-feedback
    delay: 20
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 10.50
    std_over_seeds: 2.01
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.96
    mean_held_out_best: 6.03
    mean_held_out_last: 3.33
  - learner: esfq-action-feedback
    delay: 21
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 12.30
    std_over_seeds: 1.64
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 4.35
    mean_held_out_best: 6.89
    mean_held_out_last: 3.76
  - learner: esfq-action-feedback
    delay: 22
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 10.90
    std_over_seeds: 1.45
    mean_final_over_seeds: 4.60
    mean_over_episodes_and_seeds: 4.97
    mean_held_out_best: 6.15
    mean_held_out_last: 4.49
  - learner: esfq-action-feedback
    delay: 23
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 9.10
    std_over_seeds: 2.02
    mean_final_over_seeds: 5.60
    mean_over_episodes_and_seeds: 5.65
    mean_held_out_best: 5.75
    mean_held_out_last: 4.75
  - learner: esfq-action-feedback
    delay: 24
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 7.50
    std_over_seeds: 2.42
    mean_final_over_seeds: 4.10
    mean_over_episodes_and_seeds: 4.01
    mean_held_out_best: 5.32
    mean_held_out_last: 5.16
  - learner: esfq-action-feedback
    delay: 25
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 6.70
    std_over_seeds: 1.25
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 3.96
    mean_held_out_best: 4.98
    mean_held_out_last: 4.38
  - learner: esfq-action-feedback
    delay: 26
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 6.90
    std_over_seeds: 0.88
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 3.86
    mean_held_out_best: 4.72
    mean_held_out_last: 4.04
  - learner: esfq-action-feedback
    delay: 27
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 6.70
    std_over_seeds: 1.25
    mean_final_over_seeds: 2.00
    mean_over_episodes_and_seeds: 2.51
    mean_held_out_best: 3.51
    mean_held_out_last: 2.52
  - learner: esfq-action-feedback
    delay: 28
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 6.60
    std_over_seeds: 1.71
    mean_final_over_seeds: 4.60
    mean_over_episodes_and_seeds: 3.53
    mean_held_out_best: 2.77
    mean_held_out_last: 2.46
  - learner: esfq-action-feedback
    delay: 29
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 4.10
    std_over_seeds: 1.20
    mean_final_over_seeds: 2.60
    mean_over_episodes_and_seeds: 2.41
    mean_held_out_best: 2.96
    mean_held_out_last: 2.46
  - learner: esfq-action-feedback
    delay: 30
    seeds: 10
    max_over_seeds: 5.00
    mean_over_seeds: 4.10
    std_over_seeds: 0.88
    mean_final_over_seeds: 1.30
    mean_over_episodes_and_seeds: 1.22
    mean_held_out_best: 2.25
    mean_held_out_last: 2.01
  - learner: esfq-extended
    delay: 1
    seeds: 10
    max_over_seeds: 27.00
    mean_over_seeds: 21.10
    std_over_seeds: 4.25
    mean_final_over_seeds: 2.50
    mean_over_episodes_and_seeds: 2.71
    mean_held_out_best: 20.53
    mean_held_out_last: 3.89
  - learner: esfq-extended
    delay: 2
    seeds: 10
    max_over_seeds: 25.00
    mean_over_seeds: 14.30
    std_over_seeds: 5.36
    mean_final_over_seeds: 2.10
    mean_over_episodes_and_seeds: 2.37
    mean_held_out_best: 13.18
    mean_held_out_last: 2.63
  - learner: esfq-extended
    delay: 3
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 11.90
    std_over_seeds: 2.28
    mean_final_over_seeds: 1.40
    mean_over_episodes_and_seeds: 1.97
    mean_held_out_best: 11.52
    mean_held_out_last: 2.10
  - learner: esfq-extended
    delay: 4
    seeds: 10
    max_over_seeds: 17.00
    mean_over_seeds: 11.60
    std_over_seeds: 4.12
    mean_final_over_seeds: 0.70
    mean_over_episodes_and_seeds: 1.73
    mean_held_out_best: 11.44
    mean_held_out_last: 1.97
  - learner: esfq-extended
    delay: 5
    seeds: 10
    max_over_seeds: 19.00
    mean_over_seeds: 11.20
    std_over_seeds: 3.97
    mean_final_over_seeds: 0.40
    mean_over_episodes_and_seeds: 1.47
    mean_held_out_best: 9.76
    mean_held_out_last: 1.93
  - learner: esfq-extended
    delay: 6
    seeds: 10
    max_over_seeds: 17.00
    mean_over_seeds: 12.00
    std_over_seeds: 2.26
    mean_final_over_seeds: 1.80
    mean_over_episodes_and_seeds: 1.98
    mean_held_out_best: 11.11
    mean_held_out_last: 2.66
  - learner: esfq-extended
    delay: 7
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 9.20
    std_over_seeds: 1.23
    mean_final_over_seeds: 1.00
    mean_over_episodes_and_seeds: 1.83
    mean_held_out_best: 7.76
    mean_held_out_last: 2.05
  - learner: esfq-extended
    delay: 8
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 9.70
    std_over_seeds: 1.25
    mean_final_over_seeds: 2.40
    mean_over_episodes_and_seeds: 1.93
    mean_held_out_best: 7.37
    mean_held_out_last: 2.49
  - learner: esfq-extended
    delay: 9
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 9.10
    std_over_seeds: 1.20
    mean_final_over_seeds: 2.90
    mean_over_episodes_and_seeds: 2.00
    mean_held_out_best: 6.91
    mean_held_out_last: 3.43
  - learner: esfq-extended
    delay: 10
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 8.50
    std_over_seeds: 1.72
    mean_final_over_seeds: 1.90
    mean_over_episodes_and_seeds: 2.06
    mean_held_out_best: 6.45
    mean_held_out_last: 2.35
  - learner: esfq-extended
    delay: 11
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 9.40
    std_over_seeds: 1.51
    mean_final_over_seeds: 1.80
    mean_over_episodes_and_seeds: 2.00
    mean_held_out_best: 6.36
    mean_held_out_last: 2.77
  - learner: esfq-extended
    delay: 12
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 9.50
    std_over_seeds: 1.96
    mean_final_over_seeds: 2.80
    mean_over_episodes_and_seeds: 1.60
    mean_held_out_best: 6.80
    mean_held_out_last: 3.69
  - learner: esfq-extended
    delay: 13
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 8.70
    std_over_seeds: 1.34
    mean_final_over_seeds: 2.30
    mean_over_episodes_and_seeds: 2.28
    mean_held_out_best: 5.99
    mean_held_out_last: 2.40
  - learner: esfq-extended
    delay: 14
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 8.90
    std_over_seeds: 0.99
    mean_final_over_seeds: 3.20
    mean_over_episodes_and_seeds: 2.74
    mean_held_out_best: 5.92
    mean_held_out_last: 3.19
  - learner: esfq-extended
    delay: 15
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 9.70
    std_over_seeds: 1.34
    mean_final_over_seeds: 3.40
    mean_over_episodes_and_seeds: 2.81
    mean_held_out_best: 6.50
    mean_held_out_last: 3.03
  - learner: esfq-extended
    delay: 16
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 9.90
    std_over_seeds: 1.20
    mean_final_over_seeds: 1.90
    mean_over_episodes_and_seeds: 3.36
    mean_held_out_best: 6.08
    mean_held_out_last: 2.62
  - learner: esfq-extended
    delay: 17
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 10.90
    std_over_seeds: 0.74
    mean_final_over_seeds: 3.90
    mean_over_episodes_and_seeds: 3.39
    mean_held_out_best: 5.76
    mean_held_out_last: 3.59
  - learner: esfq-extended
    delay: 18
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 12.80
    std_over_seeds: 2.04
    mean_final_over_seeds: 1.90
    mean_over_episodes_and_seeds: 4.27
    mean_held_out_best: 6.70
    mean_held_out_last: 2.51
  - learner: esfq-extended
    delay: 19
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 13.00
    std_over_seeds: 0.94
    mean_final_over_seeds: 3.40
    mean_over_episodes_and_seeds: 4.63
    mean_held_out_best: 6.20
    mean_held_out_last: 2.50
  - learner: esfq-extended
    delay: 20
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 13.10
    std_over_seeds: 1.45
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 4.64
    mean_held_out_best: 6.67
    mean_held_out_last: 2.94
  - learner: esfq-extended
    delay: 21
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 12.50
    std_over_seeds: 1.27
    mean_final_over_seeds: 4.10
    mean_over_episodes_and_seeds: 4.66
    mean_held_out_best: 7.28
    mean_held_out_last: 4.23
  - learner: esfq-extended
    delay: 22
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 13.50
    std_over_seeds: 1.08
    mean_final_over_seeds: 5.30
    mean_over_episodes_and_seeds: 5.26
    mean_held_out_best: 7.87
    mean_held_out_last: 4.71
  - learner: esfq-extended
    delay: 23
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 12.50
    std_over_seeds: 1.65
    mean_final_over_seeds: 5.70
    mean_over_episodes_and_seeds: 5.21
    mean_held_out_best: 7.61
    mean_held_out_last: 4.60
  - learner: esfq-extended
    delay: 24
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 10.60
    std_over_seeds: 1.26
    mean_final_over_seeds: 4.70
    mean_over_episodes_and_seeds: 4.17
    mean_held_out_best: 8.06
    mean_held_out_last: 4.80
  - learner: esfq-extended
    delay: 25
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 9.70
    std_over_seeds: 0.67
    mean_final_over_seeds: 2.60
    mean_over_episodes_and_seeds: 3.76
    mean_held_out_best: 8.04
    mean_held_out_last: 2.81
  - learner: esfq-extended
    delay: 26
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 8.60
    std_over_seeds: 0.84
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 3.65
    mean_held_out_best: 6.64
    mean_held_out_last: 4.37
  - learner: esfq-extended
    delay: 27
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 6.40
    std_over_seeds: 0.70
    mean_final_over_seeds: 2.30
    mean_over_episodes_and_seeds: 2.48
    mean_held_out_best: 4.23
    mean_held_out_last: 3.04
  - learner: esfq-extended
    delay: 28
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 8.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 3.45
    mean_held_out_best: 3.09
    mean_held_out_last: 2.68
  - learner: esfq-extended
    delay: 29
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 6.30
    std_over_seeds: 0.95
    mean_final_over_seeds: 2.60
    mean_over_episodes_and_seeds: 2.05
    mean_held_out_best: 3.38
    mean_held_out_last: 2.17
  - learner: esfq-extended
    delay: 30
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 5.50
    std_over_seeds: 1.08
    mean_final_over_seeds: 2.00
    mean_over_episodes_and_seeds: 1.17
    mean_held_out_best: 2.45
    mean_held_out_last: 1.99
  - learner: esfq-extended-action-feedback
    delay: 1
    seeds: 10
    max_over_seeds: 97.00
    mean_over_seeds: 48.80
    std_over_seeds: 21.22
    mean_final_over_seeds: 14.70
    mean_over_episodes_and_seeds: 7.08
    mean_held_out_best: 47.69
    mean_held_out_last: 14.13
  - learner: esfq-extended-action-feedback
    delay: 2
    seeds: 10
    max_over_seeds: 89.00
    mean_over_seeds: 30.20
    std_over_seeds: 24.52
    mean_final_over_seeds: 10.40
    mean_over_episodes_and_seeds: 4.48
    mean_held_out_best: 28.22
    mean_held_out_last: 10.75
  - learner: esfq-extended-action-feedback
    delay: 3
    seeds: 10
    max_over_seeds: 18.00
    mean_over_seeds: 12.60
    std_over_seeds: 3.03
    mean_final_over_seeds: 1.20
    mean_over_episodes_and_seeds: 1.78
    mean_held_out_best: 11.08
    mean_held_out_last: 1.67
  - learner: esfq-extended-action-feedback
    delay: 4
    seeds: 10
    max_over_seeds: 17.00
    mean_over_seeds: 12.80
    std_over_seeds: 3.08
    mean_final_over_seeds: 2.20
    mean_over_episodes_and_seeds: 1.92
    mean_held_out_best: 10.49
    mean_held_out_last: 3.20
  - learner: esfq-extended-action-feedback
    delay: 5
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 9.10
    std_over_seeds: 3.18
    mean_final_over_seeds: 0.80
    mean_over_episodes_and_seeds: 1.44
    mean_held_out_best: 8.18
    mean_held_out_last: 1.83
  - learner: esfq-extended-action-feedback
    delay: 6
    seeds: 10
    max_over_seeds: 17.00
    mean_over_seeds: 11.40
    std_over_seeds: 3.92
    mean_final_over_seeds: 1.00
    mean_over_episodes_and_seeds: 1.68
    mean_held_out_best: 10.46
    mean_held_out_last: 2.14
  - learner: esfq-extended-action-feedback
    delay: 7
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 10.80
    std_over_seeds: 0.92
    mean_final_over_seeds: 1.60
    mean_over_episodes_and_seeds: 1.67
    mean_held_out_best: 8.99
    mean_held_out_last: 2.52
  - learner: esfq-extended-action-feedback
    delay: 8
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 10.00
    std_over_seeds: 1.70
    mean_final_over_seeds: 1.60
    mean_over_episodes_and_seeds: 1.55
    mean_held_out_best: 8.00
    mean_held_out_last: 2.76
  - learner: esfq-extended-action-feedback
    delay: 9
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 9.60
    std_over_seeds: 1.84
    mean_final_over_seeds: 2.20
    mean_over_episodes_and_seeds: 1.99
    mean_held_out_best: 7.59
    mean_held_out_last: 2.98
  - learner: esfq-extended-action-feedback
    delay: 10
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 8.70
    std_over_seeds: 2.26
    mean_final_over_seeds: 0.60
    mean_over_episodes_and_seeds: 1.96
    mean_held_out_best: 6.62
    mean_held_out_last: 1.63
  - learner: esfq-extended-action-feedback
    delay: 11
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 8.70
    std_over_seeds: 1.89
    mean_final_over_seeds: 1.10
    mean_over_episodes_and_seeds: 1.68
    mean_held_out_best: 5.95
    mean_held_out_last: 1.49
  - learner: esfq-extended-action-feedback
    delay: 12
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 8.10
    std_over_seeds: 1.20
    mean_final_over_seeds: 1.90
    mean_over_episodes_and_seeds: 1.79
    mean_held_out_best: 5.69
    mean_held_out_last: 2.57
  - learner: esfq-extended-action-feedback
    delay: 13
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 8.70
    std_over_seeds: 1.49
    mean_final_over_seeds: 1.20
    mean_over_episodes_and_seeds: 1.81
    mean_held_out_best: 6.29
    mean_held_out_last: 1.85
  - learner: esfq-extended-action-feedback
    delay: 14
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 8.10
    std_over_seeds: 1.45
    mean_final_over_seeds: 2.10
    mean_over_episodes_and_seeds: 2.22
    mean_held_out_best: 5.30
    mean_held_out_last: 2.39
  - learner: esfq-extended-action-feedback
    delay: 15
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 10.90
    std_over_seeds: 1.66
    mean_final_over_seeds: 3.70
    mean_over_episodes_and_seeds: 2.66
    mean_held_out_best: 6.54
    mean_held_out_last: 2.86
  - learner: esfq-extended-action-feedback
    delay: 16
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 10.40
    std_over_seeds: 1.43
    mean_final_over_seeds: 3.30
    mean_over_episodes_and_seeds: 3.39
    mean_held_out_best: 5.69
    mean_held_out_last: 2.35
  - learner: esfq-extended-action-feedback
    delay: 17
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 11.50
    std_over_seeds: 1.18
    mean_final_over_seeds: 2.50
    mean_over_episodes_and_seeds: 3.85
    mean_held_out_best: 6.30
    mean_held_out_last: 2.45
  - learner: esfq-extended-action-feedback
    delay: 18
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 10.60
    std_over_seeds: 1.58
    mean_final_over_seeds: 2.70
    mean_over_episodes_and_seeds: 4.02
    mean_held_out_best: 5.50
    mean_held_out_last: 3.14
  - learner: esfq-extended-action-feedback
    delay: 19
    seeds: 10
    max_over_seeds: 17.00
    mean_over_seeds: 13.10
    std_over_seeds: 1.79
    mean_final_over_seeds: 3.60
    mean_over_episodes_and_seeds: 4.55
    mean_held_out_best: 6.44
    mean_held_out_last: 2.99
  - learner: esfq-extended-action-feedback
    delay: 20
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 12.30
    std_over_seeds: 1.06
    mean_final_over_seeds: 4.40
    mean_over_episodes_and_seeds: 4.73
    mean_held_out_best: 6.49
    mean_held_out_last: 3.53
  - learner: esfq-extended-action-feedback
    delay: 21
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 12.70
    std_over_seeds: 1.16
    mean_final_over_seeds: 4.40
    mean_over_episodes_and_seeds: 4.83
    mean_held_out_best: 7.25
    mean_held_out_last: 3.89
  - learner: esfq-extended-action-feedback
    delay: 22
    seeds: 10
    max_over_seeds: 17.00
    mean_over_seeds: 14.40
    std_over_seeds: 1.35
    mean_final_over_seeds: 6.80
    mean_over_episodes_and_seeds: 5.36
    mean_held_out_best: 8.10
    mean_held_out_last: 4.67
  - learner: esfq-extended-action-feedback
    delay: 23
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 13.80
    std_over_seeds: 1.55
    mean_final_over_seeds: 5.40
    mean_over_episodes_and_seeds: 5.65
    mean_held_out_best: 9.03
    mean_held_out_last: 4.84
  - learner: esfq-extended-action-feedback
    delay: 24
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 10.50
    std_over_seeds: 0.97
    mean_final_over_seeds: 3.80
    mean_over_episodes_and_seeds: 4.09
    mean_held_out_best: 9.15
    mean_held_out_last: 5.01
  - learner: esfq-extended-action-feedback
    delay: 25
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 8.90
    std_over_seeds: 0.99
    mean_final_over_seeds: 3.80
    mean_over_episodes_and_seeds: 3.82
    mean_held_out_best: 7.23
    mean_held_out_last: 4.35
  - learner: esfq-extended-action-feedback
    delay: 26
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 8.90
    std_over_seeds: 1.10
    mean_final_over_seeds: 3.90
    mean_over_episodes_and_seeds: 3.64
    mean_held_out_best: 6.85
    mean_held_out_last: 3.95
  - learner: esfq-extended-action-feedback
    delay: 27
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 6.80
    std_over_seeds: 0.79
    mean_final_over_seeds: 2.90
    mean_over_episodes_and_seeds: 2.49
    mean_held_out_best: 5.03
    mean_held_out_last: 2.82
  - learner: esfq-extended-action-feedback
    delay: 28
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 9.10
    std_over_seeds: 0.99
    mean_final_over_seeds: 3.20
    mean_over_episodes_and_seeds: 3.33
    mean_held_out_best: 4.06
    mean_held_out_last: 2.84
  - learner: esfq-extended-action-feedback
    delay: 29
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 6.80
    std_over_seeds: 1.69
    mean_final_over_seeds: 2.10
    mean_over_episodes_and_seeds: 2.23
    mean_held_out_best: 3.67
    mean_held_out_last: 2.16
  - learner: esfq-extended-action-feedback
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 5.60
    std_over_seeds: 0.84
    mean_final_over_seeds: 1.10
    mean_over_episodes_and_seeds: 1.37
    mean_held_out_best: 3.01
    mean_held_out_last: 1.79
  - learner: esfq-washout-1
    delay: 1
    seeds: 10
    max_over_seeds: 28.00
    mean_over_seeds: 11.90
    std_over_seeds: 7.55
    mean_final_over_seeds: 2.00
    mean_over_episodes_and_seeds: 2.10
    mean_held_out_best: 12.34
    mean_held_out_last: 2.94
  - learner: esfq-washout-1
    delay: 2
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 9.60
    std_over_seeds: 5.25
    mean_final_over_seeds: 1.10
    mean_over_episodes_and_seeds: 1.15
    mean_held_out_best: 9.02
    mean_held_out_last: 2.59
  - learner: esfq-washout-1
    delay: 3
    seeds: 10
    max_over_seeds: 21.00
    mean_over_seeds: 13.50
    std_over_seeds: 4.28
    mean_final_over_seeds: 0.20
    mean_over_episodes_and_seeds: 0.72
    mean_held_out_best: 13.24
    mean_held_out_last: 1.38
  - learner: esfq-washout-1
    delay: 4
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 11.60
    std_over_seeds: 4.95
    mean_final_over_seeds: 0.60
    mean_over_episodes_and_seeds: 1.24
    mean_held_out_best: 10.48
    mean_held_out_last: 1.74
  - learner: esfq-washout-1
    delay: 5
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 11.90
    std_over_seeds: 3.78
    mean_final_over_seeds: 0.10
    mean_over_episodes_and_seeds: 0.48
    mean_held_out_best: 10.01
    mean_held_out_last: 1.44
  - learner: esfq-washout-1
    delay: 6
    seeds: 10
    max_over_seeds: 18.00
    mean_over_seeds: 9.00
    std_over_seeds: 5.56
    mean_final_over_seeds: 1.70
    mean_over_episodes_and_seeds: 1.41
    mean_held_out_best: 8.68
    mean_held_out_last: 3.11
  - learner: esfq-washout-1
    delay: 7
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 8.60
    std_over_seeds: 3.63
    mean_final_over_seeds: 2.10
    mean_over_episodes_and_seeds: 1.96
    mean_held_out_best: 7.69
    mean_held_out_last: 3.27
  - learner: esfq-washout-1
    delay: 8
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 6.70
    std_over_seeds: 4.00
    mean_final_over_seeds: 0.40
    mean_over_episodes_and_seeds: 0.79
    mean_held_out_best: 6.78
    mean_held_out_last: 1.87
  - learner: esfq-washout-1
    delay: 9
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 8.90
    std_over_seeds: 3.07
    mean_final_over_seeds: 1.20
    mean_over_episodes_and_seeds: 1.14
    mean_held_out_best: 8.96
    mean_held_out_last: 2.57
  - learner: esfq-washout-1
    delay: 10
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 7.90
    std_over_seeds: 3.81
    mean_final_over_seeds: 0.60
    mean_over_episodes_and_seeds: 0.70
    mean_held_out_best: 7.22
    mean_held_out_last: 1.68
  - learner: esfq-washout-1
    delay: 11
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 9.50
    std_over_seeds: 2.07
    mean_final_over_seeds: 0.50
    mean_over_episodes_and_seeds: 1.03
    mean_held_out_best: 7.87
    mean_held_out_last: 1.76
  - learner: esfq-washout-1
    delay: 12
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 8.30
    std_over_seeds: 1.16
    mean_final_over_seeds: 1.70
    mean_over_episodes_and_seeds: 1.63
    mean_held_out_best: 7.43
    mean_held_out_last: 2.57
  - learner: esfq-washout-1
    delay: 13
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 9.90
    std_over_seeds: 2.38
    mean_final_over_seeds: 3.10
    mean_over_episodes_and_seeds: 1.88
    mean_held_out_best: 7.19
    mean_held_out_last: 3.65
  - learner: esfq-washout-1
    delay: 14
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 9.10
    std_over_seeds: 3.38
    mean_final_over_seeds: 1.20
    mean_over_episodes_and_seeds: 1.64
    mean_held_out_best: 6.77
    mean_held_out_last: 2.12
  - learner: esfq-washout-1
    delay: 15
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 11.00
    std_over_seeds: 3.56
    mean_final_over_seeds: 2.00
    mean_over_episodes_and_seeds: 2.01
    mean_held_out_best: 6.68
    mean_held_out_last: 2.51
  - learner: esfq-washout-1
    delay: 16
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 10.20
    std_over_seeds: 2.57
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.26
    mean_held_out_best: 6.73
    mean_held_out_last: 3.16
  - learner: esfq-washout-1
    delay: 17
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 11.30
    std_over_seeds: 1.34
    mean_final_over_seeds: 3.60
    mean_over_episodes_and_seeds: 3.46
    mean_held_out_best: 6.62
    mean_held_out_last: 3.37
  - learner: esfq-washout-1
    delay: 18
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 11.50
    std_over_seeds: 1.72
    mean_final_over_seeds: 2.00
    mean_over_episodes_and_seeds: 2.81
    mean_held_out_best: 6.03
    mean_held_out_last: 3.35
  - learner: esfq-washout-1
    delay: 19
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 12.10
    std_over_seeds: 3.84
    mean_final_over_seeds: 2.90
    mean_over_episodes_and_seeds: 3.55
    mean_held_out_best: 5.91
    mean_held_out_last: 2.85
  - learner: esfq-washout-1
    delay: 20
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 11.40
    std_over_seeds: 2.72
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 4.60
    mean_held_out_best: 6.90
    mean_held_out_last: 3.57
  - learner: esfq-washout-1
    delay: 21
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 11.70
    std_over_seeds: 1.77
    mean_final_over_seeds: 3.00
    mean_over_episodes_and_seeds: 4.01
    mean_held_out_best: 6.74
    mean_held_out_last: 3.60
  - learner: esfq-washout-1
    delay: 22
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 9.10
    std_over_seeds: 2.33
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 4.25
    mean_held_out_best: 5.07
    mean_held_out_last: 4.25
  - learner: esfq-washout-1
    delay: 23
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 9.60
    std_over_seeds: 1.51
    mean_final_over_seeds: 6.10
    mean_over_episodes_and_seeds: 5.44
    mean_held_out_best: 6.12
    mean_held_out_last: 4.67
  - learner: esfq-washout-1
    delay: 24
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 9.20
    std_over_seeds: 2.20
    mean_final_over_seeds: 4.30
    mean_over_episodes_and_seeds: 3.83
    mean_held_out_best: 5.72
    mean_held_out_last: 5.37
  - learner: esfq-washout-1
    delay: 25
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 7.80
    std_over_seeds: 1.69
    mean_final_over_seeds: 3.70
    mean_over_episodes_and_seeds: 3.86
    mean_held_out_best: 5.92
    mean_held_out_last: 4.18
  - learner: esfq-washout-1
    delay: 26
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.20
    std_over_seeds: 0.79
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 3.63
    mean_held_out_best: 4.51
    mean_held_out_last: 3.85
  - learner: esfq-washout-1
    delay: 27
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 6.80
    std_over_seeds: 1.14
    mean_final_over_seeds: 2.20
    mean_over_episodes_and_seeds: 2.29
    mean_held_out_best: 3.67
    mean_held_out_last: 2.89
  - learner: esfq-washout-1
    delay: 28
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.94
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 3.61
    mean_held_out_best: 2.76
    mean_held_out_last: 2.30
  - learner: esfq-washout-1
    delay: 29
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 4.70
    std_over_seeds: 0.67
    mean_final_over_seeds: 2.20
    mean_over_episodes_and_seeds: 2.26
    mean_held_out_best: 2.76
    mean_held_out_last: 2.04
  - learner: esfq-washout-1
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 4.40
    std_over_seeds: 1.71
    mean_final_over_seeds: 1.10
    mean_over_episodes_and_seeds: 1.24
    mean_held_out_best: 2.37
    mean_held_out_last: 1.78
  - learner: nfq-augmented
    delay: 1
    seeds: 10
    max_over_seeds: 100.00
    mean_over_seeds: 47.60
    std_over_seeds: 27.48
    mean_final_over_seeds: 8.30
    mean_over_episodes_and_seeds: 9.24
    mean_held_out_best: 44.66
    mean_held_out_last: 9.72
  - learner: nfq-augmented
    delay: 2
    seeds: 10
    max_over_seeds: 90.00
    mean_over_seeds: 36.30
    std_over_seeds: 25.07
    mean_final_over_seeds: 6.10
    mean_over_episodes_and_seeds: 7.73
    mean_held_out_best: 34.00
    mean_held_out_last: 7.10
  - learner: nfq-augmented
    delay: 3
    seeds: 10
    max_over_seeds: 59.00
    mean_over_seeds: 31.70
    std_over_seeds: 15.76
    mean_final_over_seeds: 13.10
    mean_over_episodes_and_seeds: 6.04
    mean_held_out_best: 29.95
    mean_held_out_last: 13.78
  - learner: nfq-augmented
    delay: 4
    seeds: 10
    max_over_seeds: 94.00
    mean_over_seeds: 30.20
    std_over_seeds: 24.53
    mean_final_over_seeds: 3.10
    mean_over_episodes_and_seeds: 4.84
    mean_held_out_best: 27.34
    mean_held_out_last: 4.28
  - learner: nfq-augmented
    delay: 5
    seeds: 10
    max_over_seeds: 46.00
    mean_over_seeds: 22.00
    std_over_seeds: 12.32
    mean_final_over_seeds: 6.20
    mean_over_episodes_and_seeds: 3.68
    mean_held_out_best: 18.78
    mean_held_out_last: 6.13
  - learner: nfq-augmented
    delay: 6
    seeds: 10
    max_over_seeds: 20.00
    mean_over_seeds: 15.00
    std_over_seeds: 3.89
    mean_final_over_seeds: 4.80
    mean_over_episodes_and_seeds: 3.30
    mean_held_out_best: 13.64
    mean_held_out_last: 5.60
  - learner: nfq-augmented
    delay: 7
    seeds: 10
    max_over_seeds: 28.00
    mean_over_seeds: 15.10
    std_over_seeds: 6.84
    mean_final_over_seeds: 2.70
    mean_over_episodes_and_seeds: 2.65
    mean_held_out_best: 12.47
    mean_held_out_last: 4.15
  - learner: nfq-augmented
    delay: 8
    seeds: 10
    max_over_seeds: 28.00
    mean_over_seeds: 14.40
    std_over_seeds: 5.74
    mean_final_over_seeds: 3.40
    mean_over_episodes_and_seeds: 2.28
    mean_held_out_best: 13.10
    mean_held_out_last: 4.60
  - learner: nfq-augmented
    delay: 9
    seeds: 10
    max_over_seeds: 53.00
    mean_over_seeds: 19.70
    std_over_seeds: 13.24
    mean_final_over_seeds: 5.60
    mean_over_episodes_and_seeds: 3.48
    mean_held_out_best: 17.04
    mean_held_out_last: 6.44
  - learner: nfq-augmented
    delay: 10
    seeds: 10
    max_over_seeds: 46.00
    mean_over_seeds: 18.40
    std_over_seeds: 11.21
    mean_final_over_seeds: 5.00
    mean_over_episodes_and_seeds: 3.35
    mean_held_out_best: 15.52
    mean_held_out_last: 6.96
  - learner: nfq-augmented
    delay: 11
    seeds: 10
    max_over_seeds: 37.00
    mean_over_seeds: 16.50
    std_over_seeds: 7.92
    mean_final_over_seeds: 4.10
    mean_over_episodes_and_seeds: 3.02
    mean_held_out_best: 11.92
    mean_held_out_last: 5.56
  - learner: nfq-augmented
    delay: 12
    seeds: 10
    max_over_seeds: 31.00
    mean_over_seeds: 14.80
    std_over_seeds: 6.86
    mean_final_over_seeds: 2.90
    mean_over_episodes_and_seeds: 3.24
    mean_held_out_best: 12.37
    mean_held_out_last: 3.43
  - learner: nfq-augmented
    delay: 13
    seeds: 10
    max_over_seeds: 22.00
    mean_over_seeds: 13.70
    std_over_seeds: 3.59
    mean_final_over_seeds: 4.30
    mean_over_episodes_and_seeds: 2.72
    mean_held_out_best: 10.62
    mean_held_out_last: 3.97
  - learner: nfq-augmented
    delay: 14
    seeds: 10
    max_over_seeds: 20.00
    mean_over_seeds: 12.60
    std_over_seeds: 3.34
    mean_final_over_seeds: 2.10
    mean_over_episodes_and_seeds: 3.57
    mean_held_out_best: 8.18
    mean_held_out_last: 2.91
  - learner: nfq-augmented
    delay: 15
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 12.30
    std_over_seeds: 1.83
    mean_final_over_seeds: 3.80
    mean_over_episodes_and_seeds: 3.66
    mean_held_out_best: 7.49
    mean_held_out_last: 2.95
  - learner: nfq-augmented
    delay: 16
    seeds: 10
    max_over_seeds: 17.00
    mean_over_seeds: 12.50
    std_over_seeds: 2.68
    mean_final_over_seeds: 2.90
    mean_over_episodes_and_seeds: 3.78
    mean_held_out_best: 6.20
    mean_held_out_last: 2.88
  - learner: nfq-augmented
    delay: 17
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 12.60
    std_over_seeds: 1.78
    mean_final_over_seeds: 5.00
    mean_over_episodes_and_seeds: 4.13
    mean_held_out_best: 7.21
    mean_held_out_last: 3.85
  - learner: nfq-augmented
    delay: 18
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 12.20
    std_over_seeds: 0.63
    mean_final_over_seeds: 3.20
    mean_over_episodes_and_seeds: 4.98
    mean_held_out_best: 6.03
    mean_held_out_last: 2.68
  - learner: nfq-augmented
    delay: 19
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 13.00
    std_over_seeds: 1.25
    mean_final_over_seeds: 4.80
    mean_over_episodes_and_seeds: 5.04
    mean_held_out_best: 7.59
    mean_held_out_last: 3.10
  - learner: nfq-augmented
    delay: 20
    seeds: 10
    max_over_seeds: 19.00
    mean_over_seeds: 13.80
    std_over_seeds: 2.30
    mean_final_over_seeds: 4.90
    mean_over_episodes_and_seeds: 5.42
    mean_held_out_best: 8.24
    mean_held_out_last: 3.83
  - learner: nfq-augmented
    delay: 21
    seeds: 10
    max_over_seeds: 18.00
    mean_over_seeds: 14.00
    std_over_seeds: 1.94
    mean_final_over_seeds: 6.60
    mean_over_episodes_and_seeds: 4.85
    mean_held_out_best: 9.72
    mean_held_out_last: 6.18
  - learner: nfq-augmented
    delay: 22
    seeds: 10
    max_over_seeds: 18.00
    mean_over_seeds: 14.70
    std_over_seeds: 2.11
    mean_final_over_seeds: 6.00
    mean_over_episodes_and_seeds: 5.98
    mean_held_out_best: 9.07
    mean_held_out_last: 5.07
  - learner: nfq-augmented
    delay: 23
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 12.40
    std_over_seeds: 2.17
    mean_final_over_seeds: 5.30
    mean_over_episodes_and_seeds: 5.21
    mean_held_out_best: 8.50
    mean_held_out_last: 4.29
  - learner: nfq-augmented
    delay: 24
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 10.70
    std_over_seeds: 2.06
    mean_final_over_seeds: 4.30
    mean_over_episodes_and_seeds: 4.07
    mean_held_out_best: 7.42
    mean_held_out_last: 4.75
  - learner: nfq-augmented
    delay: 25
    seeds: 10
    max_over_seeds: 18.00
    mean_over_seeds: 10.20
    std_over_seeds: 2.97
    mean_final_over_seeds: 5.40
    mean_over_episodes_and_seeds: 3.76
    mean_held_out_best: 8.94
    mean_held_out_last: 6.62
  - learner: nfq-augmented
    delay: 26
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 8.00
    std_over_seeds: 1.41
    mean_final_over_seeds: 4.30
    mean_over_episodes_and_seeds: 3.26
    mean_held_out_best: 6.02
    mean_held_out_last: 4.20
  - learner: nfq-augmented
    delay: 27
    seeds: 10
    max_over_seeds: 22.00
    mean_over_seeds: 8.90
    std_over_seeds: 4.72
    mean_final_over_seeds: 3.30
    mean_over_episodes_and_seeds: 2.96
    mean_held_out_best: 5.51
    mean_held_out_last: 2.92
  - learner: nfq-augmented
    delay: 28
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 7.90
    std_over_seeds: 1.20
    mean_final_over_seeds: 3.20
    mean_over_episodes_and_seeds: 2.91
    mean_held_out_best: 3.52
    mean_held_out_last: 2.39
  - learner: nfq-augmented
    delay: 29
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 6.60
    std_over_seeds: 0.97
    mean_final_over_seeds: 2.60
    mean_over_episodes_and_seeds: 2.19
    mean_held_out_best: 3.60
    mean_held_out_last: 2.67
  - learner: nfq-augmented
    delay: 30
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 5.70
    std_over_seeds: 1.49
    mean_final_over_seeds: 1.50
    mean_over_episodes_and_seeds: 1.31
    mean_held_out_best: 2.75
    mean_held_out_last: 2.01
  - learner: nfq-delay-line
    delay: 1
    seeds: 10
    max_over_seeds: 25.00
    mean_over_seeds: 17.40
    std_over_seeds: 5.27
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 3.60
    mean_held_out_best: 14.61
    mean_held_out_last: 5.45
  - learner: nfq-delay-line
    delay: 2
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 7.30
    std_over_seeds: 1.34
    mean_final_over_seeds: 1.70
    mean_over_episodes_and_seeds: 2.01
    mean_held_out_best: 5.57
    mean_held_out_last: 2.49
  - learner: nfq-delay-line
    delay: 3
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 6.60
    std_over_seeds: 1.26
    mean_final_over_seeds: 2.10
    mean_over_episodes_and_seeds: 1.91
    mean_held_out_best: 5.01
    mean_held_out_last: 2.70
  - learner: nfq-delay-line
    delay: 4
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 6.10
    std_over_seeds: 1.85
    mean_final_over_seeds: 1.50
    mean_over_episodes_and_seeds: 1.68
    mean_held_out_best: 4.07
    mean_held_out_last: 2.61
  - learner: nfq-delay-line
    delay: 5
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 7.00
    std_over_seeds: 1.70
    mean_final_over_seeds: 2.00
    mean_over_episodes_and_seeds: 1.92
    mean_held_out_best: 4.15
    mean_held_out_last: 2.86
  - learner: nfq-delay-line
    delay: 6
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 5.70
    std_over_seeds: 1.16
    mean_final_over_seeds: 1.10
    mean_over_episodes_and_seeds: 1.42
    mean_held_out_best: 3.44
    mean_held_out_last: 2.00
  - learner: nfq-delay-line
    delay: 7
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 6.20
    std_over_seeds: 1.03
    mean_final_over_seeds: 1.80
    mean_over_episodes_and_seeds: 1.59
    mean_held_out_best: 3.33
    mean_held_out_last: 2.42
  - learner: nfq-delay-line
    delay: 8
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 6.50
    std_over_seeds: 2.76
    mean_final_over_seeds: 0.90
    mean_over_episodes_and_seeds: 1.43
    mean_held_out_best: 3.82
    mean_held_out_last: 1.84
  - learner: nfq-delay-line
    delay: 9
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 4.90
    std_over_seeds: 1.37
    mean_final_over_seeds: 1.50
    mean_over_episodes_and_seeds: 1.32
    mean_held_out_best: 2.82
    mean_held_out_last: 1.91
  - learner: nfq-delay-line
    delay: 10
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 4.90
    std_over_seeds: 1.37
    mean_final_over_seeds: 1.20
    mean_over_episodes_and_seeds: 1.33
    mean_held_out_best: 2.44
    mean_held_out_last: 2.30
  - learner: nfq-delay-line
    delay: 11
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 5.30
    std_over_seeds: 1.89
    mean_final_over_seeds: 1.40
    mean_over_episodes_and_seeds: 1.12
    mean_held_out_best: 2.64
    mean_held_out_last: 1.94
  - learner: nfq-delay-line
    delay: 12
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 4.30
    std_over_seeds: 0.95
    mean_final_over_seeds: 1.00
    mean_over_episodes_and_seeds: 0.93
    mean_held_out_best: 2.08
    mean_held_out_last: 1.91
  - learner: nfq-delay-line
    delay: 13
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 4.60
    std_over_seeds: 0.97
    mean_final_over_seeds: 1.80
    mean_over_episodes_and_seeds: 1.35
    mean_held_out_best: 2.34
    mean_held_out_last: 1.75
  - learner: nfq-delay-line
    delay: 14
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 5.90
    std_over_seeds: 0.99
    mean_final_over_seeds: 1.70
    mean_over_episodes_and_seeds: 1.80
    mean_held_out_best: 2.60
    mean_held_out_last: 2.19
  - learner: nfq-delay-line
    delay: 15
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 5.70
    std_over_seeds: 0.67
    mean_final_over_seeds: 2.10
    mean_over_episodes_and_seeds: 1.94
    mean_held_out_best: 2.34
    mean_held_out_last: 1.77
  - learner: nfq-delay-line
    delay: 16
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 6.70
    std_over_seeds: 0.67
    mean_final_over_seeds: 2.90
    mean_over_episodes_and_seeds: 2.86
    mean_held_out_best: 3.11
    mean_held_out_last: 1.97
  - learner: nfq-delay-line
    delay: 17
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 8.80
    std_over_seeds: 1.40
    mean_final_over_seeds: 3.20
    mean_over_episodes_and_seeds: 3.98
    mean_held_out_best: 4.35
    mean_held_out_last: 2.54
  - learner: nfq-delay-line
    delay: 18
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 9.20
    std_over_seeds: 0.92
    mean_final_over_seeds: 3.40
    mean_over_episodes_and_seeds: 3.59
    mean_held_out_best: 3.55
    mean_held_out_last: 2.43
  - learner: nfq-delay-line
    delay: 19
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 8.80
    std_over_seeds: 0.92
    mean_final_over_seeds: 3.80
    mean_over_episodes_and_seeds: 4.03
    mean_held_out_best: 3.48
    mean_held_out_last: 2.58
  - learner: nfq-delay-line
    delay: 20
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 10.00
    std_over_seeds: 0.82
    mean_final_over_seeds: 4.90
    mean_over_episodes_and_seeds: 5.12
    mean_held_out_best: 4.66
    mean_held_out_last: 2.88
  - learner: nfq-delay-line
    delay: 21
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 9.90
    std_over_seeds: 1.10
    mean_final_over_seeds: 3.70
    mean_over_episodes_and_seeds: 4.67
    mean_held_out_best: 5.39
    mean_held_out_last: 2.75
  - learner: nfq-delay-line
    delay: 22
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 13.30
    std_over_seeds: 0.67
    mean_final_over_seeds: 7.80
    mean_over_episodes_and_seeds: 6.27
    mean_held_out_best: 6.48
    mean_held_out_last: 4.55
  - learner: nfq-delay-line
    delay: 23
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 12.50
    std_over_seeds: 1.18
    mean_final_over_seeds: 6.40
    mean_over_episodes_and_seeds: 6.00
    mean_held_out_best: 7.14
    mean_held_out_last: 4.51
  - learner: nfq-delay-line
    delay: 24
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 10.80
    std_over_seeds: 0.79
    mean_final_over_seeds: 5.00
    mean_over_episodes_and_seeds: 5.04
    mean_held_out_best: 7.43
    mean_held_out_last: 5.17
  - learner: nfq-delay-line
    delay: 25
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 9.40
    std_over_seeds: 1.07
    mean_final_over_seeds: 4.30
    mean_over_episodes_and_seeds: 4.27
    mean_held_out_best: 7.70
    mean_held_out_last: 4.30
  - learner: nfq-delay-line
    delay: 26
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 8.90
    std_over_seeds: 0.74
    mean_final_over_seeds: 2.40
    mean_over_episodes_and_seeds: 3.85
    mean_held_out_best: 7.18
    mean_held_out_last: 2.90
  - learner: nfq-delay-line
    delay: 27
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 5.40
    std_over_seeds: 0.52
    mean_final_over_seeds: 1.60
    mean_over_episodes_and_seeds: 2.33
    mean_held_out_best: 4.32
    mean_held_out_last: 2.71
  - learner: nfq-delay-line
    delay: 28
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.60
    std_over_seeds: 0.70
    mean_final_over_seeds: 2.60
    mean_over_episodes_and_seeds: 3.29
    mean_held_out_best: 3.59
    mean_held_out_last: 2.00
  - learner: nfq-delay-line
    delay: 29
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 5.90
    std_over_seeds: 0.74
    mean_final_over_seeds: 2.00
    mean_over_episodes_and_seeds: 2.07
    mean_held_out_best: 3.99
    mean_held_out_last: 2.69
  - learner: nfq-delay-line
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 5.40
    std_over_seeds: 1.07
    mean_final_over_seeds: 1.80
    mean_over_episodes_and_seeds: 1.52
    mean_held_out_best: 2.62
    mean_held_out_last: 2.07
