# large-reservoir (full profile): the numbers its figure shows; floats to 2 decimals
target: large-reservoir
profile: full
max_goal_reach:
  - learner: ridge-n100
    delay: 1
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 6.60
    std_over_seeds: 2.17
    mean_final_over_seeds: 2.60
    mean_over_episodes_and_seeds: 2.79
    mean_held_out_best: 3.11
    mean_held_out_last: 2.79
  - learner: ridge-n100
    delay: 5
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 4.00
    std_over_seeds: 1.05
    mean_final_over_seeds: 2.40
    mean_over_episodes_and_seeds: 2.22
    mean_held_out_best: 2.47
    mean_held_out_last: 1.99
  - learner: ridge-n100
    delay: 10
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.60
    std_over_seeds: 0.52
    mean_final_over_seeds: 0.10
    mean_over_episodes_and_seeds: 0.04
    mean_held_out_best: 0.45
    mean_held_out_last: 0.38
  - learner: ridge-n1000
    delay: 1
    seeds: 10
    max_over_seeds: 24.00
    mean_over_seeds: 8.90
    std_over_seeds: 6.61
    mean_final_over_seeds: 2.80
    mean_over_episodes_and_seeds: 2.94
    mean_held_out_best: 4.96
    mean_held_out_last: 2.39
  - learner: ridge-n1000
    delay: 5
    seeds: 10
    max_over_seeds: 5.00
    mean_over_seeds: 3.30
    std_over_seeds: 0.82
    mean_final_over_seeds: 1.80
    mean_over_episodes_and_seeds: 1.86
    mean_held_out_best: 2.51
    mean_held_out_last: 1.88
  - learner: ridge-n1000
    delay: 10
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.32
    mean_held_out_last: 0.32
  - learner: ridge-n20
    delay: 1
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 5.40
    std_over_seeds: 0.97
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 3.90
    mean_held_out_best: 2.31
    mean_held_out_last: 2.24
  - learner: ridge-n20
    delay: 5
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 4.10
    std_over_seeds: 0.88
    mean_final_over_seeds: 2.10
    mean_over_episodes_and_seeds: 2.05
    mean_held_out_best: 2.45
    mean_held_out_last: 1.80
  - learner: ridge-n20
    delay: 10
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.67
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.05
    mean_held_out_best: 0.32
    mean_held_out_last: 0.35
  - learner: ridge-n2000
    delay: 1
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 7.80
    std_over_seeds: 2.35
    mean_final_over_seeds: 2.60
    mean_over_episodes_and_seeds: 3.24
    mean_held_out_best: 3.40
    mean_held_out_last: 2.44
  - learner: ridge-n2000
    delay: 5
    seeds: 10
    max_over_seeds: 5.00
    mean_over_seeds: 4.20
    std_over_seeds: 0.42
    mean_final_over_seeds: 2.10
    mean_over_episodes_and_seeds: 2.12
    mean_held_out_best: 2.32
    mean_held_out_last: 1.87
  - learner: ridge-n2000
    delay: 10
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.30
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.37
    mean_held_out_last: 0.44
  - learner: ridge-n300
    delay: 1
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 7.20
    std_over_seeds: 3.43
    mean_final_over_seeds: 2.50
    mean_over_episodes_and_seeds: 2.73
    mean_held_out_best: 4.00
    mean_held_out_last: 2.73
  - learner: ridge-n300
    delay: 5
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 4.40
    std_over_seeds: 0.97
    mean_final_over_seeds: 1.90
    mean_over_episodes_and_seeds: 1.95
    mean_held_out_best: 2.58
    mean_held_out_last: 1.84
  - learner: ridge-n300
    delay: 10
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 0.70
    std_over_seeds: 0.67
    mean_final_over_seeds: 0.10
    mean_over_episodes_and_seeds: 0.09
    mean_held_out_best: 0.36
    mean_held_out_last: 0.34
  - learner: ridge-n5000
    delay: 1
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 7.00
    std_over_seeds: 2.94
    mean_final_over_seeds: 3.70
    mean_over_episodes_and_seeds: 3.89
    mean_held_out_best: 2.96
    mean_held_out_last: 2.46
  - learner: ridge-n5000
    delay: 5
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 4.90
    std_over_seeds: 1.45
    mean_final_over_seeds: 1.90
    mean_over_episodes_and_seeds: 2.09
    mean_held_out_best: 2.60
    mean_held_out_last: 1.72
  - learner: ridge-n5000
    delay: 10
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.60
    std_over_seeds: 0.52
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.02
    mean_held_out_best: 0.34
    mean_held_out_last: 0.27
