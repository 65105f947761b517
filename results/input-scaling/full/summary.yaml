# input-scaling (full profile): the numbers its figure shows; floats to 2 decimals
target: input-scaling
profile: full
max_goal_reach:
  - learner: esfq-in1
    delay: 1
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 9.40
    std_over_seeds: 3.27
  - learner: esfq-in1
    delay: 3
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 6.30
    std_over_seeds: 1.57
  - learner: esfq-in1
    delay: 5
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 3.90
    std_over_seeds: 1.20
  - learner: esfq-in1
    delay: 10
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.30
    std_over_seeds: 0.48
  - learner: esfq-in10
    delay: 1
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 10.40
    std_over_seeds: 2.07
  - learner: esfq-in10
    delay: 3
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 8.00
    std_over_seeds: 0.94
  - learner: esfq-in10
    delay: 5
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 5.90
    std_over_seeds: 0.74
  - learner: esfq-in10
    delay: 10
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.47
  - learner: esfq-in3
    delay: 1
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 11.60
    std_over_seeds: 2.59
  - learner: esfq-in3
    delay: 3
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 6.90
    std_over_seeds: 1.85
  - learner: esfq-in3
    delay: 5
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 4.80
    std_over_seeds: 0.92
  - learner: esfq-in3
    delay: 10
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 0.70
    std_over_seeds: 0.67
