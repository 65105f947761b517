# literal-audit-confirm (full profile): the numbers its figure shows; floats to 2 decimals
target: literal-audit-confirm
profile: full
sensitivity:
  - learner: nfq-augmented
    factor: clamp-targets
    delay: 1
    measure: best
    pairs: 20
    mean_difference_pct: 22.50
    ci95_low: 8.03
    ci95_high: 37.48
    p_holm: 0.01
  - learner: nfq-augmented
    factor: output-linear
    delay: 1
    measure: best
    pairs: 20
    mean_difference_pct: 23.75
    ci95_low: 3.56
    ci95_high: 37.94
    p_holm: 0.05
  - learner: nfq-augmented
    factor: rprop-plus
    delay: 1
    measure: best
    pairs: 20
    mean_difference_pct: 13.25
    ci95_low: -6.48
    ci95_high: 35.17
    p_holm: 0.17
  - learner: nfq-augmented
    factor: clamp-targets
    delay: 1
    measure: final
    pairs: 20
    mean_difference_pct: 19.45
    ci95_low: 12.74
    ci95_high: 27.90
    p_holm: 0.00
  - learner: nfq-augmented
    factor: output-linear
    delay: 1
    measure: final
    pairs: 20
    mean_difference_pct: 8.55
    ci95_low: 1.06
    ci95_high: 19.52
    p_holm: 0.03
  - learner: nfq-augmented
    factor: rprop-plus
    delay: 1
    measure: final
    pairs: 20
    mean_difference_pct: 15.75
    ci95_low: 3.34
    ci95_high: 37.60
    p_holm: 0.03
  - learner: nfq-augmented
    factor: clamp-targets
    delay: 1
    measure: held_out_best
    pairs: 20
    mean_difference_pct: 18.57
    ci95_low: 4.73
    ci95_high: 32.87
    p_holm: 0.03
  - learner: nfq-augmented
    factor: output-linear
    delay: 1
    measure: held_out_best
    pairs: 20
    mean_difference_pct: 24.12
    ci95_low: 4.21
    ci95_high: 38.94
    p_holm: 0.05
  - learner: nfq-augmented
    factor: rprop-plus
    delay: 1
    measure: held_out_best
    pairs: 20
    mean_difference_pct: 12.87
    ci95_low: -7.21
    ci95_high: 35.43
    p_holm: 0.20
