# ridge-pendulum (full profile): the numbers its figure shows; floats to 2 decimals
target: ridge-pendulum
profile: full
max_goal_reach:
  - learner: esfq
    delay: 1
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 7.20
    std_over_seeds: 2.15
    mean_final_over_seeds: 4.30
    mean_over_episodes_and_seeds: 4.00
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: esfq
    delay: 5
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 4.40
    std_over_seeds: 1.35
    mean_final_over_seeds: 3.00
    mean_over_episodes_and_seeds: 2.60
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: esfq
    delay: 10
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.20
    std_over_seeds: 0.42
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: esfq
    delay: 15
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: esfq
    delay: 20
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.53
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.02
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: esfq
    delay: 25
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: esfq
    delay: 30
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: esfq-ridge
    delay: 1
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 6.10
    std_over_seeds: 2.33
    mean_final_over_seeds: 2.10
    mean_over_episodes_and_seeds: 1.93
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: esfq-ridge
    delay: 5
    seeds: 10
    max_over_seeds: 5.00
    mean_over_seeds: 3.40
    std_over_seeds: 0.84
    mean_final_over_seeds: 1.70
    mean_over_episodes_and_seeds: 1.75
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: esfq-ridge
    delay: 10
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.10
    std_over_seeds: 0.32
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: esfq-ridge
    delay: 15
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: esfq-ridge
    delay: 20
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: esfq-ridge
    delay: 25
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: null
    mean_held_out_last: null
  - learner: esfq-ridge
    delay: 30
    seeds: 10
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
    mean_final_over_seeds: 0.00
    mean_over_episodes_and_seeds: 0.00
    mean_held_out_best: null
    mean_held_out_last: null
