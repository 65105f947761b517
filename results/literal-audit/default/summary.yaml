# literal-audit (default profile): the numbers its figure shows; floats to 2 decimals
target: literal-audit
profile: default
sensitivity:
  - learner: nfq-augmented
    factor: action-newtons
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 31.50
    ci95_low: 6.00
    ci95_high: 57.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: action-zero-one
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: -15.50
    ci95_low: -39.00
    ci95_high: 8.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: best-last-tie
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: clamp-targets
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 16.00
    ci95_low: -9.00
    ci95_high: 41.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 21.00
    ci95_low: 7.00
    ci95_high: 35.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: init-0-1
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: -20.00
    ci95_low: -36.00
    ci95_high: -4.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: output-linear
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 31.50
    ci95_low: -2.00
    ci95_high: 65.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: precision-f64
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 28.00
    ci95_low: 21.00
    ci95_high: 35.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: rprop-keep
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: -26.00
    ci95_low: -43.00
    ci95_high: -9.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: rprop-plus
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 2.00
    ci95_low: -16.00
    ci95_high: 20.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: action-newtons
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 5.50
    ci95_low: 3.00
    ci95_high: 8.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: action-zero-one
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: -3.00
    ci95_high: 3.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: best-last-tie
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: clamp-targets
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 35.50
    ci95_low: 4.00
    ci95_high: 67.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 6.00
    ci95_low: 3.00
    ci95_high: 9.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: init-0-1
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 5.00
    ci95_low: 4.00
    ci95_high: 6.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: output-linear
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 21.50
    ci95_low: 9.00
    ci95_high: 34.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: precision-f64
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 26.00
    ci95_low: 19.00
    ci95_high: 33.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: rprop-keep
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 4.00
    ci95_low: 4.00
    ci95_high: 4.00
    p_holm: 0.00
  - learner: nfq-augmented
    factor: rprop-plus
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 10.00
    ci95_low: 0.00
    ci95_high: 20.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: action-newtons
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 33.15
    ci95_low: 13.20
    ci95_high: 53.10
    p_holm: 1.00
  - learner: nfq-augmented
    factor: action-zero-one
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -15.05
    ci95_low: -35.00
    ci95_high: 4.90
    p_holm: 1.00
  - learner: nfq-augmented
    factor: best-last-tie
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -1.85
    ci95_low: -3.70
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: clamp-targets
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 17.75
    ci95_low: -10.00
    ci95_high: 45.50
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 22.45
    ci95_low: 6.40
    ci95_high: 38.50
    p_holm: 1.00
  - learner: nfq-augmented
    factor: init-0-1
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -21.95
    ci95_low: -40.00
    ci95_high: -3.90
    p_holm: 1.00
  - learner: nfq-augmented
    factor: output-linear
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 31.05
    ci95_low: -1.60
    ci95_high: 63.70
    p_holm: 1.00
  - learner: nfq-augmented
    factor: precision-f64
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 23.90
    ci95_low: 15.10
    ci95_high: 32.70
    p_holm: 1.00
  - learner: nfq-augmented
    factor: rprop-keep
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -24.55
    ci95_low: -41.10
    ci95_high: -8.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: rprop-plus
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 1.00
    ci95_low: -12.90
    ci95_high: 14.90
    p_holm: 1.00
