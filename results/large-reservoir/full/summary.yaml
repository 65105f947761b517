# large-reservoir (full profile): the numbers its figure shows; floats to 2 decimals
target: large-reservoir
profile: full
max_goal_reach:
  - learner: ridge-n100
    delay: 1
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 6.10
    std_over_seeds: 1.85
    mean_final_over_seeds: 1.50
    mean_over_episodes_and_seeds: 1.74
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: ridge-n100
    delay: 5
    seeds: 10
    max_over_seeds: 4.00
    mean_over_seeds: 3.20
    std_over_seeds: 0.92
    mean_final_over_seeds: 2.30
    mean_over_episodes_and_seeds: 2.29
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: ridge-n100
    delay: 10
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: ridge-n1000
    delay: 1
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 5.80
    std_over_seeds: 2.20
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 3.54
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: ridge-n1000
    delay: 5
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 3.60
    std_over_seeds: 1.35
    mean_final_over_seeds: 2.30
    mean_over_episodes_and_seeds: 2.32
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: ridge-n1000
    delay: 10
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.30
    std_over_seeds: 0.48
    mean_final_over_seeds: 0.10
    mean_over_episodes_and_seeds: 0.06
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: ridge-n20
    delay: 1
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 6.10
    std_over_seeds: 3.48
    mean_final_over_seeds: 3.10
    mean_over_episodes_and_seeds: 2.98
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: ridge-n20
    delay: 5
    seeds: 10
    max_over_seeds: 3.00
    mean_over_seeds: 2.20
    std_over_seeds: 1.03
    mean_final_over_seeds: 1.80
    mean_over_episodes_and_seeds: 1.79
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: ridge-n20
    delay: 10
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: ridge-n300
    delay: 1
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 4.90
    std_over_seeds: 1.97
    mean_final_over_seeds: 3.00
    mean_over_episodes_and_seeds: 3.15
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: ridge-n300
    delay: 5
    seeds: 10
    max_over_seeds: 5.00
    mean_over_seeds: 3.50
    std_over_seeds: 1.27
    mean_final_over_seeds: 2.90
    mean_over_episodes_and_seeds: 2.96
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: ridge-n300
    delay: 10
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.20
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: null
    mean_held_out_last: null
