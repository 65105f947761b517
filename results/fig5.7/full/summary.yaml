# fig5.7 (full profile): the numbers its figure shows; floats to 2 decimals
target: fig5.7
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
