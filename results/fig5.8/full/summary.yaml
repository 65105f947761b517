# fig5.8 (full profile): the numbers its figure shows; floats to 2 decimals
target: fig5.8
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
  - delay: 28
    plant: cartpole
    reachable_pct: 0.00
    oracle_beam_pct: 0.00
    oracle_bang_bang_pct: 0.00
  - delay: 29
    plant: cartpole
    reachable_pct: 0.00
    oracle_beam_pct: 0.00
    oracle_bang_bang_pct: 0.00
  - delay: 30
    plant: cartpole
    reachable_pct: 0.00
    oracle_beam_pct: 0.00
    oracle_bang_bang_pct: 0.00
floors:
  - delay: 0
    constant_low_pct: 7.00
    constant_high_pct: 0.00
    random_pct: 4.00
    null_pct: 0.00
    best_floor_pct: 7.00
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
  - delay: 28
    constant_low_pct: 0.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 0.00
  - delay: 29
    constant_low_pct: 0.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 0.00
  - delay: 30
    constant_low_pct: 0.00
    constant_high_pct: 0.00
    random_pct: 0.00
    null_pct: 0.00
    best_floor_pct: 0.00
bootstrap_means:
  - learner: esfq
    delay: 0
    seeds: 10
    mean_max_goal_reach_pct: 9.90
    ci95_low: 6.06
    ci95_high: 15.30
  - learner: esfq
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 8.50
    ci95_low: 6.26
    ci95_high: 9.64
  - learner: esfq
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 6.00
    ci95_low: 5.00
    ci95_high: 8.31
  - learner: esfq
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 6.20
    ci95_low: 4.95
    ci95_high: 7.14
  - learner: esfq
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 4.40
    ci95_low: 3.54
    ci95_high: 5.27
  - learner: esfq
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 3.90
    ci95_low: 3.41
    ci95_high: 4.75
  - learner: esfq
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 3.70
    ci95_low: 3.18
    ci95_high: 4.38
  - learner: esfq
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 2.90
    ci95_low: 2.00
    ci95_high: 3.00
  - learner: esfq
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 1.30
    ci95_low: 1.02
    ci95_high: 2.00
  - learner: esfq
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 1.30
    ci95_low: 1.02
    ci95_high: 2.00
  - learner: esfq
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 0.50
    ci95_low: 0.12
    ci95_high: 0.88
  - learner: esfq
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: esfq
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: esfq
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 0.90
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 0.70
    ci95_low: 0.00
    ci95_high: 0.98
  - learner: esfq
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 0.80
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 0.10
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    delay: 0
    seeds: 10
    mean_max_goal_reach_pct: 12.00
    ci95_low: 8.97
    ci95_high: 22.02
  - learner: esfq-action-feedback
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 9.80
    ci95_low: 7.24
    ci95_high: 12.31
  - learner: esfq-action-feedback
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 7.10
    ci95_low: 5.15
    ci95_high: 8.49
  - learner: esfq-action-feedback
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 6.30
    ci95_low: 5.25
    ci95_high: 7.87
  - learner: esfq-action-feedback
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 5.10
    ci95_low: 3.93
    ci95_high: 6.40
  - learner: esfq-action-feedback
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 3.50
    ci95_low: 3.12
    ci95_high: 3.88
  - learner: esfq-action-feedback
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 3.90
    ci95_low: 3.27
    ci95_high: 4.56
  - learner: esfq-action-feedback
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 3.20
    ci95_low: 3.00
    ci95_high: 4.00
  - learner: esfq-action-feedback
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 1.00
    ci95_low: 0.71
    ci95_high: 1.29
  - learner: esfq-action-feedback
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 1.20
    ci95_low: 1.00
    ci95_high: 2.00
  - learner: esfq-action-feedback
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 0.90
    ci95_low: 0.00
    ci95_high: 1.23
  - learner: esfq-action-feedback
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 0.90
    ci95_low: 0.00
    ci95_high: 1.23
  - learner: esfq-action-feedback
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 0.90
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-action-feedback
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 0.20
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-action-feedback
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 0.40
    ci95_low: 0.08
    ci95_high: 0.89
  - learner: esfq-action-feedback
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 0.10
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-action-feedback
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 0.20
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-action-feedback
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 0.20
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-action-feedback
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 0.30
    ci95_low: 0.02
    ci95_high: 1.00
  - learner: esfq-action-feedback
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 0.60
    ci95_low: 0.11
    ci95_high: 0.92
  - learner: esfq-action-feedback
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 0.50
    ci95_low: 0.12
    ci95_high: 0.88
  - learner: esfq-action-feedback
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 0.20
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-action-feedback
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    delay: 0
    seeds: 10
    mean_max_goal_reach_pct: 44.10
    ci95_low: 26.14
    ci95_high: 63.74
  - learner: esfq-extended
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 12.90
    ci95_low: 11.23
    ci95_high: 14.64
  - learner: esfq-extended
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 7.90
    ci95_low: 7.13
    ci95_high: 9.50
  - learner: esfq-extended
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 8.00
    ci95_low: 7.36
    ci95_high: 8.92
  - learner: esfq-extended
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 5.70
    ci95_low: 4.95
    ci95_high: 6.35
  - learner: esfq-extended
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 5.70
    ci95_low: 4.72
    ci95_high: 6.20
  - learner: esfq-extended
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 4.90
    ci95_low: 4.00
    ci95_high: 5.23
  - learner: esfq-extended
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 3.40
    ci95_low: 3.08
    ci95_high: 3.89
  - learner: esfq-extended
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 2.30
    ci95_low: 2.00
    ci95_high: 4.00
  - learner: esfq-extended
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 1.90
    ci95_low: 1.00
    ci95_high: 2.00
  - learner: esfq-extended
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 0.90
    ci95_low: 0.00
    ci95_high: 1.23
  - learner: esfq-extended
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 1.50
    ci95_low: 1.12
    ci95_high: 1.88
  - learner: esfq-extended
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: esfq-extended
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 0.90
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-extended
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 0.80
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-extended
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 0.10
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-extended
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 0.40
    ci95_low: 0.08
    ci95_high: 0.89
  - learner: esfq-extended
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 0.40
    ci95_low: 0.08
    ci95_high: 0.89
  - learner: esfq-extended
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 0.30
    ci95_low: 0.02
    ci95_high: 1.00
  - learner: esfq-extended
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: esfq-extended
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 0.90
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-extended
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 0.70
    ci95_low: 0.00
    ci95_high: 0.98
  - learner: esfq-extended
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    delay: 0
    seeds: 10
    mean_max_goal_reach_pct: 46.40
    ci95_low: 32.52
    ci95_high: 71.21
  - learner: esfq-extended-action-feedback
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 43.40
    ci95_low: 25.33
    ci95_high: 79.99
  - learner: esfq-extended-action-feedback
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 14.40
    ci95_low: 9.61
    ci95_high: 24.43
  - learner: esfq-extended-action-feedback
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 8.90
    ci95_low: 7.94
    ci95_high: 10.20
  - learner: esfq-extended-action-feedback
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 6.80
    ci95_low: 5.99
    ci95_high: 8.16
  - learner: esfq-extended-action-feedback
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 5.40
    ci95_low: 4.29
    ci95_high: 6.37
  - learner: esfq-extended-action-feedback
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 5.30
    ci95_low: 4.45
    ci95_high: 5.97
  - learner: esfq-extended-action-feedback
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 4.00
    ci95_low: 4.00
    ci95_high: 4.00
  - learner: esfq-extended-action-feedback
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 2.00
    ci95_low: 1.71
    ci95_high: 2.29
  - learner: esfq-extended-action-feedback
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 2.10
    ci95_low: 2.00
    ci95_high: 3.00
  - learner: esfq-extended-action-feedback
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 1.10
    ci95_low: 0.77
    ci95_high: 2.00
  - learner: esfq-extended-action-feedback
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 1.40
    ci95_low: 0.74
    ci95_high: 1.82
  - learner: esfq-extended-action-feedback
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: esfq-extended-action-feedback
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 0.90
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-extended-action-feedback
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 0.90
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-extended-action-feedback
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 0.50
    ci95_low: 0.12
    ci95_high: 0.88
  - learner: esfq-extended-action-feedback
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 0.60
    ci95_low: 0.11
    ci95_high: 0.92
  - learner: esfq-extended-action-feedback
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 0.20
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-extended-action-feedback
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 0.50
    ci95_low: 0.12
    ci95_high: 0.88
  - learner: esfq-extended-action-feedback
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: esfq-extended-action-feedback
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 0.60
    ci95_low: 0.11
    ci95_high: 0.92
  - learner: esfq-extended-action-feedback
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 0.60
    ci95_low: 0.11
    ci95_high: 0.92
  - learner: esfq-extended-action-feedback
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    delay: 0
    seeds: 10
    mean_max_goal_reach_pct: 12.20
    ci95_low: 7.00
    ci95_high: 51.00
  - learner: esfq-searched
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 7.60
    ci95_low: 5.63
    ci95_high: 16.00
  - learner: esfq-searched
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 5.40
    ci95_low: 4.42
    ci95_high: 8.30
  - learner: esfq-searched
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 5.40
    ci95_low: 4.45
    ci95_high: 6.79
  - learner: esfq-searched
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 2.60
    ci95_low: 2.11
    ci95_high: 3.93
  - learner: esfq-searched
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 3.60
    ci95_low: 3.13
    ci95_high: 5.13
  - learner: esfq-searched
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 5.30
    ci95_low: 4.44
    ci95_high: 5.97
  - learner: esfq-searched
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 3.70
    ci95_low: 3.00
    ci95_high: 3.98
  - learner: esfq-searched
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 1.00
    ci95_low: 0.71
    ci95_high: 1.29
  - learner: esfq-searched
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: esfq-searched
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 1.20
    ci95_low: 1.00
    ci95_high: 2.00
  - learner: esfq-searched
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 0.90
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-searched
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 0.70
    ci95_low: 0.00
    ci95_high: 0.98
  - learner: esfq-searched
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 0.50
    ci95_low: 0.12
    ci95_high: 0.88
  - learner: esfq-searched
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 0.90
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-searched
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 0.30
    ci95_low: 0.02
    ci95_high: 1.00
  - learner: esfq-searched
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 0.60
    ci95_low: 0.11
    ci95_high: 0.92
  - learner: esfq-searched
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 0.90
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-searched
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 0.40
    ci95_low: 0.08
    ci95_high: 0.89
  - learner: esfq-searched
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 0.70
    ci95_low: 0.00
    ci95_high: 0.98
  - learner: esfq-searched
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: esfq-searched
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 0.70
    ci95_low: 0.39
    ci95_high: 0.98
  - learner: esfq-searched
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    delay: 0
    seeds: 10
    mean_max_goal_reach_pct: 10.80
    ci95_low: 8.06
    ci95_high: 14.69
  - learner: esfq-washout-1
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 9.10
    ci95_low: 6.99
    ci95_high: 14.17
  - learner: esfq-washout-1
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 6.50
    ci95_low: 4.53
    ci95_high: 8.49
  - learner: esfq-washout-1
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 6.80
    ci95_low: 5.50
    ci95_high: 8.52
  - learner: esfq-washout-1
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 5.40
    ci95_low: 4.54
    ci95_high: 6.10
  - learner: esfq-washout-1
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 3.70
    ci95_low: 3.18
    ci95_high: 4.38
  - learner: esfq-washout-1
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 4.10
    ci95_low: 3.44
    ci95_high: 4.73
  - learner: esfq-washout-1
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 2.90
    ci95_low: 1.00
    ci95_high: 3.28
  - learner: esfq-washout-1
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 1.30
    ci95_low: 0.65
    ci95_high: 2.05
  - learner: esfq-washout-1
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 1.40
    ci95_low: 1.08
    ci95_high: 1.89
  - learner: esfq-washout-1
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 0.20
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-washout-1
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 1.20
    ci95_low: 1.00
    ci95_high: 2.00
  - learner: esfq-washout-1
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 0.70
    ci95_low: 0.00
    ci95_high: 0.98
  - learner: esfq-washout-1
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 0.80
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-washout-1
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 0.70
    ci95_low: 0.00
    ci95_high: 0.98
  - learner: esfq-washout-1
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 0.40
    ci95_low: 0.08
    ci95_high: 0.89
  - learner: esfq-washout-1
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 0.20
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-washout-1
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 0.50
    ci95_low: 0.12
    ci95_high: 0.88
  - learner: esfq-washout-1
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 0.30
    ci95_low: 0.02
    ci95_high: 1.00
  - learner: esfq-washout-1
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    delay: 0
    seeds: 10
    mean_max_goal_reach_pct: 58.70
    ci95_low: 30.62
    ci95_high: 86.07
  - learner: nfq-augmented
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 28.40
    ci95_low: 17.89
    ci95_high: 63.00
  - learner: nfq-augmented
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 30.80
    ci95_low: 15.69
    ci95_high: 83.00
  - learner: nfq-augmented
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 13.70
    ci95_low: 8.56
    ci95_high: 47.00
  - learner: nfq-augmented
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 10.20
    ci95_low: 7.84
    ci95_high: 14.24
  - learner: nfq-augmented
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 6.70
    ci95_low: 5.61
    ci95_high: 8.20
  - learner: nfq-augmented
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 5.40
    ci95_low: 4.29
    ci95_high: 6.37
  - learner: nfq-augmented
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 4.40
    ci95_low: 3.71
    ci95_high: 5.43
  - learner: nfq-augmented
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 2.00
    ci95_low: 1.53
    ci95_high: 2.41
  - learner: nfq-augmented
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 2.00
    ci95_low: 2.00
    ci95_high: 2.00
  - learner: nfq-augmented
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 1.50
    ci95_low: 0.61
    ci95_high: 1.88
  - learner: nfq-augmented
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 1.30
    ci95_low: 0.74
    ci95_high: 1.73
  - learner: nfq-augmented
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: nfq-augmented
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 0.60
    ci95_low: 0.11
    ci95_high: 0.92
  - learner: nfq-augmented
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 0.70
    ci95_low: 0.00
    ci95_high: 0.98
  - learner: nfq-augmented
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 0.70
    ci95_low: 0.00
    ci95_high: 0.98
  - learner: nfq-augmented
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 0.90
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: nfq-augmented
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 0.90
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: nfq-augmented
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: nfq-augmented
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 0.80
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: nfq-augmented
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 0.80
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: nfq-augmented
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 0.70
    ci95_low: 0.00
    ci95_high: 0.98
  - learner: nfq-augmented
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-augmented
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    delay: 0
    seeds: 10
    mean_max_goal_reach_pct: 62.10
    ci95_low: 29.37
    ci95_high: 85.05
  - learner: nfq-delay-line
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 10.60
    ci95_low: 9.65
    ci95_high: 12.03
  - learner: nfq-delay-line
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 7.30
    ci95_low: 6.37
    ci95_high: 8.18
  - learner: nfq-delay-line
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 8.20
    ci95_low: 7.13
    ci95_high: 8.78
  - learner: nfq-delay-line
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 6.90
    ci95_low: 6.35
    ci95_high: 7.86
  - learner: nfq-delay-line
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 6.20
    ci95_low: 5.71
    ci95_high: 6.80
  - learner: nfq-delay-line
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 5.50
    ci95_low: 4.61
    ci95_high: 5.88
  - learner: nfq-delay-line
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 4.00
    ci95_low: 3.53
    ci95_high: 4.52
  - learner: nfq-delay-line
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 2.10
    ci95_low: 1.77
    ci95_high: 3.00
  - learner: nfq-delay-line
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 2.00
    ci95_low: 1.71
    ci95_high: 2.29
  - learner: nfq-delay-line
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 1.60
    ci95_low: 1.11
    ci95_high: 1.92
  - learner: nfq-delay-line
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 1.50
    ci95_low: 1.12
    ci95_high: 1.88
  - learner: nfq-delay-line
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 1.10
    ci95_low: 1.00
    ci95_high: 2.00
  - learner: nfq-delay-line
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 0.40
    ci95_low: 0.08
    ci95_high: 0.89
  - learner: nfq-delay-line
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 0.50
    ci95_low: 0.12
    ci95_high: 0.88
  - learner: nfq-delay-line
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 0.30
    ci95_low: 0.02
    ci95_high: 1.00
  - learner: nfq-delay-line
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 0.30
    ci95_low: 0.02
    ci95_high: 1.00
  - learner: nfq-delay-line
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 0.50
    ci95_low: 0.12
    ci95_high: 0.88
  - learner: nfq-delay-line
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 0.80
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: nfq-delay-line
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 0.90
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: nfq-delay-line
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: nfq-delay-line
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 0.90
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: nfq-delay-line
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    delay: 0
    seeds: 10
    mean_max_goal_reach_pct: 51.70
    ci95_low: 33.35
    ci95_high: 77.00
  - learner: nfq-memoryless
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 11.60
    ci95_low: 9.61
    ci95_high: 13.03
  - learner: nfq-memoryless
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 7.70
    ci95_low: 6.95
    ci95_high: 9.70
  - learner: nfq-memoryless
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 7.20
    ci95_low: 6.02
    ci95_high: 8.48
  - learner: nfq-memoryless
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 6.50
    ci95_low: 5.91
    ci95_high: 7.65
  - learner: nfq-memoryless
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 5.20
    ci95_low: 4.19
    ci95_high: 6.40
  - learner: nfq-memoryless
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 5.20
    ci95_low: 4.78
    ci95_high: 7.00
  - learner: nfq-memoryless
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 3.70
    ci95_low: 2.72
    ci95_high: 4.20
  - learner: nfq-memoryless
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 2.30
    ci95_low: 2.02
    ci95_high: 3.00
  - learner: nfq-memoryless
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 2.00
    ci95_low: 2.00
    ci95_high: 2.00
  - learner: nfq-memoryless
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 1.30
    ci95_low: 1.02
    ci95_high: 2.00
  - learner: nfq-memoryless
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 1.70
    ci95_low: 1.00
    ci95_high: 1.98
  - learner: nfq-memoryless
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 1.10
    ci95_low: 1.00
    ci95_high: 2.00
  - learner: nfq-memoryless
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: nfq-memoryless
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 0.80
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: nfq-memoryless
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 0.30
    ci95_low: 0.02
    ci95_high: 1.00
  - learner: nfq-memoryless
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 0.50
    ci95_low: 0.12
    ci95_high: 0.88
  - learner: nfq-memoryless
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 0.20
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: nfq-memoryless
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 0.80
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: nfq-memoryless
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: nfq-memoryless
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: nfq-memoryless
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
  - learner: nfq-memoryless
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
bootstrap_differences:
  - learner: esfq
    versus: nfq-delay-line
    delay: 0
    difference_pct: -52.20
    ci95_low: -75.33
    ci95_high: -19.69
  - learner: esfq
    versus: nfq-delay-line
    delay: 1
    difference_pct: -2.10
    ci95_low: -4.02
    ci95_high: -0.64
  - learner: esfq
    versus: nfq-delay-line
    delay: 2
    difference_pct: -1.30
    ci95_low: -2.59
    ci95_high: 0.61
  - learner: esfq
    versus: nfq-delay-line
    delay: 3
    difference_pct: -2.00
    ci95_low: -3.24
    ci95_high: -0.80
  - learner: esfq
    versus: nfq-delay-line
    delay: 4
    difference_pct: -2.50
    ci95_low: -3.61
    ci95_high: -1.53
  - learner: esfq
    versus: nfq-delay-line
    delay: 5
    difference_pct: -2.30
    ci95_low: -2.92
    ci95_high: -1.42
  - learner: esfq
    versus: nfq-delay-line
    delay: 6
    difference_pct: -1.80
    ci95_low: -2.43
    ci95_high: -0.96
  - learner: esfq
    versus: nfq-delay-line
    delay: 7
    difference_pct: -1.10
    ci95_low: -1.68
    ci95_high: -0.64
  - learner: esfq
    versus: nfq-delay-line
    delay: 8
    difference_pct: -0.80
    ci95_low: -1.25
    ci95_high: -0.27
  - learner: esfq
    versus: nfq-delay-line
    delay: 9
    difference_pct: -0.70
    ci95_low: -1.10
    ci95_high: -0.19
  - learner: esfq
    versus: nfq-delay-line
    delay: 10
    difference_pct: -1.10
    ci95_low: -1.54
    ci95_high: -0.61
  - learner: esfq
    versus: nfq-delay-line
    delay: 11
    difference_pct: -0.50
    ci95_low: -0.88
    ci95_high: -0.12
  - learner: esfq
    versus: nfq-delay-line
    delay: 12
    difference_pct: -0.10
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 13
    difference_pct: 0.50
    ci95_low: 0.07
    ci95_high: 0.84
  - learner: esfq
    versus: nfq-delay-line
    delay: 14
    difference_pct: 0.20
    ci95_low: -0.30
    ci95_high: 0.63
  - learner: esfq
    versus: nfq-delay-line
    delay: 15
    difference_pct: -0.30
    ci95_low: -1.00
    ci95_high: -0.02
  - learner: esfq
    versus: nfq-delay-line
    delay: 16
    difference_pct: -0.30
    ci95_low: -1.00
    ci95_high: -0.02
  - learner: esfq
    versus: nfq-delay-line
    delay: 17
    difference_pct: -0.50
    ci95_low: -0.88
    ci95_high: -0.12
  - learner: esfq
    versus: nfq-delay-line
    delay: 18
    difference_pct: -0.80
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 19
    difference_pct: -0.10
    ci95_low: -1.00
    ci95_high: 0.21
  - learner: esfq
    versus: nfq-delay-line
    delay: 20
    difference_pct: -0.90
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 21
    difference_pct: -0.90
    ci95_low: -1.00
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
    difference_pct: -50.10
    ci95_low: -73.20
    ci95_high: -17.22
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 1
    difference_pct: -0.80
    ci95_low: -3.52
    ci95_high: 1.77
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 2
    difference_pct: -0.20
    ci95_low: -2.04
    ci95_high: 1.38
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 3
    difference_pct: -1.90
    ci95_low: -3.05
    ci95_high: -0.47
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 4
    difference_pct: -1.80
    ci95_low: -3.18
    ci95_high: -0.48
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 5
    difference_pct: -2.70
    ci95_low: -3.24
    ci95_high: -2.14
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 6
    difference_pct: -1.60
    ci95_low: -2.28
    ci95_high: -0.77
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 7
    difference_pct: -0.80
    ci95_low: -1.28
    ci95_high: -0.22
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 8
    difference_pct: -1.10
    ci95_low: -1.62
    ci95_high: -0.62
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 9
    difference_pct: -0.80
    ci95_low: -1.17
    ci95_high: -0.20
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 10
    difference_pct: -0.70
    ci95_low: -1.21
    ci95_high: -0.19
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 11
    difference_pct: -0.60
    ci95_low: -1.12
    ci95_high: -0.08
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 12
    difference_pct: -0.20
    ci95_low: -2.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 13
    difference_pct: -0.20
    ci95_low: -0.60
    ci95_high: 0.26
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 14
    difference_pct: -0.10
    ci95_low: -0.54
    ci95_high: 0.39
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 15
    difference_pct: -0.20
    ci95_low: -0.75
    ci95_high: 0.13
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 16
    difference_pct: -0.10
    ci95_low: -0.56
    ci95_high: 0.32
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 17
    difference_pct: -0.30
    ci95_low: -0.72
    ci95_high: 0.21
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 18
    difference_pct: -0.50
    ci95_low: -0.86
    ci95_high: -0.04
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 19
    difference_pct: -0.30
    ci95_low: -0.71
    ci95_high: 0.05
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 20
    difference_pct: -0.50
    ci95_low: -0.88
    ci95_high: -0.12
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 21
    difference_pct: -0.70
    ci95_low: -0.96
    ci95_high: 1.00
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
    difference_pct: -18.00
    ci95_low: -45.40
    ci95_high: 15.25
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 1
    difference_pct: 2.30
    ci95_low: 0.33
    ci95_high: 4.17
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 2
    difference_pct: 0.60
    ci95_low: -0.49
    ci95_high: 1.96
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 3
    difference_pct: -0.20
    ci95_low: -1.12
    ci95_high: 1.26
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 4
    difference_pct: -1.20
    ci95_low: -2.24
    ci95_high: -0.38
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 5
    difference_pct: -0.50
    ci95_low: -1.28
    ci95_high: 0.13
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 6
    difference_pct: -0.60
    ci95_low: -1.13
    ci95_high: 0.11
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 7
    difference_pct: -0.60
    ci95_low: -1.17
    ci95_high: -0.03
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 8
    difference_pct: 0.20
    ci95_low: -0.29
    ci95_high: 1.04
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 9
    difference_pct: -0.10
    ci95_low: -2.00
    ci95_high: 0.20
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 10
    difference_pct: -0.70
    ci95_low: -1.21
    ci95_high: -0.16
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 11
    difference_pct: 0.00
    ci95_low: -0.49
    ci95_high: 0.49
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 12
    difference_pct: -0.10
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 13
    difference_pct: 0.50
    ci95_low: 0.07
    ci95_high: 0.84
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 14
    difference_pct: 0.30
    ci95_low: -0.26
    ci95_high: 0.72
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 15
    difference_pct: -0.20
    ci95_low: -0.75
    ci95_high: 0.13
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 16
    difference_pct: 0.10
    ci95_low: -0.37
    ci95_high: 0.57
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 17
    difference_pct: -0.10
    ci95_low: -0.62
    ci95_high: 0.39
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 18
    difference_pct: -0.50
    ci95_low: -0.86
    ci95_high: -0.04
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 19
    difference_pct: 0.10
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 20
    difference_pct: -0.10
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 21
    difference_pct: -0.20
    ci95_low: -0.75
    ci95_high: 0.13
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
    difference_pct: -15.70
    ci95_low: -42.05
    ci95_high: 17.75
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 1
    difference_pct: 32.80
    ci95_low: 14.80
    ci95_high: 68.89
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 2
    difference_pct: 7.10
    ci95_low: 2.29
    ci95_high: 17.35
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 3
    difference_pct: 0.70
    ci95_low: -0.40
    ci95_high: 2.10
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 4
    difference_pct: -0.10
    ci95_low: -1.14
    ci95_high: 1.06
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 5
    difference_pct: -0.80
    ci95_low: -1.94
    ci95_high: 0.21
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 6
    difference_pct: -0.20
    ci95_low: -1.06
    ci95_high: 0.63
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 7
    difference_pct: 0.00
    ci95_low: -0.52
    ci95_high: 0.47
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 8
    difference_pct: -0.10
    ci95_low: -0.63
    ci95_high: 0.38
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 9
    difference_pct: 0.10
    ci95_low: -0.19
    ci95_high: 2.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 10
    difference_pct: -0.50
    ci95_low: -0.98
    ci95_high: 0.05
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 11
    difference_pct: -0.10
    ci95_low: -0.76
    ci95_high: 0.45
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 12
    difference_pct: -0.10
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 13
    difference_pct: 0.50
    ci95_low: 0.07
    ci95_high: 0.84
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 14
    difference_pct: 0.40
    ci95_low: 0.02
    ci95_high: 0.76
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 15
    difference_pct: 0.20
    ci95_low: -0.30
    ci95_high: 0.63
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 16
    difference_pct: 0.30
    ci95_low: -0.24
    ci95_high: 0.70
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 17
    difference_pct: -0.30
    ci95_low: -0.72
    ci95_high: 0.21
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 18
    difference_pct: -0.30
    ci95_low: -0.72
    ci95_high: 0.21
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 19
    difference_pct: 0.10
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 20
    difference_pct: -0.40
    ci95_low: -0.89
    ci95_high: -0.08
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 21
    difference_pct: -0.30
    ci95_low: -0.71
    ci95_high: 0.16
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
    difference_pct: -49.90
    ci95_low: -73.91
    ci95_high: -15.98
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 1
    difference_pct: -3.00
    ci95_low: -5.17
    ci95_high: 2.10
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 2
    difference_pct: -1.90
    ci95_low: -3.16
    ci95_high: -0.03
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 3
    difference_pct: -2.80
    ci95_low: -3.87
    ci95_high: -1.37
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 4
    difference_pct: -4.30
    ci95_low: -5.19
    ci95_high: -3.48
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 5
    difference_pct: -2.60
    ci95_low: -3.23
    ci95_high: -1.56
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 6
    difference_pct: -0.20
    ci95_low: -1.08
    ci95_high: 0.63
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 7
    difference_pct: -0.30
    ci95_low: -0.88
    ci95_high: 0.20
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 8
    difference_pct: -1.10
    ci95_low: -1.62
    ci95_high: -0.64
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 9
    difference_pct: -1.00
    ci95_low: -1.29
    ci95_high: -0.71
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 10
    difference_pct: -0.40
    ci95_low: -0.79
    ci95_high: 0.20
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 11
    difference_pct: -0.60
    ci95_low: -0.98
    ci95_high: -0.19
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 12
    difference_pct: -0.40
    ci95_low: -0.95
    ci95_high: -0.08
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 13
    difference_pct: 0.10
    ci95_low: -0.39
    ci95_high: 0.59
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 14
    difference_pct: 0.40
    ci95_low: 0.02
    ci95_high: 0.76
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 15
    difference_pct: 0.00
    ci95_low: -0.44
    ci95_high: 0.44
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 16
    difference_pct: 0.30
    ci95_low: -0.24
    ci95_high: 0.70
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 17
    difference_pct: 0.40
    ci95_low: -0.15
    ci95_high: 0.76
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 18
    difference_pct: -0.40
    ci95_low: -0.79
    ci95_high: 0.20
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 19
    difference_pct: -0.20
    ci95_low: -0.75
    ci95_high: 0.13
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 20
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 21
    difference_pct: -0.20
    ci95_low: -0.75
    ci95_high: 0.13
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
    difference_pct: -51.30
    ci95_low: -74.38
    ci95_high: -18.39
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 1
    difference_pct: -1.50
    ci95_low: -3.79
    ci95_high: 2.97
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 2
    difference_pct: -0.80
    ci95_low: -2.91
    ci95_high: 1.28
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 3
    difference_pct: -1.40
    ci95_low: -2.76
    ci95_high: 0.45
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 4
    difference_pct: -1.50
    ci95_low: -2.62
    ci95_high: -0.62
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 5
    difference_pct: -2.50
    ci95_low: -3.14
    ci95_high: -1.74
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 6
    difference_pct: -1.40
    ci95_low: -2.12
    ci95_high: -0.61
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 7
    difference_pct: -1.10
    ci95_low: -1.93
    ci95_high: -0.53
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 8
    difference_pct: -0.80
    ci95_low: -1.52
    ci95_high: -0.04
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 9
    difference_pct: -0.60
    ci95_low: -1.03
    ci95_high: -0.13
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 10
    difference_pct: -1.40
    ci95_low: -1.78
    ci95_high: -0.80
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 11
    difference_pct: -0.30
    ci95_low: -0.72
    ci95_high: 0.21
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 12
    difference_pct: -0.40
    ci95_low: -0.95
    ci95_high: -0.08
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 13
    difference_pct: 0.40
    ci95_low: -0.20
    ci95_high: 0.79
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 14
    difference_pct: 0.20
    ci95_low: -0.30
    ci95_high: 0.63
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 15
    difference_pct: -0.30
    ci95_low: -1.00
    ci95_high: -0.02
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 16
    difference_pct: 0.10
    ci95_low: -0.37
    ci95_high: 0.57
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 17
    difference_pct: -0.30
    ci95_low: -0.72
    ci95_high: 0.21
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 18
    difference_pct: -0.80
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 19
    difference_pct: -0.40
    ci95_low: -0.76
    ci95_high: -0.02
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 20
    difference_pct: -0.70
    ci95_low: -0.98
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 21
    difference_pct: -0.90
    ci95_low: -1.00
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
    difference_pct: -3.40
    ci95_low: -36.75
    ci95_high: 33.79
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 1
    difference_pct: 17.80
    ci95_low: 7.22
    ci95_high: 52.86
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 2
    difference_pct: 23.50
    ci95_low: 8.31
    ci95_high: 78.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 3
    difference_pct: 5.50
    ci95_low: 0.27
    ci95_high: 41.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 4
    difference_pct: 3.30
    ci95_low: 0.88
    ci95_high: 7.20
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 5
    difference_pct: 0.50
    ci95_low: -0.64
    ci95_high: 1.88
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 6
    difference_pct: -0.10
    ci95_low: -1.24
    ci95_high: 1.02
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 7
    difference_pct: 0.40
    ci95_low: -0.40
    ci95_high: 1.43
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 8
    difference_pct: -0.10
    ci95_low: -0.69
    ci95_high: 0.45
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 9
    difference_pct: 0.00
    ci95_low: -0.29
    ci95_high: 0.29
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 10
    difference_pct: -0.10
    ci95_low: -0.76
    ci95_high: 0.45
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 11
    difference_pct: -0.20
    ci95_low: -0.81
    ci95_high: 0.36
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 12
    difference_pct: -0.10
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 13
    difference_pct: 0.20
    ci95_low: -0.31
    ci95_high: 0.64
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 14
    difference_pct: 0.20
    ci95_low: -0.30
    ci95_high: 0.63
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 15
    difference_pct: 0.40
    ci95_low: -0.21
    ci95_high: 0.77
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 16
    difference_pct: 0.60
    ci95_low: 0.05
    ci95_high: 0.92
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 17
    difference_pct: 0.40
    ci95_low: 0.02
    ci95_high: 0.76
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 18
    difference_pct: 0.20
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 19
    difference_pct: -0.10
    ci95_low: -1.00
    ci95_high: 0.21
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 20
    difference_pct: -0.20
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 21
    difference_pct: -0.20
    ci95_low: -0.75
    ci95_high: 0.13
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
    difference_pct: -10.40
    ci95_low: -39.14
    ci95_high: 23.85
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 1
    difference_pct: 1.00
    ci95_low: -1.13
    ci95_high: 2.69
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 2
    difference_pct: 0.40
    ci95_low: -0.71
    ci95_high: 1.89
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 3
    difference_pct: -1.00
    ci95_low: -2.26
    ci95_high: 0.45
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 4
    difference_pct: -0.40
    ci95_low: -1.35
    ci95_high: 0.58
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 5
    difference_pct: -1.00
    ci95_low: -2.09
    ci95_high: 0.22
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 6
    difference_pct: -0.30
    ci95_low: -0.90
    ci95_high: 0.60
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 7
    difference_pct: -0.30
    ci95_low: -1.07
    ci95_high: 0.35
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 8
    difference_pct: 0.20
    ci95_low: -0.25
    ci95_high: 0.75
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 9
    difference_pct: 0.00
    ci95_low: -0.29
    ci95_high: 0.29
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 10
    difference_pct: -0.30
    ci95_low: -0.70
    ci95_high: 0.24
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 11
    difference_pct: 0.20
    ci95_low: -0.30
    ci95_high: 0.63
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 12
    difference_pct: 0.00
    ci95_low: -0.28
    ci95_high: 0.28
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 13
    difference_pct: 0.60
    ci95_low: 0.11
    ci95_high: 0.92
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 14
    difference_pct: 0.30
    ci95_low: -0.21
    ci95_high: 0.72
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 15
    difference_pct: 0.00
    ci95_low: -0.44
    ci95_high: 0.44
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 16
    difference_pct: 0.20
    ci95_low: -0.30
    ci95_high: 0.63
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 17
    difference_pct: -0.30
    ci95_low: -0.72
    ci95_high: 0.21
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 18
    difference_pct: 0.00
    ci95_low: -0.37
    ci95_high: 0.37
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 19
    difference_pct: 0.10
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 20
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 21
    difference_pct: 0.10
    ci95_low: 0.00
    ci95_high: 1.00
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
    difference_pct: -48.80
    ci95_low: -76.17
    ci95_high: -20.64
  - learner: esfq
    versus: nfq-augmented
    delay: 1
    difference_pct: -19.90
    ci95_low: -53.55
    ci95_high: -9.35
  - learner: esfq
    versus: nfq-augmented
    delay: 2
    difference_pct: -24.80
    ci95_low: -79.00
    ci95_high: -9.46
  - learner: esfq
    versus: nfq-augmented
    delay: 3
    difference_pct: -7.50
    ci95_low: -38.22
    ci95_high: -2.24
  - learner: esfq
    versus: nfq-augmented
    delay: 4
    difference_pct: -5.80
    ci95_low: -9.63
    ci95_high: -3.34
  - learner: esfq
    versus: nfq-augmented
    delay: 5
    difference_pct: -2.80
    ci95_low: -4.12
    ci95_high: -1.58
  - learner: esfq
    versus: nfq-augmented
    delay: 6
    difference_pct: -1.70
    ci95_low: -2.79
    ci95_high: -0.50
  - learner: esfq
    versus: nfq-augmented
    delay: 7
    difference_pct: -1.50
    ci95_low: -2.58
    ci95_high: -0.78
  - learner: esfq
    versus: nfq-augmented
    delay: 8
    difference_pct: -0.70
    ci95_low: -1.20
    ci95_high: -0.10
  - learner: esfq
    versus: nfq-augmented
    delay: 9
    difference_pct: -0.70
    ci95_low: -0.98
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 10
    difference_pct: -1.00
    ci95_low: -1.53
    ci95_high: -0.31
  - learner: esfq
    versus: nfq-augmented
    delay: 11
    difference_pct: -0.30
    ci95_low: -0.73
    ci95_high: 0.26
  - learner: esfq
    versus: nfq-augmented
    delay: 12
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 13
    difference_pct: 0.30
    ci95_low: -0.16
    ci95_high: 0.71
  - learner: esfq
    versus: nfq-augmented
    delay: 14
    difference_pct: 0.00
    ci95_low: -0.44
    ci95_high: 0.44
  - learner: esfq
    versus: nfq-augmented
    delay: 15
    difference_pct: -0.70
    ci95_low: -0.98
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 16
    difference_pct: -0.90
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 17
    difference_pct: -0.90
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: esfq
    versus: nfq-augmented
    delay: 18
    difference_pct: -1.00
    ci95_low: -1.00
    ci95_high: -1.00
  - learner: esfq
    versus: nfq-augmented
    delay: 19
    difference_pct: 0.00
    ci95_low: -0.37
    ci95_high: 0.37
  - learner: esfq
    versus: nfq-augmented
    delay: 20
    difference_pct: -0.70
    ci95_low: -0.96
    ci95_high: 1.00
  - learner: esfq
    versus: nfq-augmented
    delay: 21
    difference_pct: -0.70
    ci95_low: -0.98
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
    difference_pct: -46.70
    ci95_low: -74.14
    ci95_high: -18.46
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 1
    difference_pct: -18.60
    ci95_low: -47.61
    ci95_high: -8.01
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 2
    difference_pct: -23.70
    ci95_low: -79.00
    ci95_high: -8.59
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 3
    difference_pct: -7.40
    ci95_low: -36.11
    ci95_high: -2.11
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 4
    difference_pct: -5.10
    ci95_low: -8.89
    ci95_high: -2.56
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 5
    difference_pct: -3.20
    ci95_low: -4.60
    ci95_high: -2.04
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 6
    difference_pct: -1.50
    ci95_low: -2.60
    ci95_high: -0.30
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 7
    difference_pct: -1.20
    ci95_low: -2.18
    ci95_high: -0.43
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 8
    difference_pct: -1.00
    ci95_low: -1.55
    ci95_high: -0.47
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 9
    difference_pct: -0.80
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 10
    difference_pct: -0.60
    ci95_low: -1.14
    ci95_high: 0.11
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 11
    difference_pct: -0.40
    ci95_low: -0.97
    ci95_high: 0.21
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 12
    difference_pct: -0.10
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 13
    difference_pct: -0.40
    ci95_low: -0.79
    ci95_high: 0.20
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 14
    difference_pct: -0.30
    ci95_low: -0.70
    ci95_high: 0.24
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 15
    difference_pct: -0.60
    ci95_low: -0.92
    ci95_high: -0.05
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 16
    difference_pct: -0.70
    ci95_low: -1.00
    ci95_high: 1.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 17
    difference_pct: -0.70
    ci95_low: -0.96
    ci95_high: 1.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 18
    difference_pct: -0.70
    ci95_low: -0.98
    ci95_high: 0.00
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 19
    difference_pct: -0.20
    ci95_low: -0.66
    ci95_high: 0.26
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 20
    difference_pct: -0.30
    ci95_low: -0.72
    ci95_high: 0.21
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 21
    difference_pct: -0.50
    ci95_low: -0.86
    ci95_high: -0.04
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
    difference_pct: -14.60
    ci95_low: -45.76
    ci95_high: 17.06
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 1
    difference_pct: -15.50
    ci95_low: -48.25
    ci95_high: -4.81
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 2
    difference_pct: -22.90
    ci95_low: -76.00
    ci95_high: -7.68
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 3
    difference_pct: -5.70
    ci95_low: -38.35
    ci95_high: -0.43
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 4
    difference_pct: -4.50
    ci95_low: -8.41
    ci95_high: -2.11
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 5
    difference_pct: -1.00
    ci95_low: -2.40
    ci95_high: 0.13
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 6
    difference_pct: -0.50
    ci95_low: -1.54
    ci95_high: 0.65
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 7
    difference_pct: -1.00
    ci95_low: -2.00
    ci95_high: -0.23
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 8
    difference_pct: 0.30
    ci95_low: -0.23
    ci95_high: 1.05
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 9
    difference_pct: -0.10
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 10
    difference_pct: -0.60
    ci95_low: -1.14
    ci95_high: 0.11
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 11
    difference_pct: 0.20
    ci95_low: -0.36
    ci95_high: 0.81
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 12
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 13
    difference_pct: 0.30
    ci95_low: -0.05
    ci95_high: 0.71
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 14
    difference_pct: 0.10
    ci95_low: -0.32
    ci95_high: 0.56
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 15
    difference_pct: -0.60
    ci95_low: -0.92
    ci95_high: -0.05
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 16
    difference_pct: -0.50
    ci95_low: -0.88
    ci95_high: -0.07
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 17
    difference_pct: -0.50
    ci95_low: -0.88
    ci95_high: -0.07
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 18
    difference_pct: -0.70
    ci95_low: -0.98
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 19
    difference_pct: 0.20
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 20
    difference_pct: 0.10
    ci95_low: -0.21
    ci95_high: 1.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 21
    difference_pct: 0.00
    ci95_low: -0.44
    ci95_high: 0.44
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
    difference_pct: -12.30
    ci95_low: -42.27
    ci95_high: 18.88
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 1
    difference_pct: 15.00
    ci95_low: -7.22
    ci95_high: 43.14
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 2
    difference_pct: -16.40
    ci95_low: -63.66
    ci95_high: -0.26
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 3
    difference_pct: -4.80
    ci95_low: -34.52
    ci95_high: 0.50
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 4
    difference_pct: -3.40
    ci95_low: -7.20
    ci95_high: -0.95
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 5
    difference_pct: -1.30
    ci95_low: -2.88
    ci95_high: 0.07
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 6
    difference_pct: -0.10
    ci95_low: -1.29
    ci95_high: 1.07
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 7
    difference_pct: -0.40
    ci95_low: -1.43
    ci95_high: 0.29
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 8
    difference_pct: 0.00
    ci95_low: -0.55
    ci95_high: 0.55
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 9
    difference_pct: 0.10
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 10
    difference_pct: -0.40
    ci95_low: -0.94
    ci95_high: 0.37
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 11
    difference_pct: 0.10
    ci95_low: -0.55
    ci95_high: 0.70
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 12
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 13
    difference_pct: 0.30
    ci95_low: -0.05
    ci95_high: 0.71
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 14
    difference_pct: 0.20
    ci95_low: -0.13
    ci95_high: 0.75
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 15
    difference_pct: -0.20
    ci95_low: -0.63
    ci95_high: 0.30
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 16
    difference_pct: -0.30
    ci95_low: -0.71
    ci95_high: 0.05
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 17
    difference_pct: -0.70
    ci95_low: -0.96
    ci95_high: 1.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 18
    difference_pct: -0.50
    ci95_low: -0.88
    ci95_high: -0.12
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 19
    difference_pct: 0.20
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 20
    difference_pct: -0.20
    ci95_low: -0.60
    ci95_high: 0.26
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 21
    difference_pct: -0.10
    ci95_low: -0.57
    ci95_high: 0.37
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
    difference_pct: -46.50
    ci95_low: -73.81
    ci95_high: -16.56
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 1
    difference_pct: -20.80
    ci95_low: -50.34
    ci95_high: -10.15
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 2
    difference_pct: -25.40
    ci95_low: -79.00
    ci95_high: -10.23
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 3
    difference_pct: -8.30
    ci95_low: -37.16
    ci95_high: -2.99
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 4
    difference_pct: -7.60
    ci95_low: -11.50
    ci95_high: -5.14
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 5
    difference_pct: -3.10
    ci95_low: -4.40
    ci95_high: -1.82
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 6
    difference_pct: -0.10
    ci95_low: -1.34
    ci95_high: 1.10
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 7
    difference_pct: -0.70
    ci95_low: -1.78
    ci95_high: 0.04
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 8
    difference_pct: -1.00
    ci95_low: -1.55
    ci95_high: -0.45
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 9
    difference_pct: -1.00
    ci95_low: -1.00
    ci95_high: -1.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 10
    difference_pct: -0.30
    ci95_low: -0.77
    ci95_high: 0.38
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 11
    difference_pct: -0.40
    ci95_low: -0.91
    ci95_high: 0.12
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 12
    difference_pct: -0.30
    ci95_low: -1.00
    ci95_high: -0.02
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 13
    difference_pct: -0.10
    ci95_low: -0.54
    ci95_high: 0.39
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 14
    difference_pct: 0.20
    ci95_low: -0.13
    ci95_high: 0.75
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 15
    difference_pct: -0.40
    ci95_low: -0.80
    ci95_high: 0.21
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 16
    difference_pct: -0.30
    ci95_low: -0.71
    ci95_high: 0.05
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 17
    difference_pct: 0.00
    ci95_low: -0.22
    ci95_high: 0.28
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 18
    difference_pct: -0.60
    ci95_low: -0.92
    ci95_high: -0.11
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 19
    difference_pct: -0.10
    ci95_low: -0.56
    ci95_high: 0.32
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 20
    difference_pct: 0.20
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 21
    difference_pct: 0.00
    ci95_low: -0.44
    ci95_high: 0.44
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
    difference_pct: -47.90
    ci95_low: -75.24
    ci95_high: -19.91
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 1
    difference_pct: -19.30
    ci95_low: -47.10
    ci95_high: -8.58
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 2
    difference_pct: -24.30
    ci95_low: -81.00
    ci95_high: -8.96
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 3
    difference_pct: -6.90
    ci95_low: -32.18
    ci95_high: -1.50
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 4
    difference_pct: -4.80
    ci95_low: -8.67
    ci95_high: -2.37
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 5
    difference_pct: -3.00
    ci95_low: -4.38
    ci95_high: -1.81
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 6
    difference_pct: -1.30
    ci95_low: -2.40
    ci95_high: -0.13
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 7
    difference_pct: -1.50
    ci95_low: -2.72
    ci95_high: -0.73
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 8
    difference_pct: -0.70
    ci95_low: -1.47
    ci95_high: 0.11
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 9
    difference_pct: -0.60
    ci95_low: -0.92
    ci95_high: -0.11
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 10
    difference_pct: -1.30
    ci95_low: -1.77
    ci95_high: -0.62
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 11
    difference_pct: -0.10
    ci95_low: -0.57
    ci95_high: 0.50
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 12
    difference_pct: -0.30
    ci95_low: -1.00
    ci95_high: -0.02
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 13
    difference_pct: 0.20
    ci95_low: -0.26
    ci95_high: 0.66
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 14
    difference_pct: 0.00
    ci95_low: -0.44
    ci95_high: 0.44
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 15
    difference_pct: -0.70
    ci95_low: -0.98
    ci95_high: 0.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 16
    difference_pct: -0.50
    ci95_low: -0.84
    ci95_high: -0.07
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 17
    difference_pct: -0.70
    ci95_low: -0.96
    ci95_high: 1.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 18
    difference_pct: -1.00
    ci95_low: -1.00
    ci95_high: -1.00
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 19
    difference_pct: -0.30
    ci95_low: -0.72
    ci95_high: 0.21
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 20
    difference_pct: -0.50
    ci95_low: -0.86
    ci95_high: -0.04
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 21
    difference_pct: -0.70
    ci95_low: -0.98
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
    difference_pct: 3.40
    ci95_low: -33.76
    ci95_high: 36.77
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 1
    difference_pct: -17.80
    ci95_low: -52.79
    ci95_high: -7.22
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 2
    difference_pct: -23.50
    ci95_low: -78.00
    ci95_high: -8.30
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 3
    difference_pct: -5.50
    ci95_low: -41.00
    ci95_high: -0.27
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 4
    difference_pct: -3.30
    ci95_low: -7.19
    ci95_high: -0.88
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 5
    difference_pct: -0.50
    ci95_low: -1.88
    ci95_high: 0.65
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 6
    difference_pct: 0.10
    ci95_low: -1.02
    ci95_high: 1.24
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 7
    difference_pct: -0.40
    ci95_low: -1.43
    ci95_high: 0.40
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 8
    difference_pct: 0.10
    ci95_low: -0.45
    ci95_high: 0.69
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 9
    difference_pct: 0.00
    ci95_low: -0.29
    ci95_high: 0.29
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 10
    difference_pct: 0.10
    ci95_low: -0.45
    ci95_high: 0.76
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 11
    difference_pct: 0.20
    ci95_low: -0.36
    ci95_high: 0.81
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 12
    difference_pct: 0.10
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 13
    difference_pct: -0.20
    ci95_low: -0.64
    ci95_high: 0.31
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 14
    difference_pct: -0.20
    ci95_low: -0.63
    ci95_high: 0.30
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 15
    difference_pct: -0.40
    ci95_low: -0.77
    ci95_high: 0.21
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 16
    difference_pct: -0.60
    ci95_low: -0.92
    ci95_high: -0.05
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 17
    difference_pct: -0.40
    ci95_low: -0.76
    ci95_high: -0.02
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 18
    difference_pct: -0.20
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 19
    difference_pct: 0.10
    ci95_low: -0.21
    ci95_high: 1.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 20
    difference_pct: 0.20
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 21
    difference_pct: 0.20
    ci95_low: -0.13
    ci95_high: 0.75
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
    difference_pct: -7.00
    ci95_low: -38.75
    ci95_high: 26.22
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 1
    difference_pct: -16.80
    ci95_low: -48.94
    ci95_high: -6.35
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 2
    difference_pct: -23.10
    ci95_low: -77.00
    ci95_high: -7.90
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 3
    difference_pct: -6.50
    ci95_low: -34.54
    ci95_high: -1.21
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 4
    difference_pct: -3.70
    ci95_low: -7.57
    ci95_high: -1.32
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 5
    difference_pct: -1.50
    ci95_low: -3.01
    ci95_high: -0.01
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 6
    difference_pct: -0.20
    ci95_low: -1.28
    ci95_high: 1.03
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 7
    difference_pct: -0.70
    ci95_low: -1.87
    ci95_high: 0.16
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 8
    difference_pct: 0.30
    ci95_low: -0.22
    ci95_high: 0.88
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 9
    difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 10
    difference_pct: -0.20
    ci95_low: -0.70
    ci95_high: 0.61
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 11
    difference_pct: 0.40
    ci95_low: -0.16
    ci95_high: 0.96
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 12
    difference_pct: 0.10
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 13
    difference_pct: 0.40
    ci95_low: 0.08
    ci95_high: 0.89
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 14
    difference_pct: 0.10
    ci95_low: -0.32
    ci95_high: 0.56
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 15
    difference_pct: -0.40
    ci95_low: -0.77
    ci95_high: 0.21
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 16
    difference_pct: -0.40
    ci95_low: -0.81
    ci95_high: -0.02
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 17
    difference_pct: -0.70
    ci95_low: -0.96
    ci95_high: 1.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 18
    difference_pct: -0.20
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 19
    difference_pct: 0.20
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 20
    difference_pct: 0.20
    ci95_low: 0.00
    ci95_high: 1.00
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 21
    difference_pct: 0.30
    ci95_low: 0.02
    ci95_high: 1.00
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
    max_over_seeds: 19.00
    mean_over_seeds: 9.90
    std_over_seeds: 5.92
    mean_final_over_seeds: 5.30
    mean_over_episodes_and_seeds: 4.69
    mean_held_out_best: 7.43
    mean_held_out_last: 3.53
  - learner: esfq
    delay: 1
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 8.50
    std_over_seeds: 1.90
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 4.13
    mean_held_out_best: 5.56
    mean_held_out_last: 2.13
  - learner: esfq
    delay: 2
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 6.00
    std_over_seeds: 1.83
    mean_final_over_seeds: 3.40
    mean_over_episodes_and_seeds: 3.42
    mean_held_out_best: 2.71
    mean_held_out_last: 2.06
  - learner: esfq
    delay: 3
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 6.20
    std_over_seeds: 1.48
    mean_final_over_seeds: 3.60
    mean_over_episodes_and_seeds: 3.56
    mean_held_out_best: 3.08
    mean_held_out_last: 2.00
  - learner: esfq
    delay: 4
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 4.40
    std_over_seeds: 1.17
    mean_final_over_seeds: 2.40
    mean_over_episodes_and_seeds: 2.00
    mean_held_out_best: 1.52
    mean_held_out_last: 1.62
  - learner: esfq
    delay: 5
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 3.90
    std_over_seeds: 0.88
    mean_final_over_seeds: 3.00
    mean_over_episodes_and_seeds: 2.83
    mean_held_out_best: 2.22
    mean_held_out_last: 2.20
  - learner: esfq
    delay: 6
    seeds: 10
    max_over_seeds: 5.00
    mean_over_seeds: 3.70
    std_over_seeds: 0.82
    mean_final_over_seeds: 1.00
    mean_over_episodes_and_seeds: 1.06
    mean_held_out_best: 1.36
    mean_held_out_last: 1.20
  - learner: esfq
    delay: 7
    seeds: 10
    max_over_seeds: 3.00
    mean_over_seeds: 2.90
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.30
    mean_over_episodes_and_seeds: 0.16
    mean_held_out_best: 1.58
    mean_held_out_last: 0.70
  - learner: esfq
    delay: 8
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.30
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.20
    mean_over_episodes_and_seeds: 0.15
    mean_held_out_best: 0.47
    mean_held_out_last: 0.43
  - learner: esfq
    delay: 9
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.30
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.80
    mean_over_episodes_and_seeds: 0.76
    mean_held_out_best: 0.37
    mean_held_out_last: 0.24
  - learner: esfq
    delay: 10
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.53
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.40
    mean_held_out_last: 0.25
  - learner: esfq
    delay: 11
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.08
    mean_held_out_best: 0.11
    mean_held_out_last: 0.33
  - learner: esfq
    delay: 12
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.08
    mean_held_out_best: 0.30
    mean_held_out_last: 0.20
  - learner: esfq
    delay: 13
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.90
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.02
    mean_held_out_best: 0.10
    mean_held_out_last: 0.20
  - learner: esfq
    delay: 14
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.70
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.18
    mean_held_out_last: 0.37
  - learner: esfq
    delay: 15
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.16
    mean_held_out_last: 0.10
  - learner: esfq
    delay: 16
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.03
    mean_held_out_last: 0.12
  - learner: esfq
    delay: 17
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.13
    mean_held_out_last: 0.20
  - learner: esfq
    delay: 18
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.11
    mean_held_out_last: 0.09
  - learner: esfq
    delay: 19
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.80
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.03
    mean_held_out_last: 0.00
  - learner: esfq
    delay: 20
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.08
    mean_held_out_last: 0.10
  - learner: esfq
    delay: 21
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.10
    mean_held_out_last: 0.10
  - learner: esfq
    delay: 22
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.04
    mean_held_out_last: 0.00
  - learner: esfq
    delay: 23
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.16
    mean_held_out_last: 0.09
  - learner: esfq
    delay: 24
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq
    delay: 25
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.02
    mean_held_out_last: 0.01
  - learner: esfq
    delay: 26
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq
    delay: 27
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq
    delay: 28
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq
    delay: 29
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq
    delay: 30
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.01
  - learner: esfq-action-feedback
    delay: 0
    seeds: 10
    max_over_seeds: 25.00
    mean_over_seeds: 12.00
    std_over_seeds: 5.73
    mean_final_over_seeds: 7.80
    mean_over_episodes_and_seeds: 6.26
    mean_held_out_best: 8.31
    mean_held_out_last: 4.18
  - learner: esfq-action-feedback
    delay: 1
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 9.80
    std_over_seeds: 3.43
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 4.33
    mean_held_out_best: 5.24
    mean_held_out_last: 2.11
  - learner: esfq-action-feedback
    delay: 2
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 7.10
    std_over_seeds: 2.13
    mean_final_over_seeds: 3.10
    mean_over_episodes_and_seeds: 3.35
    mean_held_out_best: 3.61
    mean_held_out_last: 2.15
  - learner: esfq-action-feedback
    delay: 3
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 6.30
    std_over_seeds: 1.57
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.46
    mean_held_out_best: 3.23
    mean_held_out_last: 2.12
  - learner: esfq-action-feedback
    delay: 4
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 5.10
    std_over_seeds: 1.73
    mean_final_over_seeds: 2.20
    mean_over_episodes_and_seeds: 2.07
    mean_held_out_best: 2.40
    mean_held_out_last: 1.70
  - learner: esfq-action-feedback
    delay: 5
    seeds: 10
    max_over_seeds: 4.00
    mean_over_seeds: 3.50
    std_over_seeds: 0.53
    mean_final_over_seeds: 3.00
    mean_over_episodes_and_seeds: 2.69
    mean_held_out_best: 2.29
    mean_held_out_last: 2.20
  - learner: esfq-action-feedback
    delay: 6
    seeds: 10
    max_over_seeds: 5.00
    mean_over_seeds: 3.90
    std_over_seeds: 0.88
    mean_final_over_seeds: 0.80
    mean_over_episodes_and_seeds: 0.85
    mean_held_out_best: 1.27
    mean_held_out_last: 1.06
  - learner: esfq-action-feedback
    delay: 7
    seeds: 10
    max_over_seeds: 4.00
    mean_over_seeds: 3.20
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.20
    mean_over_episodes_and_seeds: 0.20
    mean_held_out_best: 1.73
    mean_held_out_last: 0.65
  - learner: esfq-action-feedback
    delay: 8
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.47
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.17
    mean_held_out_best: 0.50
    mean_held_out_last: 0.50
  - learner: esfq-action-feedback
    delay: 9
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.20
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.90
    mean_over_episodes_and_seeds: 0.83
    mean_held_out_best: 0.27
    mean_held_out_last: 0.25
  - learner: esfq-action-feedback
    delay: 10
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 0.90
    std_over_seeds: 0.57
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.02
    mean_held_out_best: 0.35
    mean_held_out_last: 0.21
  - learner: esfq-action-feedback
    delay: 11
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 0.90
    std_over_seeds: 0.57
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.05
    mean_held_out_best: 0.17
    mean_held_out_last: 0.31
  - learner: esfq-action-feedback
    delay: 12
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.90
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.11
    mean_held_out_best: 0.29
    mean_held_out_last: 0.21
  - learner: esfq-action-feedback
    delay: 13
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.20
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.17
    mean_held_out_last: 0.20
  - learner: esfq-action-feedback
    delay: 14
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.40
    std_over_seeds: 0.52
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.15
    mean_held_out_last: 0.28
  - learner: esfq-action-feedback
    delay: 15
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.13
    mean_held_out_last: 0.11
  - learner: esfq-action-feedback
    delay: 16
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.20
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.04
    mean_held_out_last: 0.10
  - learner: esfq-action-feedback
    delay: 17
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.20
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.11
    mean_held_out_last: 0.20
  - learner: esfq-action-feedback
    delay: 18
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.30
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.08
    mean_held_out_last: 0.09
  - learner: esfq-action-feedback
    delay: 19
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.60
    std_over_seeds: 0.52
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.08
    mean_held_out_best: 0.03
    mean_held_out_last: 0.00
  - learner: esfq-action-feedback
    delay: 20
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.53
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.03
    mean_held_out_last: 0.10
  - learner: esfq-action-feedback
    delay: 21
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.20
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.09
    mean_held_out_last: 0.10
  - learner: esfq-action-feedback
    delay: 22
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.02
    mean_held_out_last: 0.01
  - learner: esfq-action-feedback
    delay: 23
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.09
    mean_held_out_last: 0.08
  - learner: esfq-action-feedback
    delay: 24
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-action-feedback
    delay: 25
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.03
    mean_held_out_last: 0.01
  - learner: esfq-action-feedback
    delay: 26
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.01
    mean_held_out_last: 0.00
  - learner: esfq-action-feedback
    delay: 27
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-action-feedback
    delay: 28
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-action-feedback
    delay: 29
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-action-feedback
    delay: 30
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.01
    mean_held_out_last: 0.00
  - learner: esfq-extended
    delay: 0
    seeds: 10
    max_over_seeds: 81.00
    mean_over_seeds: 44.10
    std_over_seeds: 25.47
    mean_final_over_seeds: 7.80
    mean_over_episodes_and_seeds: 8.03
    mean_held_out_best: 39.31
    mean_held_out_last: 7.96
  - learner: esfq-extended
    delay: 1
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 12.90
    std_over_seeds: 2.33
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 3.90
    mean_held_out_best: 8.22
    mean_held_out_last: 4.03
  - learner: esfq-extended
    delay: 2
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 7.90
    std_over_seeds: 1.29
    mean_final_over_seeds: 2.70
    mean_over_episodes_and_seeds: 2.64
    mean_held_out_best: 4.37
    mean_held_out_last: 3.03
  - learner: esfq-extended
    delay: 3
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 8.00
    std_over_seeds: 1.25
    mean_final_over_seeds: 2.10
    mean_over_episodes_and_seeds: 2.74
    mean_held_out_best: 4.32
    mean_held_out_last: 2.21
  - learner: esfq-extended
    delay: 4
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 5.70
    std_over_seeds: 0.95
    mean_final_over_seeds: 1.90
    mean_over_episodes_and_seeds: 1.85
    mean_held_out_best: 2.15
    mean_held_out_last: 1.79
  - learner: esfq-extended
    delay: 5
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 5.70
    std_over_seeds: 0.82
    mean_final_over_seeds: 1.10
    mean_over_episodes_and_seeds: 1.77
    mean_held_out_best: 2.82
    mean_held_out_last: 1.10
  - learner: esfq-extended
    delay: 6
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 4.90
    std_over_seeds: 0.57
    mean_final_over_seeds: 1.90
    mean_over_episodes_and_seeds: 1.13
    mean_held_out_best: 1.38
    mean_held_out_last: 1.29
  - learner: esfq-extended
    delay: 7
    seeds: 10
    max_over_seeds: 4.00
    mean_over_seeds: 3.40
    std_over_seeds: 0.52
    mean_final_over_seeds: 0.30
    mean_over_episodes_and_seeds: 0.57
    mean_held_out_best: 1.73
    mean_held_out_last: 0.74
  - learner: esfq-extended
    delay: 8
    seeds: 10
    max_over_seeds: 4.00
    mean_over_seeds: 2.30
    std_over_seeds: 0.67
    mean_final_over_seeds: 0.40
    mean_over_episodes_and_seeds: 0.28
    mean_held_out_best: 0.47
    mean_held_out_last: 0.55
  - learner: esfq-extended
    delay: 9
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.90
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.70
    mean_over_episodes_and_seeds: 0.57
    mean_held_out_best: 0.36
    mean_held_out_last: 0.22
  - learner: esfq-extended
    delay: 10
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 0.90
    std_over_seeds: 0.57
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.02
    mean_held_out_best: 0.41
    mean_held_out_last: 0.32
  - learner: esfq-extended
    delay: 11
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.50
    std_over_seeds: 0.53
    mean_final_over_seeds: 0.10
    mean_over_episodes_and_seeds: 0.13
    mean_held_out_best: 0.23
    mean_held_out_last: 0.30
  - learner: esfq-extended
    delay: 12
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.30
    mean_over_episodes_and_seeds: 0.17
    mean_held_out_best: 0.29
    mean_held_out_last: 0.31
  - learner: esfq-extended
    delay: 13
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.90
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.02
    mean_held_out_best: 0.12
    mean_held_out_last: 0.21
  - learner: esfq-extended
    delay: 14
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.80
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.02
    mean_held_out_best: 0.18
    mean_held_out_last: 0.32
  - learner: esfq-extended
    delay: 15
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.16
    mean_held_out_last: 0.10
  - learner: esfq-extended
    delay: 16
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.40
    std_over_seeds: 0.52
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.06
    mean_held_out_last: 0.06
  - learner: esfq-extended
    delay: 17
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.40
    std_over_seeds: 0.52
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.14
    mean_held_out_last: 0.16
  - learner: esfq-extended
    delay: 18
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.30
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.10
    mean_held_out_last: 0.07
  - learner: esfq-extended
    delay: 19
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.11
    mean_held_out_best: 0.01
    mean_held_out_last: 0.00
  - learner: esfq-extended
    delay: 20
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.90
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.02
    mean_held_out_best: 0.10
    mean_held_out_last: 0.10
  - learner: esfq-extended
    delay: 21
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.70
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.10
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.08
    mean_held_out_last: 0.10
  - learner: esfq-extended
    delay: 22
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.06
    mean_held_out_last: 0.02
  - learner: esfq-extended
    delay: 23
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.13
    mean_held_out_last: 0.09
  - learner: esfq-extended
    delay: 24
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-extended
    delay: 25
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.04
    mean_held_out_last: 0.00
  - learner: esfq-extended
    delay: 26
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-extended
    delay: 27
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-extended
    delay: 28
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-extended
    delay: 29
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-extended
    delay: 30
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-extended-action-feedback
    delay: 0
    seeds: 10
    max_over_seeds: 88.00
    mean_over_seeds: 46.40
    std_over_seeds: 23.09
    mean_final_over_seeds: 6.50
    mean_over_episodes_and_seeds: 7.87
    mean_held_out_best: 43.20
    mean_held_out_last: 4.94
  - learner: esfq-extended-action-feedback
    delay: 1
    seeds: 10
    max_over_seeds: 98.00
    mean_over_seeds: 43.40
    std_over_seeds: 30.40
    mean_final_over_seeds: 13.20
    mean_over_episodes_and_seeds: 8.86
    mean_held_out_best: 38.02
    mean_held_out_last: 10.93
  - learner: esfq-extended-action-feedback
    delay: 2
    seeds: 10
    max_over_seeds: 31.00
    mean_over_seeds: 14.40
    std_over_seeds: 8.15
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 3.79
    mean_held_out_best: 9.83
    mean_held_out_last: 3.11
  - learner: esfq-extended-action-feedback
    delay: 3
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 8.90
    std_over_seeds: 1.52
    mean_final_over_seeds: 3.10
    mean_over_episodes_and_seeds: 3.25
    mean_held_out_best: 4.60
    mean_held_out_last: 2.11
  - learner: esfq-extended-action-feedback
    delay: 4
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 6.80
    std_over_seeds: 1.32
    mean_final_over_seeds: 2.30
    mean_over_episodes_and_seeds: 2.07
    mean_held_out_best: 2.55
    mean_held_out_last: 2.21
  - learner: esfq-extended-action-feedback
    delay: 5
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 5.40
    std_over_seeds: 1.43
    mean_final_over_seeds: 2.60
    mean_over_episodes_and_seeds: 2.34
    mean_held_out_best: 2.78
    mean_held_out_last: 1.89
  - learner: esfq-extended-action-feedback
    delay: 6
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 5.30
    std_over_seeds: 1.06
    mean_final_over_seeds: 0.90
    mean_over_episodes_and_seeds: 1.25
    mean_held_out_best: 1.80
    mean_held_out_last: 1.08
  - learner: esfq-extended-action-feedback
    delay: 7
    seeds: 10
    max_over_seeds: 4.00
    mean_over_seeds: 4.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.30
    mean_over_episodes_and_seeds: 0.51
    mean_held_out_best: 1.61
    mean_held_out_last: 0.77
  - learner: esfq-extended-action-feedback
    delay: 8
    seeds: 10
    max_over_seeds: 3.00
    mean_over_seeds: 2.00
    std_over_seeds: 0.47
    mean_final_over_seeds: 0.20
    mean_over_episodes_and_seeds: 0.30
    mean_held_out_best: 0.91
    mean_held_out_last: 0.45
  - learner: esfq-extended-action-feedback
    delay: 9
    seeds: 10
    max_over_seeds: 3.00
    mean_over_seeds: 2.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.50
    mean_over_episodes_and_seeds: 0.52
    mean_held_out_best: 0.37
    mean_held_out_last: 0.40
  - learner: esfq-extended-action-feedback
    delay: 10
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.10
    std_over_seeds: 0.57
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.04
    mean_held_out_best: 0.32
    mean_held_out_last: 0.27
  - learner: esfq-extended-action-feedback
    delay: 11
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.40
    std_over_seeds: 0.70
    mean_final_over_seeds: 0.20
    mean_over_episodes_and_seeds: 0.16
    mean_held_out_best: 0.20
    mean_held_out_last: 0.22
  - learner: esfq-extended-action-feedback
    delay: 12
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.20
    mean_over_episodes_and_seeds: 0.13
    mean_held_out_best: 0.29
    mean_held_out_last: 0.18
  - learner: esfq-extended-action-feedback
    delay: 13
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.90
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.02
    mean_held_out_best: 0.15
    mean_held_out_last: 0.22
  - learner: esfq-extended-action-feedback
    delay: 14
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.90
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.02
    mean_held_out_best: 0.20
    mean_held_out_last: 0.26
  - learner: esfq-extended-action-feedback
    delay: 15
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.53
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.14
    mean_held_out_last: 0.10
  - learner: esfq-extended-action-feedback
    delay: 16
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.60
    std_over_seeds: 0.52
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.03
    mean_held_out_last: 0.12
  - learner: esfq-extended-action-feedback
    delay: 17
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.20
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.13
    mean_held_out_last: 0.17
  - learner: esfq-extended-action-feedback
    delay: 18
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.53
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.07
    mean_held_out_last: 0.05
  - learner: esfq-extended-action-feedback
    delay: 19
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.08
    mean_held_out_best: 0.02
    mean_held_out_last: 0.01
  - learner: esfq-extended-action-feedback
    delay: 20
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.60
    std_over_seeds: 0.52
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.07
    mean_held_out_last: 0.05
  - learner: esfq-extended-action-feedback
    delay: 21
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.60
    std_over_seeds: 0.52
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.10
    mean_held_out_last: 0.07
  - learner: esfq-extended-action-feedback
    delay: 22
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.05
    mean_held_out_last: 0.02
  - learner: esfq-extended-action-feedback
    delay: 23
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.12
    mean_held_out_last: 0.05
  - learner: esfq-extended-action-feedback
    delay: 24
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-extended-action-feedback
    delay: 25
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.05
    mean_held_out_last: 0.01
  - learner: esfq-extended-action-feedback
    delay: 26
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.01
  - learner: esfq-extended-action-feedback
    delay: 27
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-extended-action-feedback
    delay: 28
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.01
    mean_held_out_last: 0.00
  - learner: esfq-extended-action-feedback
    delay: 29
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-extended-action-feedback
    delay: 30
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-searched
    delay: 0
    seeds: 10
    max_over_seeds: 51.00
    mean_over_seeds: 12.20
    std_over_seeds: 13.72
    mean_final_over_seeds: 6.60
    mean_over_episodes_and_seeds: 5.81
    mean_held_out_best: 8.70
    mean_held_out_last: 3.39
  - learner: esfq-searched
    delay: 1
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 7.60
    std_over_seeds: 3.78
    mean_final_over_seeds: 4.60
    mean_over_episodes_and_seeds: 4.49
    mean_held_out_best: 3.75
    mean_held_out_last: 2.09
  - learner: esfq-searched
    delay: 2
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 5.40
    std_over_seeds: 1.78
    mean_final_over_seeds: 3.80
    mean_over_episodes_and_seeds: 3.74
    mean_held_out_best: 2.67
    mean_held_out_last: 1.92
  - learner: esfq-searched
    delay: 3
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 5.40
    std_over_seeds: 1.51
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 3.84
    mean_held_out_best: 3.56
    mean_held_out_last: 2.10
  - learner: esfq-searched
    delay: 4
    seeds: 10
    max_over_seeds: 4.00
    mean_over_seeds: 2.60
    std_over_seeds: 0.84
    mean_final_over_seeds: 1.90
    mean_over_episodes_and_seeds: 1.85
    mean_held_out_best: 1.65
    mean_held_out_last: 1.75
  - learner: esfq-searched
    delay: 5
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 3.60
    std_over_seeds: 0.97
    mean_final_over_seeds: 2.50
    mean_over_episodes_and_seeds: 2.33
    mean_held_out_best: 2.15
    mean_held_out_last: 1.93
  - learner: esfq-searched
    delay: 6
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 5.30
    std_over_seeds: 1.06
    mean_final_over_seeds: 1.00
    mean_over_episodes_and_seeds: 1.42
    mean_held_out_best: 2.01
    mean_held_out_last: 1.14
  - learner: esfq-searched
    delay: 7
    seeds: 10
    max_over_seeds: 4.00
    mean_over_seeds: 3.70
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.70
    mean_over_episodes_and_seeds: 0.65
    mean_held_out_best: 1.82
    mean_held_out_last: 0.78
  - learner: esfq-searched
    delay: 8
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.47
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.03
    mean_held_out_best: 0.48
    mean_held_out_last: 0.43
  - learner: esfq-searched
    delay: 9
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.90
    mean_over_episodes_and_seeds: 0.85
    mean_held_out_best: 0.27
    mean_held_out_last: 0.19
  - learner: esfq-searched
    delay: 10
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.20
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.10
    mean_over_episodes_and_seeds: 0.08
    mean_held_out_best: 0.51
    mean_held_out_last: 0.25
  - learner: esfq-searched
    delay: 11
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.90
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.50
    mean_over_episodes_and_seeds: 0.51
    mean_held_out_best: 0.12
    mean_held_out_last: 0.20
  - learner: esfq-searched
    delay: 12
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.70
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.20
    mean_over_episodes_and_seeds: 0.22
    mean_held_out_best: 0.26
    mean_held_out_last: 0.21
  - learner: esfq-searched
    delay: 13
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.53
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.15
    mean_held_out_last: 0.20
  - learner: esfq-searched
    delay: 14
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.90
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.04
    mean_held_out_best: 0.24
    mean_held_out_last: 0.26
  - learner: esfq-searched
    delay: 15
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.30
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.15
    mean_held_out_last: 0.11
  - learner: esfq-searched
    delay: 16
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.60
    std_over_seeds: 0.52
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.06
    mean_held_out_last: 0.07
  - learner: esfq-searched
    delay: 17
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.90
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.13
    mean_held_out_last: 0.11
  - learner: esfq-searched
    delay: 18
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.40
    std_over_seeds: 0.52
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.07
    mean_held_out_last: 0.10
  - learner: esfq-searched
    delay: 19
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.70
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.10
    mean_over_episodes_and_seeds: 0.09
    mean_held_out_best: 0.05
    mean_held_out_last: 0.00
  - learner: esfq-searched
    delay: 20
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.10
    mean_over_episodes_and_seeds: 0.03
    mean_held_out_best: 0.08
    mean_held_out_last: 0.12
  - learner: esfq-searched
    delay: 21
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.70
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.11
    mean_held_out_last: 0.09
  - learner: esfq-searched
    delay: 22
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.06
    mean_held_out_last: 0.05
  - learner: esfq-searched
    delay: 23
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.15
    mean_held_out_last: 0.11
  - learner: esfq-searched
    delay: 24
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-searched
    delay: 25
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.06
    mean_held_out_last: 0.02
  - learner: esfq-searched
    delay: 26
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-searched
    delay: 27
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-searched
    delay: 28
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-searched
    delay: 29
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-searched
    delay: 30
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-washout-1
    delay: 0
    seeds: 10
    max_over_seeds: 17.00
    mean_over_seeds: 10.80
    std_over_seeds: 4.39
    mean_final_over_seeds: 5.90
    mean_over_episodes_and_seeds: 5.72
    mean_held_out_best: 6.54
    mean_held_out_last: 3.81
  - learner: esfq-washout-1
    delay: 1
    seeds: 10
    max_over_seeds: 20.00
    mean_over_seeds: 9.10
    std_over_seeds: 4.25
    mean_final_over_seeds: 5.00
    mean_over_episodes_and_seeds: 4.10
    mean_held_out_best: 4.38
    mean_held_out_last: 2.93
  - learner: esfq-washout-1
    delay: 2
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 6.50
    std_over_seeds: 2.72
    mean_final_over_seeds: 3.80
    mean_over_episodes_and_seeds: 3.23
    mean_held_out_best: 3.31
    mean_held_out_last: 2.02
  - learner: esfq-washout-1
    delay: 3
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 6.80
    std_over_seeds: 2.04
    mean_final_over_seeds: 2.90
    mean_over_episodes_and_seeds: 2.82
    mean_held_out_best: 3.09
    mean_held_out_last: 2.01
  - learner: esfq-washout-1
    delay: 4
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 5.40
    std_over_seeds: 1.07
    mean_final_over_seeds: 1.70
    mean_over_episodes_and_seeds: 1.82
    mean_held_out_best: 2.47
    mean_held_out_last: 1.58
  - learner: esfq-washout-1
    delay: 5
    seeds: 10
    max_over_seeds: 5.00
    mean_over_seeds: 3.70
    std_over_seeds: 0.82
    mean_final_over_seeds: 3.00
    mean_over_episodes_and_seeds: 2.51
    mean_held_out_best: 2.13
    mean_held_out_last: 2.26
  - learner: esfq-washout-1
    delay: 6
    seeds: 10
    max_over_seeds: 5.00
    mean_over_seeds: 4.10
    std_over_seeds: 0.88
    mean_final_over_seeds: 1.10
    mean_over_episodes_and_seeds: 0.97
    mean_held_out_best: 1.50
    mean_held_out_last: 1.02
  - learner: esfq-washout-1
    delay: 7
    seeds: 10
    max_over_seeds: 4.00
    mean_over_seeds: 2.90
    std_over_seeds: 0.74
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.07
    mean_held_out_best: 1.58
    mean_held_out_last: 0.60
  - learner: esfq-washout-1
    delay: 8
    seeds: 10
    max_over_seeds: 3.00
    mean_over_seeds: 1.30
    std_over_seeds: 0.95
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.05
    mean_held_out_best: 0.48
    mean_held_out_last: 0.46
  - learner: esfq-washout-1
    delay: 9
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.40
    std_over_seeds: 0.52
    mean_final_over_seeds: 0.80
    mean_over_episodes_and_seeds: 0.75
    mean_held_out_best: 0.34
    mean_held_out_last: 0.19
  - learner: esfq-washout-1
    delay: 10
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.20
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.30
    mean_held_out_last: 0.20
  - learner: esfq-washout-1
    delay: 11
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.20
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.08
    mean_held_out_best: 0.12
    mean_held_out_last: 0.29
  - learner: esfq-washout-1
    delay: 12
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.70
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.10
    mean_over_episodes_and_seeds: 0.09
    mean_held_out_best: 0.33
    mean_held_out_last: 0.21
  - learner: esfq-washout-1
    delay: 13
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.80
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.02
    mean_held_out_best: 0.13
    mean_held_out_last: 0.19
  - learner: esfq-washout-1
    delay: 14
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.70
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.17
    mean_held_out_last: 0.37
  - learner: esfq-washout-1
    delay: 15
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.16
    mean_held_out_last: 0.11
  - learner: esfq-washout-1
    delay: 16
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.40
    std_over_seeds: 0.52
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.05
    mean_held_out_last: 0.09
  - learner: esfq-washout-1
    delay: 17
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.20
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.17
    mean_held_out_last: 0.18
  - learner: esfq-washout-1
    delay: 18
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.10
    mean_held_out_last: 0.08
  - learner: esfq-washout-1
    delay: 19
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.53
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.05
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-washout-1
    delay: 20
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.30
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.07
    mean_held_out_last: 0.10
  - learner: esfq-washout-1
    delay: 21
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.07
    mean_held_out_last: 0.10
  - learner: esfq-washout-1
    delay: 22
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.04
    mean_held_out_last: 0.00
  - learner: esfq-washout-1
    delay: 23
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.10
    mean_held_out_last: 0.10
  - learner: esfq-washout-1
    delay: 24
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-washout-1
    delay: 25
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.04
    mean_held_out_last: 0.00
  - learner: esfq-washout-1
    delay: 26
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.01
  - learner: esfq-washout-1
    delay: 27
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-washout-1
    delay: 28
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-washout-1
    delay: 29
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: esfq-washout-1
    delay: 30
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: nfq-augmented
    delay: 0
    seeds: 10
    max_over_seeds: 100.00
    mean_over_seeds: 58.70
    std_over_seeds: 37.62
    mean_final_over_seeds: 28.40
    mean_over_episodes_and_seeds: 16.13
    mean_held_out_best: 57.33
    mean_held_out_last: 27.62
  - learner: nfq-augmented
    delay: 1
    seeds: 10
    max_over_seeds: 63.00
    mean_over_seeds: 28.40
    std_over_seeds: 17.94
    mean_final_over_seeds: 6.60
    mean_over_episodes_and_seeds: 6.96
    mean_held_out_best: 21.98
    mean_held_out_last: 5.88
  - learner: nfq-augmented
    delay: 2
    seeds: 10
    max_over_seeds: 83.00
    mean_over_seeds: 30.80
    std_over_seeds: 28.20
    mean_final_over_seeds: 15.90
    mean_over_episodes_and_seeds: 7.91
    mean_held_out_best: 24.99
    mean_held_out_last: 14.18
  - learner: nfq-augmented
    delay: 3
    seeds: 10
    max_over_seeds: 47.00
    mean_over_seeds: 13.70
    std_over_seeds: 11.81
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 4.08
    mean_held_out_best: 9.43
    mean_held_out_last: 3.21
  - learner: nfq-augmented
    delay: 4
    seeds: 10
    max_over_seeds: 19.00
    mean_over_seeds: 10.20
    std_over_seeds: 4.02
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 3.02
    mean_held_out_best: 5.53
    mean_held_out_last: 3.31
  - learner: nfq-augmented
    delay: 5
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 6.70
    std_over_seeds: 1.64
    mean_final_over_seeds: 3.20
    mean_over_episodes_and_seeds: 1.80
    mean_held_out_best: 2.44
    mean_held_out_last: 2.32
  - learner: nfq-augmented
    delay: 6
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 5.40
    std_over_seeds: 1.43
    mean_final_over_seeds: 0.90
    mean_over_episodes_and_seeds: 1.36
    mean_held_out_best: 1.71
    mean_held_out_last: 0.93
  - learner: nfq-augmented
    delay: 7
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 4.40
    std_over_seeds: 1.17
    mean_final_over_seeds: 1.50
    mean_over_episodes_and_seeds: 0.59
    mean_held_out_best: 1.56
    mean_held_out_last: 0.99
  - learner: nfq-augmented
    delay: 8
    seeds: 10
    max_over_seeds: 3.00
    mean_over_seeds: 2.00
    std_over_seeds: 0.67
    mean_final_over_seeds: 0.30
    mean_over_episodes_and_seeds: 0.24
    mean_held_out_best: 0.67
    mean_held_out_last: 0.38
  - learner: nfq-augmented
    delay: 9
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 2.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.30
    mean_over_episodes_and_seeds: 0.33
    mean_held_out_best: 0.42
    mean_held_out_last: 0.34
  - learner: nfq-augmented
    delay: 10
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.14
    mean_held_out_best: 0.32
    mean_held_out_last: 0.38
  - learner: nfq-augmented
    delay: 11
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.30
    std_over_seeds: 0.67
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.09
    mean_held_out_best: 0.21
    mean_held_out_last: 0.23
  - learner: nfq-augmented
    delay: 12
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.10
    mean_held_out_best: 0.25
    mean_held_out_last: 0.19
  - learner: nfq-augmented
    delay: 13
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.60
    std_over_seeds: 0.52
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.15
    mean_held_out_last: 0.21
  - learner: nfq-augmented
    delay: 14
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.70
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.21
    mean_held_out_last: 0.12
  - learner: nfq-augmented
    delay: 15
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.70
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.11
    mean_held_out_last: 0.11
  - learner: nfq-augmented
    delay: 16
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.90
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.02
    mean_held_out_best: 0.10
    mean_held_out_last: 0.06
  - learner: nfq-augmented
    delay: 17
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.90
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.03
    mean_held_out_best: 0.08
    mean_held_out_last: 0.11
  - learner: nfq-augmented
    delay: 18
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.04
    mean_held_out_best: 0.05
    mean_held_out_last: 0.07
  - learner: nfq-augmented
    delay: 19
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.80
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.07
    mean_held_out_best: 0.03
    mean_held_out_last: 0.03
  - learner: nfq-augmented
    delay: 20
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.80
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.07
    mean_held_out_best: 0.04
    mean_held_out_last: 0.09
  - learner: nfq-augmented
    delay: 21
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.70
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.02
    mean_held_out_best: 0.13
    mean_held_out_last: 0.06
  - learner: nfq-augmented
    delay: 22
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.08
    mean_held_out_last: 0.01
  - learner: nfq-augmented
    delay: 23
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.14
    mean_held_out_last: 0.01
  - learner: nfq-augmented
    delay: 24
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.02
  - learner: nfq-augmented
    delay: 25
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.04
    mean_held_out_last: 0.00
  - learner: nfq-augmented
    delay: 26
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.01
    mean_held_out_last: 0.00
  - learner: nfq-augmented
    delay: 27
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.02
  - learner: nfq-augmented
    delay: 28
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: nfq-augmented
    delay: 29
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: nfq-augmented
    delay: 30
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.01
  - learner: nfq-delay-line
    delay: 0
    seeds: 10
    max_over_seeds: 98.00
    mean_over_seeds: 62.10
    std_over_seeds: 35.89
    mean_final_over_seeds: 17.40
    mean_over_episodes_and_seeds: 13.05
    mean_held_out_best: 58.47
    mean_held_out_last: 18.20
  - learner: nfq-delay-line
    delay: 1
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 10.60
    std_over_seeds: 1.51
    mean_final_over_seeds: 4.80
    mean_over_episodes_and_seeds: 4.03
    mean_held_out_best: 5.77
    mean_held_out_last: 3.86
  - learner: nfq-delay-line
    delay: 2
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 7.30
    std_over_seeds: 1.25
    mean_final_over_seeds: 3.30
    mean_over_episodes_and_seeds: 2.89
    mean_held_out_best: 3.45
    mean_held_out_last: 2.64
  - learner: nfq-delay-line
    delay: 3
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 8.20
    std_over_seeds: 1.03
    mean_final_over_seeds: 3.60
    mean_over_episodes_and_seeds: 2.82
    mean_held_out_best: 3.50
    mean_held_out_last: 2.37
  - learner: nfq-delay-line
    delay: 4
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 6.90
    std_over_seeds: 0.99
    mean_final_over_seeds: 2.90
    mean_over_episodes_and_seeds: 2.31
    mean_held_out_best: 2.61
    mean_held_out_last: 2.01
  - learner: nfq-delay-line
    delay: 5
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 6.20
    std_over_seeds: 0.63
    mean_final_over_seeds: 2.10
    mean_over_episodes_and_seeds: 2.11
    mean_held_out_best: 2.24
    mean_held_out_last: 1.78
  - learner: nfq-delay-line
    delay: 6
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 5.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 1.00
    mean_over_episodes_and_seeds: 1.60
    mean_held_out_best: 1.69
    mean_held_out_last: 0.91
  - learner: nfq-delay-line
    delay: 7
    seeds: 10
    max_over_seeds: 5.00
    mean_over_seeds: 4.00
    std_over_seeds: 0.67
    mean_final_over_seeds: 0.50
    mean_over_episodes_and_seeds: 0.77
    mean_held_out_best: 1.69
    mean_held_out_last: 0.77
  - learner: nfq-delay-line
    delay: 8
    seeds: 10
    max_over_seeds: 3.00
    mean_over_seeds: 2.10
    std_over_seeds: 0.57
    mean_final_over_seeds: 0.70
    mean_over_episodes_and_seeds: 0.29
    mean_held_out_best: 0.68
    mean_held_out_last: 0.60
  - learner: nfq-delay-line
    delay: 9
    seeds: 10
    max_over_seeds: 3.00
    mean_over_seeds: 2.00
    std_over_seeds: 0.47
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.27
    mean_held_out_best: 0.60
    mean_held_out_last: 0.26
  - learner: nfq-delay-line
    delay: 10
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.60
    std_over_seeds: 0.52
    mean_final_over_seeds: 0.10
    mean_over_episodes_and_seeds: 0.13
    mean_held_out_best: 0.39
    mean_held_out_last: 0.29
  - learner: nfq-delay-line
    delay: 11
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.50
    std_over_seeds: 0.53
    mean_final_over_seeds: 0.40
    mean_over_episodes_and_seeds: 0.24
    mean_held_out_best: 0.22
    mean_held_out_last: 0.19
  - learner: nfq-delay-line
    delay: 12
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.20
    mean_over_episodes_and_seeds: 0.21
    mean_held_out_best: 0.30
    mean_held_out_last: 0.26
  - learner: nfq-delay-line
    delay: 13
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.40
    std_over_seeds: 0.52
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.24
    mean_held_out_last: 0.24
  - learner: nfq-delay-line
    delay: 14
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.53
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.22
    mean_held_out_last: 0.14
  - learner: nfq-delay-line
    delay: 15
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.30
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.13
    mean_held_out_last: 0.15
  - learner: nfq-delay-line
    delay: 16
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.30
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.06
    mean_held_out_last: 0.08
  - learner: nfq-delay-line
    delay: 17
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.53
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.16
    mean_held_out_last: 0.07
  - learner: nfq-delay-line
    delay: 18
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.80
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.10
    mean_held_out_last: 0.08
  - learner: nfq-delay-line
    delay: 19
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.90
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.04
    mean_held_out_best: 0.02
    mean_held_out_last: 0.03
  - learner: nfq-delay-line
    delay: 20
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.20
    mean_over_episodes_and_seeds: 0.08
    mean_held_out_best: 0.05
    mean_held_out_last: 0.05
  - learner: nfq-delay-line
    delay: 21
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.90
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.06
    mean_held_out_best: 0.13
    mean_held_out_last: 0.04
  - learner: nfq-delay-line
    delay: 22
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.06
    mean_held_out_last: 0.02
  - learner: nfq-delay-line
    delay: 23
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.15
    mean_held_out_last: 0.17
  - learner: nfq-delay-line
    delay: 24
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: nfq-delay-line
    delay: 25
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.02
    mean_held_out_last: 0.03
  - learner: nfq-delay-line
    delay: 26
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.01
  - learner: nfq-delay-line
    delay: 27
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.02
  - learner: nfq-delay-line
    delay: 28
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: nfq-delay-line
    delay: 29
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: nfq-delay-line
    delay: 30
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: nfq-memoryless
    delay: 0
    seeds: 10
    max_over_seeds: 99.00
    mean_over_seeds: 51.70
    std_over_seeds: 28.47
    mean_final_over_seeds: 10.10
    mean_over_episodes_and_seeds: 9.78
    mean_held_out_best: 48.77
    mean_held_out_last: 9.84
  - learner: nfq-memoryless
    delay: 1
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 11.60
    std_over_seeds: 2.32
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 4.59
    mean_held_out_best: 6.55
    mean_held_out_last: 3.65
  - learner: nfq-memoryless
    delay: 2
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 7.70
    std_over_seeds: 1.42
    mean_final_over_seeds: 3.30
    mean_over_episodes_and_seeds: 3.12
    mean_held_out_best: 3.97
    mean_held_out_last: 2.80
  - learner: nfq-memoryless
    delay: 3
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 7.20
    std_over_seeds: 1.69
    mean_final_over_seeds: 3.30
    mean_over_episodes_and_seeds: 2.85
    mean_held_out_best: 3.48
    mean_held_out_last: 2.50
  - learner: nfq-memoryless
    delay: 4
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 6.50
    std_over_seeds: 1.08
    mean_final_over_seeds: 1.80
    mean_over_episodes_and_seeds: 1.89
    mean_held_out_best: 2.75
    mean_held_out_last: 1.38
  - learner: nfq-memoryless
    delay: 5
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 5.20
    std_over_seeds: 1.55
    mean_final_over_seeds: 2.00
    mean_over_episodes_and_seeds: 2.00
    mean_held_out_best: 2.22
    mean_held_out_last: 1.53
  - learner: nfq-memoryless
    delay: 6
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 5.20
    std_over_seeds: 0.79
    mean_final_over_seeds: 1.30
    mean_over_episodes_and_seeds: 1.42
    mean_held_out_best: 1.40
    mean_held_out_last: 1.09
  - learner: nfq-memoryless
    delay: 7
    seeds: 10
    max_over_seeds: 5.00
    mean_over_seeds: 3.70
    std_over_seeds: 0.82
    mean_final_over_seeds: 0.50
    mean_over_episodes_and_seeds: 0.80
    mean_held_out_best: 1.52
    mean_held_out_last: 0.78
  - learner: nfq-memoryless
    delay: 8
    seeds: 10
    max_over_seeds: 3.00
    mean_over_seeds: 2.30
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.50
    mean_over_episodes_and_seeds: 0.39
    mean_held_out_best: 0.44
    mean_held_out_last: 0.60
  - learner: nfq-memoryless
    delay: 9
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 2.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.20
    mean_over_episodes_and_seeds: 0.42
    mean_held_out_best: 0.44
    mean_held_out_last: 0.43
  - learner: nfq-memoryless
    delay: 10
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.30
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.30
    mean_over_episodes_and_seeds: 0.07
    mean_held_out_best: 0.27
    mean_held_out_last: 0.47
  - learner: nfq-memoryless
    delay: 11
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.70
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.21
    mean_held_out_best: 0.24
    mean_held_out_last: 0.19
  - learner: nfq-memoryless
    delay: 12
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.22
    mean_held_out_best: 0.29
    mean_held_out_last: 0.14
  - learner: nfq-memoryless
    delay: 13
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.02
    mean_held_out_best: 0.20
    mean_held_out_last: 0.17
  - learner: nfq-memoryless
    delay: 14
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.80
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.19
    mean_held_out_last: 0.25
  - learner: nfq-memoryless
    delay: 15
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.30
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.15
    mean_held_out_last: 0.10
  - learner: nfq-memoryless
    delay: 16
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.53
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.08
    mean_held_out_last: 0.05
  - learner: nfq-memoryless
    delay: 17
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.20
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.10
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.16
    mean_held_out_last: 0.18
  - learner: nfq-memoryless
    delay: 18
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.80
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.07
    mean_held_out_last: 0.05
  - learner: nfq-memoryless
    delay: 19
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.04
    mean_held_out_best: 0.02
    mean_held_out_last: 0.03
  - learner: nfq-memoryless
    delay: 20
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.04
    mean_held_out_best: 0.06
    mean_held_out_last: 0.07
  - learner: nfq-memoryless
    delay: 21
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.02
    mean_held_out_best: 0.13
    mean_held_out_last: 0.05
  - learner: nfq-memoryless
    delay: 22
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.05
    mean_held_out_last: 0.04
  - learner: nfq-memoryless
    delay: 23
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.12
    mean_held_out_last: 0.07
  - learner: nfq-memoryless
    delay: 24
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: nfq-memoryless
    delay: 25
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.03
    mean_held_out_last: 0.03
  - learner: nfq-memoryless
    delay: 26
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: nfq-memoryless
    delay: 27
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: nfq-memoryless
    delay: 28
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: nfq-memoryless
    delay: 29
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
  - learner: nfq-memoryless
    delay: 30
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.00
    mean_held_out_last: 0.00
