# literal-audit-confirm (default profile): the numbers its figure shows; floats to 2 decimals
target: literal-audit-confirm
profile: default
sensitivity:
  - learner: nfq-augmented
    factor: clamp-targets
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 15.50
    ci95_low: -34.00
    ci95_high: 65.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: output-linear
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 14.50
    ci95_low: 2.00
    ci95_high: 27.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: rprop-plus
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: -21.00
    ci95_low: -43.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: clamp-targets
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 18.00
    ci95_low: 13.00
    ci95_high: 23.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: output-linear
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 10.50
    ci95_low: 6.00
    ci95_high: 15.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: rprop-plus
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: -1.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: clamp-targets
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 16.90
    ci95_low: -30.30
    ci95_high: 64.10
    p_holm: 1.00
  - learner: nfq-augmented
    factor: output-linear
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 18.15
    ci95_low: 12.20
    ci95_high: 24.10
    p_holm: 1.00
  - learner: nfq-augmented
    factor: rprop-plus
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -19.10
    ci95_low: -36.60
    ci95_high: -1.60
    p_holm: 1.00
