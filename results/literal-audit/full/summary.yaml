# literal-audit (full profile): the numbers its figure shows; floats to 2 decimals
target: literal-audit
profile: full
sensitivity:
  - learner: nfq-augmented
    factor: action-newtons
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 9.70
    ci95_low: -8.64
    ci95_high: 56.17
    p_holm: 1.00
  - learner: nfq-augmented
    factor: action-zero-one
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 16.90
    ci95_low: -8.77
    ci95_high: 47.70
    p_holm: 1.00
  - learner: nfq-augmented
    factor: best-last-tie
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: clamp-targets
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 38.20
    ci95_low: 9.74
    ci95_high: 59.87
    p_holm: 0.17
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 12.30
    ci95_low: -1.14
    ci95_high: 51.98
    p_holm: 0.52
  - learner: nfq-augmented
    factor: init-0-1
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 3.50
    ci95_low: -9.88
    ci95_high: 19.05
    p_holm: 1.00
  - learner: nfq-augmented
    factor: output-linear
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 34.40
    ci95_low: 14.34
    ci95_high: 54.11
    p_holm: 0.06
  - learner: nfq-augmented
    factor: precision-f64
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 10.30
    ci95_low: -6.38
    ci95_high: 27.83
    p_holm: 1.00
  - learner: nfq-augmented
    factor: rprop-keep
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 3.00
    ci95_low: -13.23
    ci95_high: 31.81
    p_holm: 1.00
  - learner: nfq-augmented
    factor: rprop-plus
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 35.60
    ci95_low: 11.03
    ci95_high: 56.50
    p_holm: 0.13
  - learner: nfq-augmented
    factor: action-newtons
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 2.80
    ci95_low: -2.42
    ci95_high: 23.00
    p_holm: 0.70
  - learner: nfq-augmented
    factor: action-zero-one
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 13.50
    ci95_low: -1.52
    ci95_high: 68.00
    p_holm: 0.35
  - learner: nfq-augmented
    factor: best-last-tie
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: clamp-targets
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 21.00
    ci95_low: 8.05
    ci95_high: 40.80
    p_holm: 0.03
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 3.90
    ci95_low: -0.01
    ci95_high: 18.04
    p_holm: 0.35
  - learner: nfq-augmented
    factor: init-0-1
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 3.40
    ci95_low: -1.61
    ci95_high: 15.82
    p_holm: 0.70
  - learner: nfq-augmented
    factor: output-linear
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 11.20
    ci95_low: 1.47
    ci95_high: 25.37
    p_holm: 0.18
  - learner: nfq-augmented
    factor: precision-f64
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 3.80
    ci95_low: -2.47
    ci95_high: 30.12
    p_holm: 0.70
  - learner: nfq-augmented
    factor: rprop-keep
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 7.70
    ci95_low: -1.74
    ci95_high: 69.00
    p_holm: 0.70
  - learner: nfq-augmented
    factor: rprop-plus
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 28.10
    ci95_low: 11.76
    ci95_high: 57.93
    p_holm: 0.02
  - learner: nfq-augmented
    factor: action-newtons
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 9.66
    ci95_low: -8.41
    ci95_high: 47.38
    p_holm: 1.00
  - learner: nfq-augmented
    factor: action-zero-one
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 16.57
    ci95_low: -9.12
    ci95_high: 50.56
    p_holm: 1.00
  - learner: nfq-augmented
    factor: best-last-tie
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.26
    ci95_low: -1.31
    ci95_high: 4.54
    p_holm: 1.00
  - learner: nfq-augmented
    factor: clamp-targets
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 39.16
    ci95_low: 9.63
    ci95_high: 61.60
    p_holm: 0.25
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 12.67
    ci95_low: -0.92
    ci95_high: 44.60
    p_holm: 0.38
  - learner: nfq-augmented
    factor: init-0-1
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 1.82
    ci95_low: -12.25
    ci95_high: 17.52
    p_holm: 1.00
  - learner: nfq-augmented
    factor: output-linear
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 34.99
    ci95_low: 9.97
    ci95_high: 54.75
    p_holm: 0.16
  - learner: nfq-augmented
    factor: precision-f64
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 9.59
    ci95_low: -7.70
    ci95_high: 27.51
    p_holm: 1.00
  - learner: nfq-augmented
    factor: rprop-keep
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 3.34
    ci95_low: -13.14
    ci95_high: 32.91
    p_holm: 1.00
  - learner: nfq-augmented
    factor: rprop-plus
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 34.26
    ci95_low: 10.96
    ci95_high: 55.76
    p_holm: 0.16
