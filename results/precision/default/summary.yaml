# precision (default profile): the numbers its figure shows; floats to 2 decimals
target: precision
profile: default
max_goal_reach:
  - learner: esfq-washout-1-f32
    delay: 0
    seeds: 3
    max_over_seeds: 39.00
    mean_over_seeds: 24.67
    std_over_seeds: 13.20
  - learner: esfq-washout-1-f32
    delay: 1
    seeds: 3
    max_over_seeds: 10.00
    mean_over_seeds: 9.00
    std_over_seeds: 1.73
  - learner: esfq-washout-1-f32
    delay: 3
    seeds: 3
    max_over_seeds: 9.00
    mean_over_seeds: 6.33
    std_over_seeds: 2.31
  - learner: esfq-washout-1-f32
    delay: 5
    seeds: 3
    max_over_seeds: 5.00
    mean_over_seeds: 4.67
    std_over_seeds: 0.58
  - learner: esfq-washout-1-f64
    delay: 0
    seeds: 3
    max_over_seeds: 11.00
    mean_over_seeds: 9.33
    std_over_seeds: 1.53
  - learner: esfq-washout-1-f64
    delay: 1
    seeds: 3
    max_over_seeds: 15.00
    mean_over_seeds: 9.67
    std_over_seeds: 4.62
  - learner: esfq-washout-1-f64
    delay: 3
    seeds: 3
    max_over_seeds: 6.00
    mean_over_seeds: 5.33
    std_over_seeds: 0.58
  - learner: esfq-washout-1-f64
    delay: 5
    seeds: 3
    max_over_seeds: 6.00
    mean_over_seeds: 4.33
    std_over_seeds: 1.53
  - learner: nfq-delay-line-f32
    delay: 0
    seeds: 3
    max_over_seeds: 40.00
    mean_over_seeds: 19.33
    std_over_seeds: 17.93
  - learner: nfq-delay-line-f32
    delay: 1
    seeds: 3
    max_over_seeds: 12.00
    mean_over_seeds: 9.67
    std_over_seeds: 2.52
  - learner: nfq-delay-line-f32
    delay: 3
    seeds: 3
    max_over_seeds: 9.00
    mean_over_seeds: 8.00
    std_over_seeds: 1.73
  - learner: nfq-delay-line-f32
    delay: 5
    seeds: 3
    max_over_seeds: 5.00
    mean_over_seeds: 4.67
    std_over_seeds: 0.58
  - learner: nfq-delay-line-f64
    delay: 0
    seeds: 3
    max_over_seeds: 31.00
    mean_over_seeds: 19.67
    std_over_seeds: 10.60
  - learner: nfq-delay-line-f64
    delay: 1
    seeds: 3
    max_over_seeds: 14.00
    mean_over_seeds: 12.33
    std_over_seeds: 1.53
  - learner: nfq-delay-line-f64
    delay: 3
    seeds: 3
    max_over_seeds: 9.00
    mean_over_seeds: 7.33
    std_over_seeds: 1.53
  - learner: nfq-delay-line-f64
    delay: 5
    seeds: 3
    max_over_seeds: 7.00
    mean_over_seeds: 6.33
    std_over_seeds: 0.58
