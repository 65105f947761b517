# precision (full profile): the numbers its figure shows; floats to 2 decimals
target: precision
profile: full
paired_differences:
  - learner: esfq-washout-1-f64
    versus: esfq-washout-1-f32
    delay: 0
    pairs: 10
    mean_difference_pct: -0.50
    ci95_low: -6.20
    ci95_high: 7.50
  - learner: esfq-washout-1-f64
    versus: esfq-washout-1-f32
    delay: 1
    pairs: 10
    mean_difference_pct: -1.80
    ci95_low: -4.30
    ci95_high: 0.30
  - learner: esfq-washout-1-f64
    versus: esfq-washout-1-f32
    delay: 3
    pairs: 10
    mean_difference_pct: 0.30
    ci95_low: -0.90
    ci95_high: 1.50
  - learner: esfq-washout-1-f64
    versus: esfq-washout-1-f32
    delay: 5
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: -0.60
    ci95_high: 0.60
  - learner: esfq-washout-1-f64
    versus: esfq-washout-1-f32
    delay: 10
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: -0.40
    ci95_high: 0.40
  - learner: nfq-delay-line-f64
    versus: nfq-delay-line-f32
    delay: 0
    pairs: 10
    mean_difference_pct: 1.00
    ci95_low: -22.90
    ci95_high: 25.50
  - learner: nfq-delay-line-f64
    versus: nfq-delay-line-f32
    delay: 1
    pairs: 10
    mean_difference_pct: -0.20
    ci95_low: -1.80
    ci95_high: 1.30
  - learner: nfq-delay-line-f64
    versus: nfq-delay-line-f32
    delay: 3
    pairs: 10
    mean_difference_pct: 0.10
    ci95_low: -1.00
    ci95_high: 1.20
  - learner: nfq-delay-line-f64
    versus: nfq-delay-line-f32
    delay: 5
    pairs: 10
    mean_difference_pct: 0.40
    ci95_low: -0.30
    ci95_high: 1.20
  - learner: nfq-delay-line-f64
    versus: nfq-delay-line-f32
    delay: 10
    pairs: 10
    mean_difference_pct: 0.10
    ci95_low: -0.20
    ci95_high: 0.40
max_goal_reach:
  - learner: esfq-washout-1-f32
    delay: 0
    seeds: 10
    max_over_seeds: 39.00
    mean_over_seeds: 15.30
    std_over_seeds: 9.32
  - learner: esfq-washout-1-f32
    delay: 1
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 9.90
    std_over_seeds: 2.92
  - learner: esfq-washout-1-f32
    delay: 3
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 6.20
    std_over_seeds: 1.62
  - learner: esfq-washout-1-f32
    delay: 5
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 4.30
    std_over_seeds: 1.16
  - learner: esfq-washout-1-f32
    delay: 10
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.20
    std_over_seeds: 0.42
  - learner: esfq-washout-1-f64
    delay: 0
    seeds: 10
    max_over_seeds: 41.00
    mean_over_seeds: 14.80
    std_over_seeds: 11.68
  - learner: esfq-washout-1-f64
    delay: 1
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 8.10
    std_over_seeds: 2.38
  - learner: esfq-washout-1-f64
    delay: 3
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 6.50
    std_over_seeds: 1.58
  - learner: esfq-washout-1-f64
    delay: 5
    seeds: 10
    max_over_seeds: 5.00
    mean_over_seeds: 4.30
    std_over_seeds: 0.67
  - learner: esfq-washout-1-f64
    delay: 10
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.20
    std_over_seeds: 0.42
  - learner: nfq-delay-line-f32
    delay: 0
    seeds: 10
    max_over_seeds: 82.00
    mean_over_seeds: 35.80
    std_over_seeds: 27.04
  - learner: nfq-delay-line-f32
    delay: 1
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 9.40
    std_over_seeds: 2.12
  - learner: nfq-delay-line-f32
    delay: 3
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 7.70
    std_over_seeds: 1.57
  - learner: nfq-delay-line-f32
    delay: 5
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 4.80
    std_over_seeds: 0.79
  - learner: nfq-delay-line-f32
    delay: 10
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.30
    std_over_seeds: 0.48
  - learner: nfq-delay-line-f64
    delay: 0
    seeds: 10
    max_over_seeds: 87.00
    mean_over_seeds: 36.80
    std_over_seeds: 28.09
  - learner: nfq-delay-line-f64
    delay: 1
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 9.20
    std_over_seeds: 1.55
  - learner: nfq-delay-line-f64
    delay: 3
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 7.80
    std_over_seeds: 1.75
  - learner: nfq-delay-line-f64
    delay: 5
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 5.20
    std_over_seeds: 0.79
  - learner: nfq-delay-line-f64
    delay: 10
    seeds: 10
    max_over_seeds: 2.00
    mean_over_seeds: 1.40
    std_over_seeds: 0.52
