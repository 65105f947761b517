# working-reading (full profile): the numbers its figure shows; floats to 2 decimals
target: working-reading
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
    mean_max_goal_reach_pct: 38.80
    ci95_low: 13.80
    ci95_high: 77.79
  - learner: esfq
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 12.20
    ci95_low: 7.71
    ci95_high: 34.00
  - learner: esfq
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 7.90
    ci95_low: 7.19
    ci95_high: 9.23
  - learner: esfq
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 8.20
    ci95_low: 7.42
    ci95_high: 9.25
  - learner: esfq
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 7.10
    ci95_low: 7.00
    ci95_high: 8.00
  - learner: esfq
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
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
    seeds: 20
    mean_max_goal_reach_pct: 83.45
    ci95_low: 73.37
    ci95_high: 89.94
  - learner: esfq-action-feedback
    delay: 1
    seeds: 20
    mean_max_goal_reach_pct: 77.50
    ci95_low: 63.16
    ci95_high: 85.91
  - learner: esfq-action-feedback
    delay: 2
    seeds: 20
    mean_max_goal_reach_pct: 28.05
    ci95_low: 20.14
    ci95_high: 41.53
  - learner: esfq-action-feedback
    delay: 3
    seeds: 20
    mean_max_goal_reach_pct: 11.10
    ci95_low: 9.94
    ci95_high: 12.32
  - learner: esfq-action-feedback
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 7.70
    ci95_low: 7.18
    ci95_high: 8.38
  - learner: esfq-action-feedback
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 7.10
    ci95_low: 7.00
    ci95_high: 8.00
  - learner: esfq-action-feedback
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 7.10
    ci95_low: 7.00
    ci95_high: 8.00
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
    mean_max_goal_reach_pct: 99.70
    ci95_low: 97.00
    ci95_high: 100.00
  - learner: esfq-extended
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 36.20
    ci95_low: 28.41
    ci95_high: 46.04
  - learner: esfq-extended
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 10.20
    ci95_low: 9.64
    ci95_high: 11.07
  - learner: esfq-extended
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 9.00
    ci95_low: 8.37
    ci95_high: 9.58
  - learner: esfq-extended
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 7.80
    ci95_low: 7.00
    ci95_high: 8.00
  - learner: esfq-extended
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 7.30
    ci95_low: 7.02
    ci95_high: 8.00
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
    seeds: 20
    mean_max_goal_reach_pct: 100.00
    ci95_low: 100.00
    ci95_high: 100.00
  - learner: esfq-extended-action-feedback
    delay: 1
    seeds: 20
    mean_max_goal_reach_pct: 99.75
    ci95_low: 98.00
    ci95_high: 99.97
  - learner: esfq-extended-action-feedback
    delay: 2
    seeds: 20
    mean_max_goal_reach_pct: 88.10
    ci95_low: 81.89
    ci95_high: 91.38
  - learner: esfq-extended-action-feedback
    delay: 3
    seeds: 20
    mean_max_goal_reach_pct: 14.40
    ci95_low: 13.31
    ci95_high: 16.52
  - learner: esfq-extended-action-feedback
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 8.00
    ci95_low: 8.00
    ci95_high: 8.00
  - learner: esfq-extended-action-feedback
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 7.30
    ci95_low: 7.02
    ci95_high: 8.00
  - learner: esfq-extended-action-feedback
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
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
    mean_max_goal_reach_pct: 29.30
    ci95_low: 11.05
    ci95_high: 99.00
  - learner: esfq-searched
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 11.20
    ci95_low: 8.02
    ci95_high: 26.35
  - learner: esfq-searched
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 8.30
    ci95_low: 7.81
    ci95_high: 9.28
  - learner: esfq-searched
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 8.40
    ci95_low: 7.69
    ci95_high: 9.05
  - learner: esfq-searched
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 7.10
    ci95_low: 7.00
    ci95_high: 8.00
  - learner: esfq-searched
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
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
    mean_max_goal_reach_pct: 6.30
    ci95_low: 0.00
    ci95_high: 7.00
  - learner: esfq-searched
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
  - learner: esfq-washout-1
    delay: 0
    seeds: 20
    mean_max_goal_reach_pct: 89.00
    ci95_low: 70.95
    ci95_high: 95.66
  - learner: esfq-washout-1
    delay: 1
    seeds: 20
    mean_max_goal_reach_pct: 25.95
    ci95_low: 21.91
    ci95_high: 30.16
  - learner: esfq-washout-1
    delay: 2
    seeds: 20
    mean_max_goal_reach_pct: 10.80
    ci95_low: 10.12
    ci95_high: 11.49
  - learner: esfq-washout-1
    delay: 3
    seeds: 20
    mean_max_goal_reach_pct: 8.95
    ci95_low: 8.50
    ci95_high: 9.55
  - learner: esfq-washout-1
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 7.60
    ci95_low: 7.11
    ci95_high: 7.92
  - learner: esfq-washout-1
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 7.20
    ci95_low: 7.00
    ci95_high: 8.00
  - learner: esfq-washout-1
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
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
    seeds: 20
    mean_max_goal_reach_pct: 100.00
    ci95_low: 100.00
    ci95_high: 100.00
  - learner: nfq-augmented
    delay: 1
    seeds: 20
    mean_max_goal_reach_pct: 100.00
    ci95_low: 100.00
    ci95_high: 100.00
  - learner: nfq-augmented
    delay: 2
    seeds: 20
    mean_max_goal_reach_pct: 98.30
    ci95_low: 96.45
    ci95_high: 98.91
  - learner: nfq-augmented
    delay: 3
    seeds: 20
    mean_max_goal_reach_pct: 68.70
    ci95_low: 67.18
    ci95_high: 69.83
  - learner: nfq-augmented
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 30.40
    ci95_low: 26.11
    ci95_high: 36.91
  - learner: nfq-augmented
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 11.10
    ci95_low: 10.02
    ci95_high: 12.93
  - learner: nfq-augmented
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 7.70
    ci95_low: 7.00
    ci95_high: 7.98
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
    mean_max_goal_reach_pct: 49.40
    ci95_low: 41.41
    ci95_high: 57.94
  - learner: nfq-delay-line
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 12.20
    ci95_low: 11.64
    ci95_high: 13.07
  - learner: nfq-delay-line
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 9.90
    ci95_low: 9.00
    ci95_high: 10.23
  - learner: nfq-delay-line
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 8.10
    ci95_low: 8.00
    ci95_high: 9.00
  - learner: nfq-delay-line
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 7.40
    ci95_low: 7.08
    ci95_high: 7.89
  - learner: nfq-delay-line
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 7.30
    ci95_low: 7.02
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
    mean_max_goal_reach_pct: 49.10
    ci95_low: 41.84
    ci95_high: 56.35
  - learner: nfq-memoryless
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 12.00
    ci95_low: 11.08
    ci95_high: 13.62
  - learner: nfq-memoryless
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 10.60
    ci95_low: 9.98
    ci95_high: 11.57
  - learner: nfq-memoryless
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 8.00
    ci95_low: 8.00
    ci95_high: 8.00
  - learner: nfq-memoryless
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 7.60
    ci95_low: 7.11
    ci95_high: 7.92
  - learner: nfq-memoryless
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 7.40
    ci95_low: 7.08
    ci95_high: 7.89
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
    difference_pct: -61.20
    ci95_low: -86.20
    ci95_high: -22.21
  - learner: esfq
    versus: nfq-delay-line
    delay: 1
    difference_pct: -37.20
    ci95_low: -46.08
    ci95_high: -26.29
  - learner: esfq
    versus: nfq-delay-line
    delay: 2
    difference_pct: -4.30
    ci95_low: -5.25
    ci95_high: -3.23
  - learner: esfq
    versus: nfq-delay-line
    delay: 3
    difference_pct: -1.70
    ci95_low: -2.55
    ci95_high: -0.65
  - learner: esfq
    versus: nfq-delay-line
    delay: 4
    difference_pct: -1.10
    ci95_low: -2.00
    ci95_high: -1.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 5
    difference_pct: -0.30
    ci95_low: -0.71
    ci95_high: 0.05
  - learner: esfq
    versus: nfq-delay-line
    delay: 6
    difference_pct: -0.30
    ci95_low: -1.00
    ci95_high: -0.02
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
    difference_pct: -16.55
    ci95_low: -26.63
    ci95_high: -10.06
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 1
    difference_pct: 28.10
    ci95_low: 13.18
    ci95_high: 38.86
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 2
    difference_pct: 15.85
    ci95_low: 7.92
    ci95_high: 29.20
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 3
    difference_pct: 1.20
    ci95_low: 0.00
    ci95_high: 2.46
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 4
    difference_pct: -0.40
    ci95_low: -0.93
    ci95_high: 0.44
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 5
    difference_pct: -0.30
    ci95_low: -0.71
    ci95_high: 0.05
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 6
    difference_pct: -0.20
    ci95_low: -0.75
    ci95_high: 0.13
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
    difference_pct: -0.30
    ci95_low: -3.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 1
    difference_pct: -13.20
    ci95_low: -23.62
    ci95_high: -2.24
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 2
    difference_pct: -2.00
    ci95_low: -2.85
    ci95_high: -1.15
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 3
    difference_pct: -0.90
    ci95_low: -1.60
    ci95_high: -0.23
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 4
    difference_pct: -0.30
    ci95_low: -2.00
    ci95_high: -0.04
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 5
    difference_pct: -0.10
    ci95_low: -0.57
    ci95_high: 0.37
  - learner: esfq-extended
    versus: nfq-delay-line
    delay: 6
    difference_pct: -0.30
    ci95_low: -1.00
    ci95_high: -0.02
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
    difference_pct: 50.35
    ci95_low: 41.85
    ci95_high: 58.31
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 2
    difference_pct: 75.90
    ci95_low: 69.80
    ci95_high: 79.24
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 3
    difference_pct: 4.50
    ci95_low: 3.37
    ci95_high: 6.56
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 4
    difference_pct: -0.10
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 5
    difference_pct: -0.10
    ci95_low: -0.57
    ci95_high: 0.37
  - learner: esfq-extended-action-feedback
    versus: nfq-delay-line
    delay: 6
    difference_pct: -0.30
    ci95_low: -1.00
    ci95_high: -0.02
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
    difference_pct: -70.70
    ci95_low: -88.95
    ci95_high: -1.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 1
    difference_pct: -38.20
    ci95_low: -46.82
    ci95_high: -28.77
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 2
    difference_pct: -3.90
    ci95_low: -4.72
    ci95_high: -3.08
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 3
    difference_pct: -1.50
    ci95_low: -2.28
    ci95_high: -0.75
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 4
    difference_pct: -1.10
    ci95_low: -2.00
    ci95_high: -1.00
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 5
    difference_pct: -0.30
    ci95_low: -0.71
    ci95_high: 0.05
  - learner: esfq-searched
    versus: nfq-delay-line
    delay: 6
    difference_pct: -0.30
    ci95_low: -1.00
    ci95_high: -0.02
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
    difference_pct: -0.70
    ci95_low: -7.00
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
    difference_pct: -11.00
    ci95_low: -29.05
    ci95_high: -4.34
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 1
    difference_pct: -23.45
    ci95_low: -32.49
    ci95_high: -14.77
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 2
    difference_pct: -1.40
    ci95_low: -2.34
    ci95_high: -0.56
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 3
    difference_pct: -0.95
    ci95_low: -1.53
    ci95_high: -0.26
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 4
    difference_pct: -0.50
    ci95_low: -0.93
    ci95_high: -0.12
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 5
    difference_pct: -0.20
    ci95_low: -0.60
    ci95_high: 0.26
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 6
    difference_pct: -0.30
    ci95_low: -1.00
    ci95_high: -0.02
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
    difference_pct: 50.60
    ci95_low: 42.06
    ci95_high: 58.61
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 2
    difference_pct: 86.10
    ci95_low: 84.50
    ci95_high: 86.92
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 3
    difference_pct: 58.80
    ci95_low: 57.29
    ci95_high: 59.99
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 4
    difference_pct: 22.30
    ci95_low: 18.02
    ci95_high: 28.81
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 5
    difference_pct: 3.70
    ci95_low: 2.60
    ci95_high: 5.47
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 6
    difference_pct: 0.40
    ci95_low: -0.21
    ci95_high: 0.77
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
    difference_pct: -0.30
    ci95_low: -10.39
    ci95_high: 9.60
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 2
    difference_pct: -0.20
    ci95_low: -1.29
    ci95_high: 1.22
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 3
    difference_pct: 0.70
    ci95_low: -0.01
    ci95_high: 1.69
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 4
    difference_pct: -0.10
    ci95_low: -1.00
    ci95_high: 0.00
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 5
    difference_pct: 0.20
    ci95_low: -0.31
    ci95_high: 0.64
  - learner: nfq-memoryless
    versus: nfq-delay-line
    delay: 6
    difference_pct: 0.10
    ci95_low: -0.37
    ci95_high: 0.57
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
    difference_pct: -61.20
    ci95_low: -86.20
    ci95_high: -22.21
  - learner: esfq
    versus: nfq-augmented
    delay: 1
    difference_pct: -87.80
    ci95_low: -92.29
    ci95_high: -66.00
  - learner: esfq
    versus: nfq-augmented
    delay: 2
    difference_pct: -90.40
    ci95_low: -91.36
    ci95_high: -88.74
  - learner: esfq
    versus: nfq-augmented
    delay: 3
    difference_pct: -60.50
    ci95_low: -61.87
    ci95_high: -58.85
  - learner: esfq
    versus: nfq-augmented
    delay: 4
    difference_pct: -23.40
    ci95_low: -29.91
    ci95_high: -19.11
  - learner: esfq
    versus: nfq-augmented
    delay: 5
    difference_pct: -4.00
    ci95_low: -5.80
    ci95_high: -2.90
  - learner: esfq
    versus: nfq-augmented
    delay: 6
    difference_pct: -0.70
    ci95_low: -0.98
    ci95_high: 0.00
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
    difference_pct: -16.55
    ci95_low: -26.63
    ci95_high: -10.06
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 1
    difference_pct: -22.50
    ci95_low: -36.84
    ci95_high: -14.09
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 2
    difference_pct: -70.25
    ci95_low: -78.22
    ci95_high: -56.85
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 3
    difference_pct: -57.60
    ci95_low: -59.22
    ci95_high: -55.80
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 4
    difference_pct: -22.70
    ci95_low: -29.16
    ci95_high: -18.39
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 5
    difference_pct: -4.00
    ci95_low: -5.80
    ci95_high: -2.90
  - learner: esfq-action-feedback
    versus: nfq-augmented
    delay: 6
    difference_pct: -0.60
    ci95_low: -0.92
    ci95_high: -0.05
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
    difference_pct: -0.30
    ci95_low: -3.00
    ci95_high: 0.00
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 1
    difference_pct: -63.80
    ci95_low: -71.59
    ci95_high: -53.96
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 2
    difference_pct: -88.10
    ci95_low: -88.93
    ci95_high: -86.52
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 3
    difference_pct: -59.70
    ci95_low: -60.94
    ci95_high: -58.13
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 4
    difference_pct: -22.60
    ci95_low: -29.09
    ci95_high: -18.32
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 5
    difference_pct: -3.80
    ci95_low: -5.57
    ci95_high: -2.68
  - learner: esfq-extended
    versus: nfq-augmented
    delay: 6
    difference_pct: -0.70
    ci95_low: -0.98
    ci95_high: 0.00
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
    difference_pct: -0.25
    ci95_low: -2.00
    ci95_high: -0.03
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 2
    difference_pct: -10.20
    ci95_low: -16.23
    ci95_high: -6.81
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 3
    difference_pct: -54.30
    ci95_low: -55.92
    ci95_high: -52.01
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 4
    difference_pct: -22.40
    ci95_low: -28.91
    ci95_high: -18.11
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 5
    difference_pct: -3.80
    ci95_low: -5.57
    ci95_high: -2.68
  - learner: esfq-extended-action-feedback
    versus: nfq-augmented
    delay: 6
    difference_pct: -0.70
    ci95_low: -0.98
    ci95_high: 0.00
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
    difference_pct: -70.70
    ci95_low: -88.95
    ci95_high: -1.00
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 1
    difference_pct: -88.80
    ci95_low: -91.98
    ci95_high: -73.65
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 2
    difference_pct: -90.00
    ci95_low: -90.80
    ci95_high: -88.33
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 3
    difference_pct: -60.30
    ci95_low: -61.56
    ci95_high: -58.70
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 4
    difference_pct: -23.40
    ci95_low: -29.91
    ci95_high: -19.11
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 5
    difference_pct: -4.00
    ci95_low: -5.80
    ci95_high: -2.90
  - learner: esfq-searched
    versus: nfq-augmented
    delay: 6
    difference_pct: -0.70
    ci95_low: -0.98
    ci95_high: 0.00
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
    difference_pct: -0.70
    ci95_low: -7.00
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
    difference_pct: -11.00
    ci95_low: -29.05
    ci95_high: -4.34
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 1
    difference_pct: -74.05
    ci95_low: -78.09
    ci95_high: -69.84
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 2
    difference_pct: -87.50
    ci95_low: -88.38
    ci95_high: -86.09
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 3
    difference_pct: -59.75
    ci95_low: -60.96
    ci95_high: -58.19
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 4
    difference_pct: -22.80
    ci95_low: -29.27
    ci95_high: -18.51
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 5
    difference_pct: -3.90
    ci95_low: -5.66
    ci95_high: -2.79
  - learner: esfq-washout-1
    versus: nfq-augmented
    delay: 6
    difference_pct: -0.70
    ci95_low: -0.98
    ci95_high: 0.00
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
    difference_pct: -50.60
    ci95_low: -58.59
    ci95_high: -42.06
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 2
    difference_pct: -86.10
    ci95_low: -86.92
    ci95_high: -84.50
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 3
    difference_pct: -58.80
    ci95_low: -59.99
    ci95_high: -57.28
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 4
    difference_pct: -22.30
    ci95_low: -28.80
    ci95_high: -18.02
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 5
    difference_pct: -3.70
    ci95_low: -5.47
    ci95_high: -2.60
  - learner: nfq-delay-line
    versus: nfq-augmented
    delay: 6
    difference_pct: -0.40
    ci95_low: -0.77
    ci95_high: 0.21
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
    difference_pct: -50.90
    ci95_low: -58.16
    ci95_high: -43.65
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 2
    difference_pct: -86.30
    ci95_low: -87.41
    ci95_high: -84.36
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 3
    difference_pct: -58.10
    ci95_low: -59.38
    ci95_high: -56.42
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 4
    difference_pct: -22.40
    ci95_low: -28.91
    ci95_high: -18.11
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 5
    difference_pct: -3.50
    ci95_low: -5.29
    ci95_high: -2.37
  - learner: nfq-memoryless
    versus: nfq-augmented
    delay: 6
    difference_pct: -0.30
    ci95_low: -0.70
    ci95_high: 0.24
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
    max_over_seeds: 94.00
    mean_over_seeds: 38.80
    std_over_seeds: 38.06
    mean_final_over_seeds: 8.10
    mean_over_episodes_and_seeds: 8.31
    mean_held_out_best: 35.66
    mean_held_out_last: 7.05
  - learner: esfq
    delay: 1
    seeds: 10
    max_over_seeds: 34.00
    mean_over_seeds: 12.20
    std_over_seeds: 8.78
    mean_final_over_seeds: 3.70
    mean_over_episodes_and_seeds: 3.71
    mean_held_out_best: 9.24
    mean_held_out_last: 4.78
  - learner: esfq
    delay: 2
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 7.90
    std_over_seeds: 1.20
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.37
    mean_held_out_best: 4.66
    mean_held_out_last: 4.24
  - learner: esfq
    delay: 3
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 8.20
    std_over_seeds: 1.23
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.07
    mean_held_out_best: 5.09
    mean_held_out_last: 3.70
  - learner: esfq
    delay: 4
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 4.34
    mean_held_out_best: 3.70
    mean_held_out_last: 4.13
  - learner: esfq
    delay: 5
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 3.00
    mean_over_episodes_and_seeds: 2.98
    mean_held_out_best: 4.12
    mean_held_out_last: 3.82
  - learner: esfq
    delay: 6
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.80
    mean_over_episodes_and_seeds: 3.19
    mean_held_out_best: 3.70
    mean_held_out_last: 4.48
  - learner: esfq
    delay: 7
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.26
    mean_held_out_best: 3.70
    mean_held_out_last: 3.80
  - learner: esfq
    delay: 8
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 3.23
    mean_held_out_best: 3.70
    mean_held_out_last: 3.78
  - learner: esfq
    delay: 9
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.80
    mean_over_episodes_and_seeds: 3.23
    mean_held_out_best: 3.70
    mean_held_out_last: 3.82
  - learner: esfq
    delay: 10
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.10
    mean_over_episodes_and_seeds: 3.54
    mean_held_out_best: 3.70
    mean_held_out_last: 3.84
  - learner: esfq
    delay: 11
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.49
    mean_held_out_best: 3.70
    mean_held_out_last: 3.80
  - learner: esfq
    delay: 12
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.20
    mean_over_episodes_and_seeds: 3.16
    mean_held_out_best: 3.75
    mean_held_out_last: 3.62
  - learner: esfq
    delay: 13
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.80
    mean_over_episodes_and_seeds: 2.94
    mean_held_out_best: 3.70
    mean_held_out_last: 3.74
  - learner: esfq
    delay: 14
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 1.90
    mean_over_episodes_and_seeds: 3.42
    mean_held_out_best: 3.70
    mean_held_out_last: 4.20
  - learner: esfq
    delay: 15
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 1.40
    mean_over_episodes_and_seeds: 3.48
    mean_held_out_best: 3.70
    mean_held_out_last: 3.62
  - learner: esfq
    delay: 16
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.30
    mean_over_episodes_and_seeds: 3.55
    mean_held_out_best: 3.70
    mean_held_out_last: 3.72
  - learner: esfq
    delay: 17
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.10
    mean_over_episodes_and_seeds: 3.28
    mean_held_out_best: 3.92
    mean_held_out_last: 3.84
  - learner: esfq
    delay: 18
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.10
    mean_over_episodes_and_seeds: 3.78
    mean_held_out_best: 3.70
    mean_held_out_last: 3.84
  - learner: esfq
    delay: 19
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.80
    mean_over_episodes_and_seeds: 3.67
    mean_held_out_best: 3.70
    mean_held_out_last: 3.82
  - learner: esfq
    delay: 20
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.71
    mean_held_out_best: 3.70
    mean_held_out_last: 3.80
  - learner: esfq
    delay: 21
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.70
    mean_over_episodes_and_seeds: 3.41
    mean_held_out_best: 3.70
    mean_held_out_last: 4.07
  - learner: esfq
    delay: 22
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.90
    mean_held_out_best: 3.70
    mean_held_out_last: 3.80
  - learner: esfq
    delay: 23
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 3.57
    mean_held_out_best: 3.70
    mean_held_out_last: 3.78
  - learner: esfq
    delay: 24
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.57
    mean_held_out_best: 3.70
    mean_held_out_last: 3.80
  - learner: esfq
    delay: 25
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.10
    mean_over_episodes_and_seeds: 3.42
    mean_held_out_best: 3.70
    mean_held_out_last: 3.84
  - learner: esfq
    delay: 26
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 3.43
    mean_held_out_best: 3.70
    mean_held_out_last: 3.98
  - learner: esfq
    delay: 27
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.40
    mean_over_episodes_and_seeds: 3.65
    mean_held_out_best: 3.70
    mean_held_out_last: 3.95
  - learner: esfq
    delay: 28
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.90
    mean_over_episodes_and_seeds: 3.33
    mean_held_out_best: 3.70
    mean_held_out_last: 3.76
  - learner: esfq
    delay: 29
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.60
    mean_over_episodes_and_seeds: 3.44
    mean_held_out_best: 3.70
    mean_held_out_last: 4.18
  - learner: esfq
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.90
    mean_over_episodes_and_seeds: 3.60
    mean_held_out_best: 3.70
    mean_held_out_last: 3.76
  - learner: esfq-action-feedback
    delay: 0
    seeds: 20
    max_over_seeds: 100.00
    mean_over_seeds: 83.45
    std_over_seeds: 16.50
    mean_final_over_seeds: 12.50
    mean_over_episodes_and_seeds: 15.31
    mean_held_out_best: 81.08
    mean_held_out_last: 11.73
  - learner: esfq-action-feedback
    delay: 1
    seeds: 20
    max_over_seeds: 98.00
    mean_over_seeds: 77.50
    std_over_seeds: 22.00
    mean_final_over_seeds: 15.95
    mean_over_episodes_and_seeds: 13.52
    mean_held_out_best: 74.69
    mean_held_out_last: 16.21
  - learner: esfq-action-feedback
    delay: 2
    seeds: 20
    max_over_seeds: 87.00
    mean_over_seeds: 28.05
    std_over_seeds: 20.55
    mean_final_over_seeds: 9.80
    mean_over_episodes_and_seeds: 7.51
    mean_held_out_best: 26.51
    mean_held_out_last: 10.10
  - learner: esfq-action-feedback
    delay: 3
    seeds: 20
    max_over_seeds: 16.00
    mean_over_seeds: 11.10
    std_over_seeds: 2.53
    mean_final_over_seeds: 5.60
    mean_over_episodes_and_seeds: 5.02
    mean_held_out_best: 8.69
    mean_held_out_last: 5.88
  - learner: esfq-action-feedback
    delay: 4
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 7.70
    std_over_seeds: 0.82
    mean_final_over_seeds: 5.40
    mean_over_episodes_and_seeds: 3.85
    mean_held_out_best: 4.62
    mean_held_out_last: 5.77
  - learner: esfq-action-feedback
    delay: 5
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 4.30
    mean_over_episodes_and_seeds: 4.10
    mean_held_out_best: 4.11
    mean_held_out_last: 4.82
  - learner: esfq-action-feedback
    delay: 6
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 4.29
    mean_held_out_best: 4.09
    mean_held_out_last: 4.54
  - learner: esfq-action-feedback
    delay: 7
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.90
    mean_over_episodes_and_seeds: 4.51
    mean_held_out_best: 3.85
    mean_held_out_last: 5.41
  - learner: esfq-action-feedback
    delay: 8
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.30
    mean_over_episodes_and_seeds: 4.16
    mean_held_out_best: 3.70
    mean_held_out_last: 5.52
  - learner: esfq-action-feedback
    delay: 9
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.60
    mean_over_episodes_and_seeds: 4.50
    mean_held_out_best: 4.09
    mean_held_out_last: 5.37
  - learner: esfq-action-feedback
    delay: 10
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.40
    mean_over_episodes_and_seeds: 4.95
    mean_held_out_best: 3.87
    mean_held_out_last: 5.11
  - learner: esfq-action-feedback
    delay: 11
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.70
    mean_over_episodes_and_seeds: 4.65
    mean_held_out_best: 4.10
    mean_held_out_last: 4.95
  - learner: esfq-action-feedback
    delay: 12
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.10
    mean_over_episodes_and_seeds: 4.32
    mean_held_out_best: 3.82
    mean_held_out_last: 4.68
  - learner: esfq-action-feedback
    delay: 13
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.80
    mean_over_episodes_and_seeds: 4.18
    mean_held_out_best: 4.13
    mean_held_out_last: 5.10
  - learner: esfq-action-feedback
    delay: 14
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.60
    mean_over_episodes_and_seeds: 4.20
    mean_held_out_best: 3.84
    mean_held_out_last: 5.17
  - learner: esfq-action-feedback
    delay: 15
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.70
    mean_over_episodes_and_seeds: 4.47
    mean_held_out_best: 3.68
    mean_held_out_last: 4.67
  - learner: esfq-action-feedback
    delay: 16
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.70
    mean_over_episodes_and_seeds: 4.01
    mean_held_out_best: 3.84
    mean_held_out_last: 5.36
  - learner: esfq-action-feedback
    delay: 17
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.70
    mean_over_episodes_and_seeds: 4.31
    mean_held_out_best: 3.77
    mean_held_out_last: 4.79
  - learner: esfq-action-feedback
    delay: 18
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.30
    mean_over_episodes_and_seeds: 4.08
    mean_held_out_best: 3.70
    mean_held_out_last: 5.04
  - learner: esfq-action-feedback
    delay: 19
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.70
    mean_over_episodes_and_seeds: 3.61
    mean_held_out_best: 3.89
    mean_held_out_last: 5.02
  - learner: esfq-action-feedback
    delay: 20
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.90
    mean_over_episodes_and_seeds: 4.40
    mean_held_out_best: 3.84
    mean_held_out_last: 5.23
  - learner: esfq-action-feedback
    delay: 21
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.00
    mean_over_episodes_and_seeds: 4.06
    mean_held_out_best: 3.75
    mean_held_out_last: 4.67
  - learner: esfq-action-feedback
    delay: 22
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.20
    mean_over_episodes_and_seeds: 3.99
    mean_held_out_best: 4.41
    mean_held_out_last: 4.77
  - learner: esfq-action-feedback
    delay: 23
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 3.09
    mean_held_out_best: 4.25
    mean_held_out_last: 4.94
  - learner: esfq-action-feedback
    delay: 24
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.10
    mean_over_episodes_and_seeds: 4.23
    mean_held_out_best: 3.82
    mean_held_out_last: 4.54
  - learner: esfq-action-feedback
    delay: 25
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.60
    mean_over_episodes_and_seeds: 4.39
    mean_held_out_best: 4.00
    mean_held_out_last: 4.94
  - learner: esfq-action-feedback
    delay: 26
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.20
    mean_over_episodes_and_seeds: 4.22
    mean_held_out_best: 3.70
    mean_held_out_last: 4.04
  - learner: esfq-action-feedback
    delay: 27
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 3.93
    mean_held_out_best: 3.84
    mean_held_out_last: 5.34
  - learner: esfq-action-feedback
    delay: 28
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 4.17
    mean_held_out_best: 4.29
    mean_held_out_last: 4.96
  - learner: esfq-action-feedback
    delay: 29
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.70
    mean_over_episodes_and_seeds: 4.58
    mean_held_out_best: 4.42
    mean_held_out_last: 5.16
  - learner: esfq-action-feedback
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.00
    mean_over_episodes_and_seeds: 4.57
    mean_held_out_best: 3.77
    mean_held_out_last: 5.34
  - learner: esfq-extended
    delay: 0
    seeds: 10
    max_over_seeds: 100.00
    mean_over_seeds: 99.70
    std_over_seeds: 0.95
    mean_final_over_seeds: 54.30
    mean_over_episodes_and_seeds: 43.20
    mean_held_out_best: 98.96
    mean_held_out_last: 54.72
  - learner: esfq-extended
    delay: 1
    seeds: 10
    max_over_seeds: 57.00
    mean_over_seeds: 36.20
    std_over_seeds: 11.75
    mean_final_over_seeds: 13.50
    mean_over_episodes_and_seeds: 10.10
    mean_held_out_best: 32.87
    mean_held_out_last: 15.17
  - learner: esfq-extended
    delay: 2
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 10.20
    std_over_seeds: 0.92
    mean_final_over_seeds: 5.70
    mean_over_episodes_and_seeds: 4.89
    mean_held_out_best: 6.83
    mean_held_out_last: 5.75
  - learner: esfq-extended
    delay: 3
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 9.00
    std_over_seeds: 0.82
    mean_final_over_seeds: 4.30
    mean_over_episodes_and_seeds: 4.39
    mean_held_out_best: 6.09
    mean_held_out_last: 4.16
  - learner: esfq-extended
    delay: 4
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.80
    std_over_seeds: 0.42
    mean_final_over_seeds: 5.80
    mean_over_episodes_and_seeds: 4.32
    mean_held_out_best: 5.52
    mean_held_out_last: 4.89
  - learner: esfq-extended
    delay: 5
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.30
    std_over_seeds: 0.48
    mean_final_over_seeds: 4.90
    mean_over_episodes_and_seeds: 3.92
    mean_held_out_best: 4.85
    mean_held_out_last: 4.14
  - learner: esfq-extended
    delay: 6
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.40
    mean_over_episodes_and_seeds: 3.88
    mean_held_out_best: 4.64
    mean_held_out_last: 4.31
  - learner: esfq-extended
    delay: 7
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 3.99
    mean_held_out_best: 4.94
    mean_held_out_last: 4.57
  - learner: esfq-extended
    delay: 8
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.00
    mean_over_episodes_and_seeds: 4.14
    mean_held_out_best: 4.56
    mean_held_out_last: 3.54
  - learner: esfq-extended
    delay: 9
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.60
    mean_over_episodes_and_seeds: 4.27
    mean_held_out_best: 4.35
    mean_held_out_last: 4.40
  - learner: esfq-extended
    delay: 10
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.10
    mean_over_episodes_and_seeds: 3.98
    mean_held_out_best: 4.89
    mean_held_out_last: 4.28
  - learner: esfq-extended
    delay: 11
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 4.69
    mean_held_out_best: 4.80
    mean_held_out_last: 5.11
  - learner: esfq-extended
    delay: 12
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.40
    mean_over_episodes_and_seeds: 4.18
    mean_held_out_best: 3.97
    mean_held_out_last: 4.47
  - learner: esfq-extended
    delay: 13
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.40
    mean_over_episodes_and_seeds: 4.26
    mean_held_out_best: 4.60
    mean_held_out_last: 4.79
  - learner: esfq-extended
    delay: 14
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.60
    mean_over_episodes_and_seeds: 3.96
    mean_held_out_best: 3.98
    mean_held_out_last: 3.69
  - learner: esfq-extended
    delay: 15
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.70
    mean_over_episodes_and_seeds: 4.09
    mean_held_out_best: 4.63
    mean_held_out_last: 3.56
  - learner: esfq-extended
    delay: 16
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 4.28
    mean_held_out_best: 4.04
    mean_held_out_last: 4.33
  - learner: esfq-extended
    delay: 17
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.40
    mean_over_episodes_and_seeds: 4.15
    mean_held_out_best: 4.36
    mean_held_out_last: 4.67
  - learner: esfq-extended
    delay: 18
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.90
    mean_over_episodes_and_seeds: 4.06
    mean_held_out_best: 4.17
    mean_held_out_last: 4.72
  - learner: esfq-extended
    delay: 19
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.30
    mean_over_episodes_and_seeds: 4.45
    mean_held_out_best: 3.70
    mean_held_out_last: 3.23
  - learner: esfq-extended
    delay: 20
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.80
    mean_over_episodes_and_seeds: 4.43
    mean_held_out_best: 4.51
    mean_held_out_last: 5.40
  - learner: esfq-extended
    delay: 21
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.60
    mean_over_episodes_and_seeds: 4.48
    mean_held_out_best: 4.39
    mean_held_out_last: 3.94
  - learner: esfq-extended
    delay: 22
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.80
    mean_over_episodes_and_seeds: 4.19
    mean_held_out_best: 4.18
    mean_held_out_last: 4.63
  - learner: esfq-extended
    delay: 23
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.10
    mean_over_episodes_and_seeds: 3.79
    mean_held_out_best: 4.62
    mean_held_out_last: 4.27
  - learner: esfq-extended
    delay: 24
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.90
    mean_over_episodes_and_seeds: 3.48
    mean_held_out_best: 4.20
    mean_held_out_last: 4.11
  - learner: esfq-extended
    delay: 25
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.90
    mean_over_episodes_and_seeds: 3.76
    mean_held_out_best: 4.56
    mean_held_out_last: 3.50
  - learner: esfq-extended
    delay: 26
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.30
    mean_over_episodes_and_seeds: 4.00
    mean_held_out_best: 4.68
    mean_held_out_last: 4.36
  - learner: esfq-extended
    delay: 27
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 3.88
    mean_held_out_best: 3.76
    mean_held_out_last: 4.45
  - learner: esfq-extended
    delay: 28
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 3.68
    mean_held_out_best: 5.16
    mean_held_out_last: 4.24
  - learner: esfq-extended
    delay: 29
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.40
    mean_over_episodes_and_seeds: 4.25
    mean_held_out_best: 4.28
    mean_held_out_last: 4.45
  - learner: esfq-extended
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.30
    mean_over_episodes_and_seeds: 4.17
    mean_held_out_best: 4.79
    mean_held_out_last: 4.73
  - learner: esfq-extended-action-feedback
    delay: 0
    seeds: 20
    max_over_seeds: 100.00
    mean_over_seeds: 100.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 74.20
    mean_over_episodes_and_seeds: 45.45
    mean_held_out_best: 99.28
    mean_held_out_last: 73.59
  - learner: esfq-extended-action-feedback
    delay: 1
    seeds: 20
    max_over_seeds: 100.00
    mean_over_seeds: 99.75
    std_over_seeds: 0.64
    mean_final_over_seeds: 75.50
    mean_over_episodes_and_seeds: 40.22
    mean_held_out_best: 99.00
    mean_held_out_last: 73.69
  - learner: esfq-extended-action-feedback
    delay: 2
    seeds: 20
    max_over_seeds: 99.00
    mean_over_seeds: 88.10
    std_over_seeds: 9.11
    mean_final_over_seeds: 48.80
    mean_over_episodes_and_seeds: 30.85
    mean_held_out_best: 82.56
    mean_held_out_last: 47.77
  - learner: esfq-extended-action-feedback
    delay: 3
    seeds: 20
    max_over_seeds: 25.00
    mean_over_seeds: 14.40
    std_over_seeds: 3.08
    mean_final_over_seeds: 8.60
    mean_over_episodes_and_seeds: 6.63
    mean_held_out_best: 11.64
    mean_held_out_last: 8.29
  - learner: esfq-extended-action-feedback
    delay: 4
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 8.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.90
    mean_over_episodes_and_seeds: 4.05
    mean_held_out_best: 6.15
    mean_held_out_last: 4.63
  - learner: esfq-extended-action-feedback
    delay: 5
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.30
    std_over_seeds: 0.48
    mean_final_over_seeds: 5.10
    mean_over_episodes_and_seeds: 4.17
    mean_held_out_best: 5.16
    mean_held_out_last: 5.58
  - learner: esfq-extended-action-feedback
    delay: 6
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.40
    mean_over_episodes_and_seeds: 4.38
    mean_held_out_best: 4.65
    mean_held_out_last: 4.05
  - learner: esfq-extended-action-feedback
    delay: 7
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.00
    mean_over_episodes_and_seeds: 4.34
    mean_held_out_best: 4.12
    mean_held_out_last: 4.61
  - learner: esfq-extended-action-feedback
    delay: 8
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 4.55
    mean_held_out_best: 4.01
    mean_held_out_last: 4.30
  - learner: esfq-extended-action-feedback
    delay: 9
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.30
    mean_over_episodes_and_seeds: 3.80
    mean_held_out_best: 4.43
    mean_held_out_last: 4.00
  - learner: esfq-extended-action-feedback
    delay: 10
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.40
    mean_over_episodes_and_seeds: 4.61
    mean_held_out_best: 3.96
    mean_held_out_last: 4.98
  - learner: esfq-extended-action-feedback
    delay: 11
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.30
    mean_over_episodes_and_seeds: 4.34
    mean_held_out_best: 3.82
    mean_held_out_last: 5.03
  - learner: esfq-extended-action-feedback
    delay: 12
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.90
    mean_over_episodes_and_seeds: 4.53
    mean_held_out_best: 4.31
    mean_held_out_last: 4.90
  - learner: esfq-extended-action-feedback
    delay: 13
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.20
    mean_over_episodes_and_seeds: 4.21
    mean_held_out_best: 3.84
    mean_held_out_last: 5.69
  - learner: esfq-extended-action-feedback
    delay: 14
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.80
    mean_over_episodes_and_seeds: 4.12
    mean_held_out_best: 4.74
    mean_held_out_last: 4.20
  - learner: esfq-extended-action-feedback
    delay: 15
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.10
    mean_over_episodes_and_seeds: 4.21
    mean_held_out_best: 4.04
    mean_held_out_last: 4.96
  - learner: esfq-extended-action-feedback
    delay: 16
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.60
    mean_over_episodes_and_seeds: 3.97
    mean_held_out_best: 5.01
    mean_held_out_last: 4.24
  - learner: esfq-extended-action-feedback
    delay: 17
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.90
    mean_over_episodes_and_seeds: 4.31
    mean_held_out_best: 4.44
    mean_held_out_last: 3.81
  - learner: esfq-extended-action-feedback
    delay: 18
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 4.76
    mean_held_out_best: 4.74
    mean_held_out_last: 4.57
  - learner: esfq-extended-action-feedback
    delay: 19
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.00
    mean_over_episodes_and_seeds: 4.57
    mean_held_out_best: 3.99
    mean_held_out_last: 4.82
  - learner: esfq-extended-action-feedback
    delay: 20
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 4.25
    mean_held_out_best: 4.62
    mean_held_out_last: 4.00
  - learner: esfq-extended-action-feedback
    delay: 21
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.30
    mean_over_episodes_and_seeds: 4.49
    mean_held_out_best: 3.94
    mean_held_out_last: 4.04
  - learner: esfq-extended-action-feedback
    delay: 22
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.10
    mean_over_episodes_and_seeds: 4.37
    mean_held_out_best: 4.99
    mean_held_out_last: 4.05
  - learner: esfq-extended-action-feedback
    delay: 23
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.30
    mean_over_episodes_and_seeds: 4.39
    mean_held_out_best: 3.72
    mean_held_out_last: 5.06
  - learner: esfq-extended-action-feedback
    delay: 24
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.60
    mean_over_episodes_and_seeds: 3.87
    mean_held_out_best: 4.45
    mean_held_out_last: 3.61
  - learner: esfq-extended-action-feedback
    delay: 25
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 4.46
    mean_held_out_best: 3.73
    mean_held_out_last: 4.34
  - learner: esfq-extended-action-feedback
    delay: 26
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 4.65
    mean_held_out_best: 3.91
    mean_held_out_last: 4.70
  - learner: esfq-extended-action-feedback
    delay: 27
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.70
    mean_over_episodes_and_seeds: 3.80
    mean_held_out_best: 3.84
    mean_held_out_last: 4.24
  - learner: esfq-extended-action-feedback
    delay: 28
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.30
    mean_over_episodes_and_seeds: 4.50
    mean_held_out_best: 3.76
    mean_held_out_last: 5.11
  - learner: esfq-extended-action-feedback
    delay: 29
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.80
    mean_over_episodes_and_seeds: 4.50
    mean_held_out_best: 4.26
    mean_held_out_last: 4.46
  - learner: esfq-extended-action-feedback
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 4.31
    mean_held_out_best: 4.41
    mean_held_out_last: 3.82
  - learner: esfq-searched
    delay: 0
    seeds: 10
    max_over_seeds: 99.00
    mean_over_seeds: 29.30
    std_over_seeds: 35.35
    mean_final_over_seeds: 4.50
    mean_over_episodes_and_seeds: 4.75
    mean_held_out_best: 24.13
    mean_held_out_last: 5.24
  - learner: esfq-searched
    delay: 1
    seeds: 10
    max_over_seeds: 28.00
    mean_over_seeds: 11.20
    std_over_seeds: 6.49
    mean_final_over_seeds: 4.40
    mean_over_episodes_and_seeds: 4.41
    mean_held_out_best: 7.44
    mean_held_out_last: 4.14
  - learner: esfq-searched
    delay: 2
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 8.30
    std_over_seeds: 0.82
    mean_final_over_seeds: 1.80
    mean_over_episodes_and_seeds: 2.51
    mean_held_out_best: 5.04
    mean_held_out_last: 4.36
  - learner: esfq-searched
    delay: 3
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 8.40
    std_over_seeds: 0.97
    mean_final_over_seeds: 2.00
    mean_over_episodes_and_seeds: 3.23
    mean_held_out_best: 6.03
    mean_held_out_last: 3.43
  - learner: esfq-searched
    delay: 4
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.90
    mean_over_episodes_and_seeds: 3.87
    mean_held_out_best: 3.70
    mean_held_out_last: 3.75
  - learner: esfq-searched
    delay: 5
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 2.80
    mean_over_episodes_and_seeds: 3.49
    mean_held_out_best: 4.07
    mean_held_out_last: 3.30
  - learner: esfq-searched
    delay: 6
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.90
    mean_over_episodes_and_seeds: 3.76
    mean_held_out_best: 3.70
    mean_held_out_last: 3.76
  - learner: esfq-searched
    delay: 7
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 1.80
    mean_over_episodes_and_seeds: 3.33
    mean_held_out_best: 3.89
    mean_held_out_last: 3.73
  - learner: esfq-searched
    delay: 8
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 3.59
    mean_held_out_best: 3.70
    mean_held_out_last: 3.78
  - learner: esfq-searched
    delay: 9
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.80
    mean_over_episodes_and_seeds: 3.28
    mean_held_out_best: 3.70
    mean_held_out_last: 3.82
  - learner: esfq-searched
    delay: 10
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.20
    mean_over_episodes_and_seeds: 3.48
    mean_held_out_best: 3.70
    mean_held_out_last: 3.83
  - learner: esfq-searched
    delay: 11
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.90
    mean_over_episodes_and_seeds: 4.99
    mean_held_out_best: 3.70
    mean_held_out_last: 3.76
  - learner: esfq-searched
    delay: 12
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.10
    mean_over_episodes_and_seeds: 3.43
    mean_held_out_best: 3.70
    mean_held_out_last: 3.84
  - learner: esfq-searched
    delay: 13
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 1.40
    mean_over_episodes_and_seeds: 3.40
    mean_held_out_best: 3.70
    mean_held_out_last: 3.86
  - learner: esfq-searched
    delay: 14
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 3.49
    mean_held_out_best: 3.92
    mean_held_out_last: 3.78
  - learner: esfq-searched
    delay: 15
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.60
    mean_over_episodes_and_seeds: 3.44
    mean_held_out_best: 3.70
    mean_held_out_last: 3.71
  - learner: esfq-searched
    delay: 16
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.80
    mean_over_episodes_and_seeds: 3.48
    mean_held_out_best: 3.75
    mean_held_out_last: 5.17
  - learner: esfq-searched
    delay: 17
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.90
    mean_over_episodes_and_seeds: 3.26
    mean_held_out_best: 3.70
    mean_held_out_last: 3.90
  - learner: esfq-searched
    delay: 18
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.50
    mean_over_episodes_and_seeds: 3.34
    mean_held_out_best: 3.70
    mean_held_out_last: 4.06
  - learner: esfq-searched
    delay: 19
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.80
    mean_over_episodes_and_seeds: 3.55
    mean_held_out_best: 3.70
    mean_held_out_last: 3.82
  - learner: esfq-searched
    delay: 20
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.10
    mean_over_episodes_and_seeds: 3.48
    mean_held_out_best: 3.92
    mean_held_out_last: 3.88
  - learner: esfq-searched
    delay: 21
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.17
    mean_held_out_best: 3.70
    mean_held_out_last: 3.80
  - learner: esfq-searched
    delay: 22
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.10
    mean_over_episodes_and_seeds: 3.30
    mean_held_out_best: 3.70
    mean_held_out_last: 3.84
  - learner: esfq-searched
    delay: 23
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.15
    mean_held_out_best: 3.70
    mean_held_out_last: 3.68
  - learner: esfq-searched
    delay: 24
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.30
    mean_over_episodes_and_seeds: 3.22
    mean_held_out_best: 3.81
    mean_held_out_last: 3.43
  - learner: esfq-searched
    delay: 25
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 3.51
    mean_held_out_best: 3.70
    mean_held_out_last: 3.78
  - learner: esfq-searched
    delay: 26
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 3.59
    mean_held_out_best: 3.70
    mean_held_out_last: 4.01
  - learner: esfq-searched
    delay: 27
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 3.63
    mean_held_out_best: 3.70
    mean_held_out_last: 4.09
  - learner: esfq-searched
    delay: 28
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.90
    mean_over_episodes_and_seeds: 3.83
    mean_held_out_best: 3.70
    mean_held_out_last: 3.76
  - learner: esfq-searched
    delay: 29
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 6.30
    std_over_seeds: 2.21
    mean_final_over_seeds: 3.90
    mean_over_episodes_and_seeds: 3.11
    mean_held_out_best: 3.40
    mean_held_out_last: 3.78
  - learner: esfq-searched
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.00
    mean_over_episodes_and_seeds: 3.68
    mean_held_out_best: 3.70
    mean_held_out_last: 3.77
  - learner: esfq-washout-1
    delay: 0
    seeds: 20
    max_over_seeds: 100.00
    mean_over_seeds: 89.00
    std_over_seeds: 19.05
    mean_final_over_seeds: 34.70
    mean_over_episodes_and_seeds: 22.46
    mean_held_out_best: 86.38
    mean_held_out_last: 32.80
  - learner: esfq-washout-1
    delay: 1
    seeds: 20
    max_over_seeds: 43.00
    mean_over_seeds: 25.95
    std_over_seeds: 8.65
    mean_final_over_seeds: 6.50
    mean_over_episodes_and_seeds: 5.92
    mean_held_out_best: 19.46
    mean_held_out_last: 7.77
  - learner: esfq-washout-1
    delay: 2
    seeds: 20
    max_over_seeds: 14.00
    mean_over_seeds: 10.80
    std_over_seeds: 1.44
    mean_final_over_seeds: 5.95
    mean_over_episodes_and_seeds: 4.35
    mean_held_out_best: 8.48
    mean_held_out_last: 5.77
  - learner: esfq-washout-1
    delay: 3
    seeds: 20
    max_over_seeds: 12.00
    mean_over_seeds: 8.95
    std_over_seeds: 1.10
    mean_final_over_seeds: 3.65
    mean_over_episodes_and_seeds: 4.19
    mean_held_out_best: 6.47
    mean_held_out_last: 4.60
  - learner: esfq-washout-1
    delay: 4
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.60
    std_over_seeds: 0.52
    mean_final_over_seeds: 4.20
    mean_over_episodes_and_seeds: 4.01
    mean_held_out_best: 4.54
    mean_held_out_last: 4.11
  - learner: esfq-washout-1
    delay: 5
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.20
    std_over_seeds: 0.42
    mean_final_over_seeds: 3.80
    mean_over_episodes_and_seeds: 4.09
    mean_held_out_best: 4.36
    mean_held_out_last: 4.74
  - learner: esfq-washout-1
    delay: 6
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.30
    mean_over_episodes_and_seeds: 3.35
    mean_held_out_best: 3.70
    mean_held_out_last: 3.52
  - learner: esfq-washout-1
    delay: 7
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.80
    mean_over_episodes_and_seeds: 3.80
    mean_held_out_best: 3.92
    mean_held_out_last: 4.83
  - learner: esfq-washout-1
    delay: 8
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.20
    mean_over_episodes_and_seeds: 4.08
    mean_held_out_best: 4.51
    mean_held_out_last: 5.03
  - learner: esfq-washout-1
    delay: 9
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.80
    mean_over_episodes_and_seeds: 4.08
    mean_held_out_best: 3.70
    mean_held_out_last: 4.59
  - learner: esfq-washout-1
    delay: 10
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.10
    mean_over_episodes_and_seeds: 4.39
    mean_held_out_best: 3.99
    mean_held_out_last: 3.96
  - learner: esfq-washout-1
    delay: 11
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.30
    mean_over_episodes_and_seeds: 3.47
    mean_held_out_best: 3.70
    mean_held_out_last: 4.22
  - learner: esfq-washout-1
    delay: 12
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.80
    mean_over_episodes_and_seeds: 3.66
    mean_held_out_best: 3.70
    mean_held_out_last: 4.23
  - learner: esfq-washout-1
    delay: 13
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.60
    mean_over_episodes_and_seeds: 3.97
    mean_held_out_best: 3.69
    mean_held_out_last: 3.79
  - learner: esfq-washout-1
    delay: 14
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.00
    mean_over_episodes_and_seeds: 3.26
    mean_held_out_best: 3.70
    mean_held_out_last: 3.56
  - learner: esfq-washout-1
    delay: 15
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.60
    mean_over_episodes_and_seeds: 4.35
    mean_held_out_best: 3.70
    mean_held_out_last: 3.44
  - learner: esfq-washout-1
    delay: 16
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.40
    mean_over_episodes_and_seeds: 3.81
    mean_held_out_best: 3.98
    mean_held_out_last: 4.48
  - learner: esfq-washout-1
    delay: 17
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.70
    mean_over_episodes_and_seeds: 4.53
    mean_held_out_best: 3.70
    mean_held_out_last: 4.50
  - learner: esfq-washout-1
    delay: 18
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.90
    mean_over_episodes_and_seeds: 4.46
    mean_held_out_best: 4.08
    mean_held_out_last: 3.63
  - learner: esfq-washout-1
    delay: 19
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.80
    mean_over_episodes_and_seeds: 4.03
    mean_held_out_best: 3.84
    mean_held_out_last: 4.43
  - learner: esfq-washout-1
    delay: 20
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.60
    mean_over_episodes_and_seeds: 3.55
    mean_held_out_best: 3.70
    mean_held_out_last: 4.51
  - learner: esfq-washout-1
    delay: 21
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.80
    mean_over_episodes_and_seeds: 3.76
    mean_held_out_best: 4.16
    mean_held_out_last: 4.49
  - learner: esfq-washout-1
    delay: 22
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.47
    mean_held_out_best: 4.07
    mean_held_out_last: 4.58
  - learner: esfq-washout-1
    delay: 23
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.90
    mean_over_episodes_and_seeds: 4.11
    mean_held_out_best: 3.95
    mean_held_out_last: 4.25
  - learner: esfq-washout-1
    delay: 24
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.60
    mean_over_episodes_and_seeds: 3.85
    mean_held_out_best: 3.82
    mean_held_out_last: 4.41
  - learner: esfq-washout-1
    delay: 25
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.70
    mean_over_episodes_and_seeds: 3.86
    mean_held_out_best: 4.18
    mean_held_out_last: 4.13
  - learner: esfq-washout-1
    delay: 26
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.80
    mean_over_episodes_and_seeds: 3.38
    mean_held_out_best: 3.70
    mean_held_out_last: 4.39
  - learner: esfq-washout-1
    delay: 27
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.10
    mean_over_episodes_and_seeds: 4.15
    mean_held_out_best: 3.70
    mean_held_out_last: 5.36
  - learner: esfq-washout-1
    delay: 28
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 3.60
    mean_over_episodes_and_seeds: 3.37
    mean_held_out_best: 3.82
    mean_held_out_last: 3.30
  - learner: esfq-washout-1
    delay: 29
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 4.10
    mean_over_episodes_and_seeds: 3.79
    mean_held_out_best: 3.77
    mean_held_out_last: 3.81
  - learner: esfq-washout-1
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.70
    mean_over_episodes_and_seeds: 3.35
    mean_held_out_best: 4.21
    mean_held_out_last: 4.45
  - learner: nfq-augmented
    delay: 0
    seeds: 20
    max_over_seeds: 100.00
    mean_over_seeds: 100.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 74.90
    mean_over_episodes_and_seeds: 49.58
    mean_held_out_best: 99.66
    mean_held_out_last: 73.94
  - learner: nfq-augmented
    delay: 1
    seeds: 20
    max_over_seeds: 100.00
    mean_over_seeds: 100.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 79.60
    mean_over_episodes_and_seeds: 45.61
    mean_held_out_best: 99.39
    mean_held_out_last: 80.28
  - learner: nfq-augmented
    delay: 2
    seeds: 20
    max_over_seeds: 100.00
    mean_over_seeds: 98.30
    std_over_seeds: 1.92
    mean_final_over_seeds: 55.55
    mean_over_episodes_and_seeds: 35.60
    mean_held_out_best: 95.14
    mean_held_out_last: 55.64
  - learner: nfq-augmented
    delay: 3
    seeds: 20
    max_over_seeds: 72.00
    mean_over_seeds: 68.70
    std_over_seeds: 2.70
    mean_final_over_seeds: 41.55
    mean_over_episodes_and_seeds: 18.92
    mean_held_out_best: 70.72
    mean_held_out_last: 42.16
  - learner: nfq-augmented
    delay: 4
    seeds: 10
    max_over_seeds: 42.00
    mean_over_seeds: 30.40
    std_over_seeds: 6.87
    mean_final_over_seeds: 14.60
    mean_over_episodes_and_seeds: 7.52
    mean_held_out_best: 30.18
    mean_held_out_last: 15.56
  - learner: nfq-augmented
    delay: 5
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 11.10
    std_over_seeds: 1.85
    mean_final_over_seeds: 7.10
    mean_over_episodes_and_seeds: 6.29
    mean_held_out_best: 9.53
    mean_held_out_last: 7.92
  - learner: nfq-augmented
    delay: 6
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.70
    std_over_seeds: 0.48
    mean_final_over_seeds: 6.30
    mean_over_episodes_and_seeds: 6.09
    mean_held_out_best: 6.60
    mean_held_out_last: 6.92
  - learner: nfq-augmented
    delay: 7
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.30
    mean_over_episodes_and_seeds: 6.04
    mean_held_out_best: 4.20
    mean_held_out_last: 6.90
  - learner: nfq-augmented
    delay: 8
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.70
    mean_over_episodes_and_seeds: 5.97
    mean_held_out_best: 3.87
    mean_held_out_last: 7.06
  - learner: nfq-augmented
    delay: 9
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.80
    mean_over_episodes_and_seeds: 6.11
    mean_held_out_best: 3.66
    mean_held_out_last: 7.13
  - learner: nfq-augmented
    delay: 10
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.70
    mean_over_episodes_and_seeds: 6.17
    mean_held_out_best: 4.08
    mean_held_out_last: 6.92
  - learner: nfq-augmented
    delay: 11
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.70
    mean_over_episodes_and_seeds: 6.21
    mean_held_out_best: 4.83
    mean_held_out_last: 7.11
  - learner: nfq-augmented
    delay: 12
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.10
    mean_over_episodes_and_seeds: 5.97
    mean_held_out_best: 4.42
    mean_held_out_last: 6.95
  - learner: nfq-augmented
    delay: 13
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.40
    mean_over_episodes_and_seeds: 5.89
    mean_held_out_best: 4.08
    mean_held_out_last: 7.23
  - learner: nfq-augmented
    delay: 14
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.80
    mean_over_episodes_and_seeds: 6.08
    mean_held_out_best: 5.48
    mean_held_out_last: 7.28
  - learner: nfq-augmented
    delay: 15
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 6.22
    mean_held_out_best: 4.50
    mean_held_out_last: 7.29
  - learner: nfq-augmented
    delay: 16
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.50
    mean_over_episodes_and_seeds: 5.97
    mean_held_out_best: 3.97
    mean_held_out_last: 7.00
  - learner: nfq-augmented
    delay: 17
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.60
    mean_over_episodes_and_seeds: 5.85
    mean_held_out_best: 3.86
    mean_held_out_last: 7.22
  - learner: nfq-augmented
    delay: 18
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.50
    mean_over_episodes_and_seeds: 6.08
    mean_held_out_best: 4.68
    mean_held_out_last: 7.08
  - learner: nfq-augmented
    delay: 19
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.90
    mean_over_episodes_and_seeds: 6.12
    mean_held_out_best: 3.90
    mean_held_out_last: 7.30
  - learner: nfq-augmented
    delay: 20
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.40
    mean_over_episodes_and_seeds: 6.39
    mean_held_out_best: 4.25
    mean_held_out_last: 6.86
  - learner: nfq-augmented
    delay: 21
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.90
    mean_over_episodes_and_seeds: 6.30
    mean_held_out_best: 3.84
    mean_held_out_last: 7.21
  - learner: nfq-augmented
    delay: 22
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.60
    mean_over_episodes_and_seeds: 6.29
    mean_held_out_best: 4.16
    mean_held_out_last: 7.16
  - learner: nfq-augmented
    delay: 23
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.90
    mean_over_episodes_and_seeds: 6.22
    mean_held_out_best: 4.26
    mean_held_out_last: 7.22
  - learner: nfq-augmented
    delay: 24
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.50
    mean_over_episodes_and_seeds: 5.92
    mean_held_out_best: 3.93
    mean_held_out_last: 7.23
  - learner: nfq-augmented
    delay: 25
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 6.22
    mean_held_out_best: 4.06
    mean_held_out_last: 7.02
  - learner: nfq-augmented
    delay: 26
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.80
    mean_over_episodes_and_seeds: 5.87
    mean_held_out_best: 4.24
    mean_held_out_last: 6.79
  - learner: nfq-augmented
    delay: 27
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.80
    mean_over_episodes_and_seeds: 6.16
    mean_held_out_best: 4.57
    mean_held_out_last: 6.96
  - learner: nfq-augmented
    delay: 28
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.50
    mean_over_episodes_and_seeds: 6.00
    mean_held_out_best: 4.44
    mean_held_out_last: 7.10
  - learner: nfq-augmented
    delay: 29
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.60
    mean_over_episodes_and_seeds: 6.19
    mean_held_out_best: 4.27
    mean_held_out_last: 6.85
  - learner: nfq-augmented
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.50
    mean_over_episodes_and_seeds: 6.15
    mean_held_out_best: 4.53
    mean_held_out_last: 7.01
  - learner: nfq-delay-line
    delay: 0
    seeds: 10
    max_over_seeds: 100.00
    mean_over_seeds: 100.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 89.90
    mean_over_episodes_and_seeds: 57.00
    mean_held_out_best: 99.09
    mean_held_out_last: 88.27
  - learner: nfq-delay-line
    delay: 1
    seeds: 10
    max_over_seeds: 69.00
    mean_over_seeds: 49.40
    std_over_seeds: 11.18
    mean_final_over_seeds: 23.40
    mean_over_episodes_and_seeds: 16.51
    mean_held_out_best: 43.63
    mean_held_out_last: 22.92
  - learner: nfq-delay-line
    delay: 2
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 12.20
    std_over_seeds: 0.92
    mean_final_over_seeds: 7.60
    mean_over_episodes_and_seeds: 6.43
    mean_held_out_best: 9.56
    mean_held_out_last: 7.85
  - learner: nfq-delay-line
    delay: 3
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 9.90
    std_over_seeds: 0.57
    mean_final_over_seeds: 6.90
    mean_over_episodes_and_seeds: 6.45
    mean_held_out_best: 7.93
    mean_held_out_last: 7.62
  - learner: nfq-delay-line
    delay: 4
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 8.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 6.80
    mean_over_episodes_and_seeds: 5.95
    mean_held_out_best: 7.06
    mean_held_out_last: 7.39
  - learner: nfq-delay-line
    delay: 5
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.40
    std_over_seeds: 0.52
    mean_final_over_seeds: 6.70
    mean_over_episodes_and_seeds: 5.67
    mean_held_out_best: 5.15
    mean_held_out_last: 6.73
  - learner: nfq-delay-line
    delay: 6
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.30
    std_over_seeds: 0.48
    mean_final_over_seeds: 6.60
    mean_over_episodes_and_seeds: 6.02
    mean_held_out_best: 5.16
    mean_held_out_last: 7.10
  - learner: nfq-delay-line
    delay: 7
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.40
    mean_over_episodes_and_seeds: 5.73
    mean_held_out_best: 4.43
    mean_held_out_last: 6.79
  - learner: nfq-delay-line
    delay: 8
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.90
    mean_over_episodes_and_seeds: 5.97
    mean_held_out_best: 4.32
    mean_held_out_last: 7.15
  - learner: nfq-delay-line
    delay: 9
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.90
    mean_over_episodes_and_seeds: 5.79
    mean_held_out_best: 4.23
    mean_held_out_last: 6.88
  - learner: nfq-delay-line
    delay: 10
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.10
    mean_over_episodes_and_seeds: 5.94
    mean_held_out_best: 4.18
    mean_held_out_last: 6.70
  - learner: nfq-delay-line
    delay: 11
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.80
    mean_over_episodes_and_seeds: 5.57
    mean_held_out_best: 4.14
    mean_held_out_last: 6.89
  - learner: nfq-delay-line
    delay: 12
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.60
    mean_over_episodes_and_seeds: 5.85
    mean_held_out_best: 3.85
    mean_held_out_last: 6.99
  - learner: nfq-delay-line
    delay: 13
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.30
    mean_over_episodes_and_seeds: 5.82
    mean_held_out_best: 3.93
    mean_held_out_last: 6.90
  - learner: nfq-delay-line
    delay: 14
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.80
    mean_over_episodes_and_seeds: 5.62
    mean_held_out_best: 4.30
    mean_held_out_last: 6.68
  - learner: nfq-delay-line
    delay: 15
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.70
    mean_over_episodes_and_seeds: 5.64
    mean_held_out_best: 3.90
    mean_held_out_last: 7.01
  - learner: nfq-delay-line
    delay: 16
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.30
    mean_over_episodes_and_seeds: 5.96
    mean_held_out_best: 4.23
    mean_held_out_last: 7.02
  - learner: nfq-delay-line
    delay: 17
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.90
    mean_over_episodes_and_seeds: 5.78
    mean_held_out_best: 3.97
    mean_held_out_last: 6.66
  - learner: nfq-delay-line
    delay: 18
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.00
    mean_over_episodes_and_seeds: 5.54
    mean_held_out_best: 4.15
    mean_held_out_last: 6.99
  - learner: nfq-delay-line
    delay: 19
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.60
    mean_over_episodes_and_seeds: 5.79
    mean_held_out_best: 4.15
    mean_held_out_last: 7.10
  - learner: nfq-delay-line
    delay: 20
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.60
    mean_over_episodes_and_seeds: 5.81
    mean_held_out_best: 4.49
    mean_held_out_last: 6.65
  - learner: nfq-delay-line
    delay: 21
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.00
    mean_over_episodes_and_seeds: 5.70
    mean_held_out_best: 4.18
    mean_held_out_last: 6.78
  - learner: nfq-delay-line
    delay: 22
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.90
    mean_over_episodes_and_seeds: 5.77
    mean_held_out_best: 3.99
    mean_held_out_last: 6.33
  - learner: nfq-delay-line
    delay: 23
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.60
    mean_over_episodes_and_seeds: 5.78
    mean_held_out_best: 4.48
    mean_held_out_last: 6.86
  - learner: nfq-delay-line
    delay: 24
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.50
    mean_over_episodes_and_seeds: 5.72
    mean_held_out_best: 4.46
    mean_held_out_last: 6.66
  - learner: nfq-delay-line
    delay: 25
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.20
    mean_over_episodes_and_seeds: 5.58
    mean_held_out_best: 4.21
    mean_held_out_last: 6.74
  - learner: nfq-delay-line
    delay: 26
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.10
    mean_over_episodes_and_seeds: 5.85
    mean_held_out_best: 4.10
    mean_held_out_last: 6.37
  - learner: nfq-delay-line
    delay: 27
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.00
    mean_over_episodes_and_seeds: 5.64
    mean_held_out_best: 3.80
    mean_held_out_last: 6.46
  - learner: nfq-delay-line
    delay: 28
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.70
    mean_over_episodes_and_seeds: 5.44
    mean_held_out_best: 4.08
    mean_held_out_last: 6.50
  - learner: nfq-delay-line
    delay: 29
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.40
    mean_over_episodes_and_seeds: 5.92
    mean_held_out_best: 3.82
    mean_held_out_last: 6.69
  - learner: nfq-delay-line
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.50
    mean_over_episodes_and_seeds: 5.88
    mean_held_out_best: 4.21
    mean_held_out_last: 6.52
  - learner: nfq-memoryless
    delay: 0
    seeds: 10
    max_over_seeds: 100.00
    mean_over_seeds: 100.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 82.60
    mean_over_episodes_and_seeds: 53.00
    mean_held_out_best: 99.04
    mean_held_out_last: 81.75
  - learner: nfq-memoryless
    delay: 1
    seeds: 10
    max_over_seeds: 65.00
    mean_over_seeds: 49.10
    std_over_seeds: 9.98
    mean_final_over_seeds: 25.20
    mean_over_episodes_and_seeds: 15.75
    mean_held_out_best: 43.92
    mean_held_out_last: 25.31
  - learner: nfq-memoryless
    delay: 2
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 12.00
    std_over_seeds: 1.56
    mean_final_over_seeds: 7.70
    mean_over_episodes_and_seeds: 6.11
    mean_held_out_best: 8.76
    mean_held_out_last: 8.40
  - learner: nfq-memoryless
    delay: 3
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 10.60
    std_over_seeds: 1.07
    mean_final_over_seeds: 7.10
    mean_over_episodes_and_seeds: 6.47
    mean_held_out_best: 7.63
    mean_held_out_last: 6.79
  - learner: nfq-memoryless
    delay: 4
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 8.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.70
    mean_over_episodes_and_seeds: 5.96
    mean_held_out_best: 6.71
    mean_held_out_last: 6.96
  - learner: nfq-memoryless
    delay: 5
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.60
    std_over_seeds: 0.52
    mean_final_over_seeds: 6.40
    mean_over_episodes_and_seeds: 5.79
    mean_held_out_best: 5.55
    mean_held_out_last: 7.02
  - learner: nfq-memoryless
    delay: 6
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.40
    std_over_seeds: 0.52
    mean_final_over_seeds: 6.30
    mean_over_episodes_and_seeds: 6.08
    mean_held_out_best: 5.46
    mean_held_out_last: 6.90
  - learner: nfq-memoryless
    delay: 7
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.50
    mean_over_episodes_and_seeds: 5.85
    mean_held_out_best: 4.15
    mean_held_out_last: 6.98
  - learner: nfq-memoryless
    delay: 8
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 7.00
    mean_over_episodes_and_seeds: 6.05
    mean_held_out_best: 4.75
    mean_held_out_last: 7.08
  - learner: nfq-memoryless
    delay: 9
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.20
    mean_over_episodes_and_seeds: 6.02
    mean_held_out_best: 4.60
    mean_held_out_last: 6.66
  - learner: nfq-memoryless
    delay: 10
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.70
    mean_over_episodes_and_seeds: 6.09
    mean_held_out_best: 5.30
    mean_held_out_last: 7.17
  - learner: nfq-memoryless
    delay: 11
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.80
    mean_over_episodes_and_seeds: 6.13
    mean_held_out_best: 4.46
    mean_held_out_last: 6.62
  - learner: nfq-memoryless
    delay: 12
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.70
    mean_over_episodes_and_seeds: 5.89
    mean_held_out_best: 4.46
    mean_held_out_last: 6.61
  - learner: nfq-memoryless
    delay: 13
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.40
    mean_over_episodes_and_seeds: 5.81
    mean_held_out_best: 4.90
    mean_held_out_last: 6.78
  - learner: nfq-memoryless
    delay: 14
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.30
    mean_over_episodes_and_seeds: 5.82
    mean_held_out_best: 4.20
    mean_held_out_last: 6.91
  - learner: nfq-memoryless
    delay: 15
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.70
    mean_over_episodes_and_seeds: 6.20
    mean_held_out_best: 3.87
    mean_held_out_last: 6.61
  - learner: nfq-memoryless
    delay: 16
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.30
    mean_over_episodes_and_seeds: 5.88
    mean_held_out_best: 4.22
    mean_held_out_last: 6.99
  - learner: nfq-memoryless
    delay: 17
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.90
    mean_over_episodes_and_seeds: 6.05
    mean_held_out_best: 4.21
    mean_held_out_last: 6.71
  - learner: nfq-memoryless
    delay: 18
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.10
    mean_over_episodes_and_seeds: 6.02
    mean_held_out_best: 3.95
    mean_held_out_last: 6.95
  - learner: nfq-memoryless
    delay: 19
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.40
    mean_over_episodes_and_seeds: 6.17
    mean_held_out_best: 3.89
    mean_held_out_last: 6.72
  - learner: nfq-memoryless
    delay: 20
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.50
    mean_over_episodes_and_seeds: 6.08
    mean_held_out_best: 4.46
    mean_held_out_last: 7.08
  - learner: nfq-memoryless
    delay: 21
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.60
    mean_over_episodes_and_seeds: 6.09
    mean_held_out_best: 5.08
    mean_held_out_last: 7.02
  - learner: nfq-memoryless
    delay: 22
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.80
    mean_over_episodes_and_seeds: 5.98
    mean_held_out_best: 4.42
    mean_held_out_last: 7.10
  - learner: nfq-memoryless
    delay: 23
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.90
    mean_over_episodes_and_seeds: 5.80
    mean_held_out_best: 6.01
    mean_held_out_last: 6.39
  - learner: nfq-memoryless
    delay: 24
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.40
    mean_over_episodes_and_seeds: 5.94
    mean_held_out_best: 4.55
    mean_held_out_last: 7.03
  - learner: nfq-memoryless
    delay: 25
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.70
    mean_over_episodes_and_seeds: 5.92
    mean_held_out_best: 4.58
    mean_held_out_last: 6.59
  - learner: nfq-memoryless
    delay: 26
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.50
    mean_over_episodes_and_seeds: 5.78
    mean_held_out_best: 3.81
    mean_held_out_last: 6.99
  - learner: nfq-memoryless
    delay: 27
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.60
    mean_over_episodes_and_seeds: 5.94
    mean_held_out_best: 4.52
    mean_held_out_last: 6.86
  - learner: nfq-memoryless
    delay: 28
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.10
    mean_over_episodes_and_seeds: 5.73
    mean_held_out_best: 4.50
    mean_held_out_last: 6.45
  - learner: nfq-memoryless
    delay: 29
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 6.10
    mean_over_episodes_and_seeds: 5.88
    mean_held_out_best: 4.84
    mean_held_out_last: 6.67
  - learner: nfq-memoryless
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 5.80
    mean_over_episodes_and_seeds: 5.84
    mean_held_out_best: 4.42
    mean_held_out_last: 6.30
