# large-reservoir (default profile): the numbers its figure shows; floats to 2 decimals
target: large-reservoir
profile: default
max_goal_reach:
  - learner: ridge-n100
    delay: 1
    seeds: 2
    max_over_seeds: 10.00
    mean_over_seeds: 7.50
    std_over_seeds: 3.54
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.60
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: ridge-n100
    delay: 10
    seeds: 2
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: ridge-n1000
    delay: 1
    seeds: 2
    max_over_seeds: 12.00
    mean_over_seeds: 8.50
    std_over_seeds: 4.95
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.58
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: ridge-n1000
    delay: 10
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.04
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: ridge-n20
    delay: 1
    seeds: 2
    max_over_seeds: 5.00
    mean_over_seeds: 5.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.50
    mean_over_episodes_and_seeds: 2.50
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: ridge-n20
    delay: 10
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: ridge-n300
    delay: 1
    seeds: 2
    max_over_seeds: 5.00
    mean_over_seeds: 2.50
    std_over_seeds: 3.54
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.29
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: ridge-n300
    delay: 10
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: null
    mean_held_out_last: null
