# large-reservoir (default profile): the numbers its figure shows; floats to 2 decimals
target: large-reservoir
profile: default
max_goal_reach:
  - learner: ridge-n100
    delay: 1
    seeds: 2
    max_over_seeds: 11.00
    mean_over_seeds: 8.00
    std_over_seeds: 4.24
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.22
    mean_held_out_best: 6.10
    mean_held_out_last: 2.80
  - learner: ridge-n100
    delay: 10
    seeds: 2
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.20
    mean_held_out_last: 0.35
  - learner: ridge-n1000
    delay: 1
    seeds: 2
    max_over_seeds: 11.00
    mean_over_seeds: 8.00
    std_over_seeds: 4.24
    mean_final_over_seeds: 2.50
    mean_over_episodes_and_seeds: 3.78
    mean_held_out_best: 2.85
    mean_held_out_last: 2.45
  - learner: ridge-n1000
    delay: 10
    seeds: 2
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.20
    mean_held_out_last: 0.50
  - learner: ridge-n20
    delay: 1
    seeds: 2
    max_over_seeds: 5.00
    mean_over_seeds: 5.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 2.50
    mean_over_episodes_and_seeds: 2.60
    mean_held_out_best: 2.10
    mean_held_out_last: 2.45
  - learner: ridge-n20
    delay: 10
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: 0.15
    mean_held_out_last: 0.35
  - learner: ridge-n2000
    delay: 1
    seeds: 2
    max_over_seeds: 10.00
    mean_over_seeds: 7.50
    std_over_seeds: 3.54
    mean_final_over_seeds: 4.00
    mean_over_episodes_and_seeds: 1.66
    mean_held_out_best: 4.30
    mean_held_out_last: 2.45
  - learner: ridge-n2000
    delay: 10
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.01
    mean_held_out_best: 0.50
    mean_held_out_last: 0.25
  - learner: ridge-n300
    delay: 1
    seeds: 2
    max_over_seeds: 6.00
    mean_over_seeds: 5.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.36
    mean_held_out_best: 3.25
    mean_held_out_last: 2.80
  - learner: ridge-n300
    delay: 10
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.71
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.02
    mean_held_out_best: 0.20
    mean_held_out_last: 0.55
  - learner: ridge-n5000
    delay: 1
    seeds: 2
    max_over_seeds: 11.00
    mean_over_seeds: 9.50
    std_over_seeds: 2.12
    mean_final_over_seeds: 3.50
    mean_over_episodes_and_seeds: 4.30
    mean_held_out_best: 3.20
    mean_held_out_last: 2.45
  - learner: ridge-n5000
    delay: 10
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.03
    mean_held_out_best: 0.30
    mean_held_out_last: 0.40