episodes_to_80:
  - learner: esfq
    delay: 0
    seeds: 10
    seeds_reached: 2
    seeds_reached_held_out: 0
    mean_first_episode_80: 112.50
  - learner: esfq
    delay: 1
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 2
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 3
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 4
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 5
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 6
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 7
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 8
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 9
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 10
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 11
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 12
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 13
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 14
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 15
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 16
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 17
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 18
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 19
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 20
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 21
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 22
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 23
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 24
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 25
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 26
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 27
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 28
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 29
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq
    delay: 30
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 0
    seeds: 20
    seeds_reached: 8
    seeds_reached_held_out: 6
    mean_first_episode_80: 74.62
  - learner: esfq-action-feedback
    delay: 1
    seeds: 20
    seeds_reached: 6
    seeds_reached_held_out: 4
    mean_first_episode_80: 64.67
  - learner: esfq-action-feedback
    delay: 2
    seeds: 20
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 3
    seeds: 20
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 4
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 5
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 6
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 7
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 8
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 9
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 10
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 11
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 12
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 13
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 14
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 15
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 16
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 17
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 18
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 19
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 20
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 21
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 22
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 23
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 24
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 25
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 26
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 27
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 28
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 29
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-action-feedback
    delay: 30
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 0
    seeds: 10
    seeds_reached: 10
    seeds_reached_held_out: 9
    mean_first_episode_80: 59.80
  - learner: esfq-extended
    delay: 1
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 2
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 3
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 4
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 5
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 6
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 7
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 8
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 9
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 10
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 11
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 12
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 13
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 14
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 15
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 16
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 17
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 18
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 19
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 20
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 21
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 22
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 23
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 24
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 25
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 26
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 27
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 28
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 29
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended
    delay: 30
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 0
    seeds: 20
    seeds_reached: 20
    seeds_reached_held_out: 18
    mean_first_episode_80: 51.15
  - learner: esfq-extended-action-feedback
    delay: 1
    seeds: 20
    seeds_reached: 20
    seeds_reached_held_out: 15
    mean_first_episode_80: 66.25
  - learner: esfq-extended-action-feedback
    delay: 2
    seeds: 20
    seeds_reached: 9
    seeds_reached_held_out: 4
    mean_first_episode_80: 105.56
  - learner: esfq-extended-action-feedback
    delay: 3
    seeds: 20
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 4
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 5
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 6
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 7
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 8
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 9
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 10
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 11
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 12
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 13
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 14
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 15
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 16
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 17
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 18
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 19
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 20
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 21
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 22
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 23
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 24
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 25
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 26
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 27
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 28
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 29
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-extended-action-feedback
    delay: 30
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 0
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 1
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 2
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 3
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 4
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 5
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 6
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 7
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 8
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 9
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 10
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 11
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 12
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 13
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 14
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 15
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 16
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 17
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 18
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 19
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 20
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 21
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 22
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 23
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 24
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 25
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 26
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 27
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 28
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 29
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-searched
    delay: 30
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 0
    seeds: 20
    seeds_reached: 11
    seeds_reached_held_out: 8
    mean_first_episode_80: 74.64
  - learner: esfq-washout-1
    delay: 1
    seeds: 20
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 2
    seeds: 20
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 3
    seeds: 20
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 4
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 5
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 6
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 7
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 8
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 9
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 10
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 11
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 12
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 13
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 14
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 15
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 16
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 17
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 18
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 19
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 20
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 21
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 22
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 23
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 24
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 25
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 26
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 27
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 28
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 29
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: esfq-washout-1
    delay: 30
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 0
    seeds: 20
    seeds_reached: 20
    seeds_reached_held_out: 14
    mean_first_episode_80: 52.25
  - learner: nfq-augmented
    delay: 1
    seeds: 20
    seeds_reached: 20
    seeds_reached_held_out: 18
    mean_first_episode_80: 57.00
  - learner: nfq-augmented
    delay: 2
    seeds: 20
    seeds_reached: 19
    seeds_reached_held_out: 12
    mean_first_episode_80: 75.42
  - learner: nfq-augmented
    delay: 3
    seeds: 20
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 4
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 5
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 6
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 7
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 8
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 9
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 10
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 11
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 12
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 13
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 14
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 15
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 16
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 17
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 18
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 19
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 20
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 21
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 22
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 23
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 24
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 25
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 26
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 27
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 28
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 29
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-augmented
    delay: 30
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 0
    seeds: 10
    seeds_reached: 10
    seeds_reached_held_out: 8
    mean_first_episode_80: 49.40
  - learner: nfq-delay-line
    delay: 1
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 2
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 3
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 4
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 5
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 6
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 7
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 8
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 9
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 10
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 11
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 12
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 13
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 14
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 15
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 16
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 17
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 18
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 19
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 20
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 21
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 22
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 23
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 24
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 25
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 26
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 27
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 28
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 29
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-delay-line
    delay: 30
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 0
    seeds: 10
    seeds_reached: 10
    seeds_reached_held_out: 10
    mean_first_episode_80: 52.40
  - learner: nfq-memoryless
    delay: 1
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 2
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 3
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 4
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 5
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 6
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 7
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 8
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 9
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 10
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 11
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 12
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 13
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 14
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 15
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 16
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 17
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 18
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 19
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 20
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 21
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 22
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 23
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 24
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 25
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 26
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 27
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 28
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 29
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
  - learner: nfq-memoryless
    delay: 30
    seeds: 10
    seeds_reached: 0
    seeds_reached_held_out: 0
    mean_first_episode_80: null
