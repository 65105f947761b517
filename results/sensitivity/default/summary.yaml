# sensitivity (default profile): the numbers its figure shows; floats to 2 decimals
target: sensitivity
profile: default
sensitivity:
  - learner: esfq-washout-1
    factor: clamp-targets
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: -1.50
    ci95_low: -4.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: clamp-targets
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: cycle-0-02s
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 10.00
    ci95_low: 8.00
    ci95_high: 12.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: cycle-0-02s
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 9.50
    ci95_low: 9.00
    ci95_high: 10.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: episodes-1000
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: episodes-1000
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: epsilon-0-1
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: -0.50
    ci95_low: -1.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: epsilon-0-1
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 0.50
    ci95_low: 0.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: failure-cost-1
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: -1.00
    ci95_low: -2.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: failure-cost-1
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 0.50
    ci95_low: 0.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: goal-not-terminal
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: -8.50
    ci95_low: -10.00
    ci95_high: -7.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: goal-not-terminal
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: -3.50
    ci95_low: -4.00
    ci95_high: -3.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: hint-to-goal
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 5.00
    ci95_low: 5.00
    ci95_high: 5.00
    p_holm: 0.00
  - learner: esfq-washout-1
    factor: hint-to-goal
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 0.50
    ci95_low: -1.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-autoscale
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 3.50
    ci95_low: 3.00
    ci95_high: 4.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-autoscale
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 2.50
    ci95_low: 2.00
    ci95_high: 3.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-reinit
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 20.50
    ci95_low: 19.00
    ci95_high: 22.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-reinit
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 2.00
    ci95_low: 1.00
    ci95_high: 3.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: narrow-starts
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 10.00
    ci95_low: 2.00
    ci95_high: 18.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: narrow-starts
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 9.50
    ci95_low: 8.00
    ci95_high: 11.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-first-choice
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 1.00
    ci95_low: -1.00
    ci95_high: 3.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-first-choice
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 3.50
    ci95_low: 3.00
    ci95_high: 4.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-wait
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 1.00
    ci95_low: -1.00
    ci95_high: 3.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-wait
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 4.50
    ci95_low: 4.00
    ci95_high: 5.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: clamp-targets
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 1.50
    ci95_low: 1.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: clamp-targets
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: -1.00
    ci95_low: -1.00
    ci95_high: -1.00
    p_holm: 0.00
  - learner: nfq-delay-line
    factor: cycle-0-02s
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 18.50
    ci95_low: 15.00
    ci95_high: 22.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: cycle-0-02s
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 2.00
    ci95_low: 0.00
    ci95_high: 4.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: episodes-1000
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 1.50
    ci95_low: 0.00
    ci95_high: 3.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: episodes-1000
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: epsilon-0-1
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
    p_holm: 0.00
  - learner: nfq-delay-line
    factor: epsilon-0-1
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: -1.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: failure-cost-1
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 1.50
    ci95_low: 1.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: failure-cost-1
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: -1.50
    ci95_low: -2.00
    ci95_high: -1.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: goal-not-terminal
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: -8.50
    ci95_low: -9.00
    ci95_high: -8.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: goal-not-terminal
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: -7.00
    ci95_low: -8.00
    ci95_high: -6.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: hint-to-goal
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: hint-to-goal
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-autoscale
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 3.00
    ci95_low: 1.00
    ci95_high: 5.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-autoscale
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: -1.50
    ci95_low: -3.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-reinit
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 42.50
    ci95_low: 30.00
    ci95_high: 55.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-reinit
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: -2.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: narrow-starts
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 7.00
    ci95_low: 2.00
    ci95_high: 12.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: narrow-starts
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: -2.00
    ci95_low: -2.00
    ci95_high: -2.00
    p_holm: 0.00
  - learner: nfq-delay-line
    factor: queue-first-choice
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 5.00
    ci95_low: 4.00
    ci95_high: 6.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: queue-first-choice
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 0.50
    ci95_low: 0.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: queue-wait
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 3.50
    ci95_low: 3.00
    ci95_high: 4.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: queue-wait
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: -1.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: clamp-targets
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 0.50
    ci95_low: -1.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: clamp-targets
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 1.00
    ci95_low: 0.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: cycle-0-02s
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 7.50
    ci95_low: -1.00
    ci95_high: 16.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: cycle-0-02s
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 7.00
    ci95_low: 7.00
    ci95_high: 7.00
    p_holm: 0.00
  - learner: nfq-memoryless
    factor: episodes-1000
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 7.50
    ci95_low: 3.00
    ci95_high: 12.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: episodes-1000
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 1.50
    ci95_low: 1.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: epsilon-0-1
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: -1.00
    ci95_low: -3.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: epsilon-0-1
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
    p_holm: 0.00
  - learner: nfq-memoryless
    factor: failure-cost-1
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 4.50
    ci95_low: -4.00
    ci95_high: 13.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: failure-cost-1
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: -0.50
    ci95_low: -2.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: goal-not-terminal
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: -10.50
    ci95_low: -12.00
    ci95_high: -9.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: goal-not-terminal
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: -5.00
    ci95_low: -6.00
    ci95_high: -4.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: hint-to-goal
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: -1.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: hint-to-goal
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: -2.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-autoscale
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: -1.50
    ci95_low: -4.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-autoscale
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 1.00
    ci95_low: 0.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-reinit
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 49.00
    ci95_low: 45.00
    ci95_high: 53.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-reinit
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: -1.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: narrow-starts
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 7.00
    ci95_low: 6.00
    ci95_high: 8.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: narrow-starts
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 1.00
    ci95_low: 0.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-first-choice
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 2.00
    ci95_low: -4.00
    ci95_high: 8.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-first-choice
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 2.00
    ci95_low: 1.00
    ci95_high: 3.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-wait
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 2.50
    ci95_low: 0.00
    ci95_high: 5.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-wait
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 2.50
    ci95_low: 1.00
    ci95_high: 4.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: clamp-targets
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 18.50
    ci95_low: -14.00
    ci95_high: 51.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: clamp-targets
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 1.50
    ci95_low: 1.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: cycle-0-02s
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: -16.50
    ci95_low: -31.00
    ci95_high: -2.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: cycle-0-02s
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 21.00
    ci95_low: 7.00
    ci95_high: 35.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: episodes-1000
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 20.00
    ci95_low: 0.00
    ci95_high: 40.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: episodes-1000
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 2.50
    ci95_low: 0.00
    ci95_high: 5.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: epsilon-0-1
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: -30.50
    ci95_low: -52.00
    ci95_high: -9.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: epsilon-0-1
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 0.50
    ci95_low: -1.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: -40.00
    ci95_low: -79.00
    ci95_high: -1.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 1.50
    ci95_low: 0.00
    ci95_high: 3.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: goal-not-terminal
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: -61.00
    ci95_low: -98.00
    ci95_high: -24.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: goal-not-terminal
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: -5.00
    ci95_low: -5.00
    ci95_high: -5.00
    p_holm: 0.00
  - learner: nfq-augmented
    factor: hint-to-goal
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: -11.00
    ci95_low: -70.00
    ci95_high: 48.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: hint-to-goal
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 2.50
    ci95_low: 2.00
    ci95_high: 3.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-autoscale
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 9.50
    ci95_low: -43.00
    ci95_high: 62.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-autoscale
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 4.50
    ci95_low: 4.00
    ci95_high: 5.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-reinit
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: 37.50
    ci95_low: 1.00
    ci95_high: 74.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-reinit
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 43.50
    ci95_low: 43.00
    ci95_high: 44.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: narrow-starts
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: -33.50
    ci95_low: -60.00
    ci95_high: -7.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: narrow-starts
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 9.50
    ci95_low: 4.00
    ci95_high: 15.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-first-choice
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: -1.50
    ci95_low: -3.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-first-choice
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 3.00
    ci95_low: 3.00
    ci95_high: 3.00
    p_holm: 0.00
  - learner: nfq-augmented
    factor: queue-wait
    delay: 1
    measure: best
    pairs: 2
    mean_difference_pct: -36.50
    ci95_low: -62.00
    ci95_high: -11.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-wait
    delay: 5
    measure: best
    pairs: 2
    mean_difference_pct: 8.00
    ci95_low: 4.00
    ci95_high: 12.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: clamp-targets
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: clamp-targets
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: -1.50
    ci95_low: -3.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: cycle-0-02s
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -2.50
    ci95_low: -5.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: cycle-0-02s
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: -0.50
    ci95_low: -1.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: episodes-1000
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: episodes-1000
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: epsilon-0-1
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: epsilon-0-1
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: failure-cost-1
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -1.00
    ci95_low: -2.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: failure-cost-1
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: -1.50
    ci95_low: -3.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: goal-not-terminal
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -5.00
    ci95_low: -5.00
    ci95_high: -5.00
    p_holm: 0.00
  - learner: esfq-washout-1
    factor: goal-not-terminal
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: -3.00
    ci95_low: -3.00
    ci95_high: -3.00
    p_holm: 0.00
  - learner: esfq-washout-1
    factor: hint-to-goal
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -2.50
    ci95_low: -5.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: hint-to-goal
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: -1.50
    ci95_low: -3.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-autoscale
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -2.00
    ci95_low: -3.00
    ci95_high: -1.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-autoscale
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: -1.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-reinit
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 11.00
    ci95_low: 8.00
    ci95_high: 14.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-reinit
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: -1.00
    ci95_low: -2.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: narrow-starts
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -3.00
    ci95_low: -5.00
    ci95_high: -1.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: narrow-starts
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: -3.00
    ci95_low: -3.00
    ci95_high: -3.00
    p_holm: 0.00
  - learner: esfq-washout-1
    factor: queue-first-choice
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -1.00
    ci95_low: -4.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-first-choice
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 3.50
    ci95_low: 3.00
    ci95_high: 4.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-wait
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 0.50
    ci95_low: -1.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-wait
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 4.00
    ci95_low: 4.00
    ci95_high: 4.00
    p_holm: 0.00
  - learner: nfq-delay-line
    factor: clamp-targets
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -1.50
    ci95_low: -2.00
    ci95_high: -1.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: clamp-targets
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: -0.50
    ci95_low: -1.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: cycle-0-02s
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: -4.00
    ci95_high: 4.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: cycle-0-02s
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 3.00
    ci95_low: 1.00
    ci95_high: 5.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: episodes-1000
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -1.50
    ci95_low: -2.00
    ci95_high: -1.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: episodes-1000
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: -1.00
    ci95_low: -4.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: epsilon-0-1
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -0.50
    ci95_low: -2.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: epsilon-0-1
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 1.00
    ci95_low: 0.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: failure-cost-1
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 0.50
    ci95_low: -2.00
    ci95_high: 3.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: failure-cost-1
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: -1.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: goal-not-terminal
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -6.00
    ci95_low: -7.00
    ci95_high: -5.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: goal-not-terminal
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: -2.50
    ci95_low: -4.00
    ci95_high: -1.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: hint-to-goal
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -1.00
    ci95_low: -2.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: hint-to-goal
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 1.00
    ci95_low: -1.00
    ci95_high: 3.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-autoscale
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -2.50
    ci95_low: -3.00
    ci95_high: -2.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-autoscale
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: -0.50
    ci95_low: -2.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-reinit
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 10.50
    ci95_low: 0.00
    ci95_high: 21.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-reinit
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: -1.00
    ci95_low: -1.00
    ci95_high: -1.00
    p_holm: 0.00
  - learner: nfq-delay-line
    factor: narrow-starts
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -3.50
    ci95_low: -4.00
    ci95_high: -3.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: narrow-starts
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: -1.50
    ci95_low: -4.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: queue-first-choice
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 0.50
    ci95_low: -1.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: queue-first-choice
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 3.50
    ci95_low: 3.00
    ci95_high: 4.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: queue-wait
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 0.50
    ci95_low: -6.00
    ci95_high: 7.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: queue-wait
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 1.00
    ci95_low: -1.00
    ci95_high: 3.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: clamp-targets
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 0.50
    ci95_low: -3.00
    ci95_high: 4.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: clamp-targets
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 1.00
    ci95_low: 0.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: cycle-0-02s
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -1.50
    ci95_low: -5.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: cycle-0-02s
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 4.50
    ci95_low: 3.00
    ci95_high: 6.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: episodes-1000
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: -2.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: episodes-1000
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: -1.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: epsilon-0-1
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -3.50
    ci95_low: -7.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: epsilon-0-1
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 3.50
    ci95_low: 3.00
    ci95_high: 4.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: failure-cost-1
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: -1.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: failure-cost-1
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 1.00
    ci95_low: 1.00
    ci95_high: 1.00
    p_holm: 0.00
  - learner: nfq-memoryless
    factor: goal-not-terminal
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -7.00
    ci95_low: -8.00
    ci95_high: -6.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: goal-not-terminal
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: -1.00
    ci95_low: -1.00
    ci95_high: -1.00
    p_holm: 0.00
  - learner: nfq-memoryless
    factor: hint-to-goal
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -5.50
    ci95_low: -6.00
    ci95_high: -5.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: hint-to-goal
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 1.00
    ci95_low: 0.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-autoscale
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -0.50
    ci95_low: -2.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-autoscale
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 1.00
    ci95_low: 0.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-reinit
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 20.00
    ci95_low: 19.00
    ci95_high: 21.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-reinit
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: -1.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: narrow-starts
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -6.50
    ci95_low: -8.00
    ci95_high: -5.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: narrow-starts
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 1.50
    ci95_low: 1.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-first-choice
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 1.00
    ci95_low: -2.00
    ci95_high: 4.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-first-choice
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 6.00
    ci95_low: 6.00
    ci95_high: 6.00
    p_holm: 0.00
  - learner: nfq-memoryless
    factor: queue-wait
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: -2.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-wait
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 5.50
    ci95_low: 5.00
    ci95_high: 6.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: clamp-targets
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -35.00
    ci95_low: -82.00
    ci95_high: 12.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: clamp-targets
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: -4.00
    ci95_low: -5.00
    ci95_high: -3.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: cycle-0-02s
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -37.50
    ci95_low: -70.00
    ci95_high: -5.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: cycle-0-02s
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 13.00
    ci95_low: 4.00
    ci95_high: 22.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: episodes-1000
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -45.00
    ci95_low: -91.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: episodes-1000
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: -1.00
    ci95_low: -2.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: epsilon-0-1
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -39.00
    ci95_low: -86.00
    ci95_high: 8.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: epsilon-0-1
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: -1.00
    ci95_low: -2.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -43.50
    ci95_low: -87.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: -3.00
    ci95_low: -5.00
    ci95_high: -1.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: goal-not-terminal
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -48.00
    ci95_low: -91.00
    ci95_high: -5.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: goal-not-terminal
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: -4.00
    ci95_low: -5.00
    ci95_high: -3.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: hint-to-goal
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -10.50
    ci95_low: -89.00
    ci95_high: 68.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: hint-to-goal
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: -1.50
    ci95_low: -2.00
    ci95_high: -1.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-autoscale
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -21.50
    ci95_low: -81.00
    ci95_high: 38.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-autoscale
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: -1.50
    ci95_low: -2.00
    ci95_high: -1.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-reinit
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: 24.00
    ci95_low: 2.00
    ci95_high: 46.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-reinit
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 30.00
    ci95_low: 17.00
    ci95_high: 43.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: narrow-starts
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -46.50
    ci95_low: -91.00
    ci95_high: -2.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: narrow-starts
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: -2.50
    ci95_low: -3.00
    ci95_high: -2.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-first-choice
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -33.00
    ci95_low: -69.00
    ci95_high: 3.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-first-choice
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 3.00
    ci95_low: 2.00
    ci95_high: 4.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-wait
    delay: 1
    measure: final
    pairs: 2
    mean_difference_pct: -41.00
    ci95_low: -84.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-wait
    delay: 5
    measure: final
    pairs: 2
    mean_difference_pct: 2.50
    ci95_low: 1.00
    ci95_high: 4.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: clamp-targets
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -1.55
    ci95_low: -3.60
    ci95_high: 0.50
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: clamp-targets
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.70
    ci95_low: 0.00
    ci95_high: 1.40
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: cycle-0-02s
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 9.60
    ci95_low: 8.10
    ci95_high: 11.10
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: cycle-0-02s
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 8.40
    ci95_low: 8.00
    ci95_high: 8.80
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: episodes-1000
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: episodes-1000
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: epsilon-0-1
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -1.80
    ci95_low: -3.60
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: epsilon-0-1
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -0.20
    ci95_low: -0.40
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: failure-cost-1
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -1.95
    ci95_low: -3.10
    ci95_high: -0.80
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: failure-cost-1
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.10
    ci95_low: -0.10
    ci95_high: 0.30
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: goal-not-terminal
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -5.55
    ci95_low: -8.20
    ci95_high: -2.90
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: goal-not-terminal
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -1.80
    ci95_low: -2.20
    ci95_high: -1.40
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: hint-to-goal
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 2.35
    ci95_low: -1.60
    ci95_high: 6.30
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: hint-to-goal
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.45
    ci95_low: 0.10
    ci95_high: 0.80
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-autoscale
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.45
    ci95_low: -3.10
    ci95_high: 4.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-autoscale
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.65
    ci95_low: 0.60
    ci95_high: 0.70
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-reinit
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 16.20
    ci95_low: 14.50
    ci95_high: 17.90
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-reinit
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.25
    ci95_low: 0.00
    ci95_high: 0.50
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: narrow-starts
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 12.75
    ci95_low: 2.00
    ci95_high: 23.50
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: narrow-starts
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 12.20
    ci95_low: 9.70
    ci95_high: 14.70
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-first-choice
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -0.70
    ci95_low: -1.70
    ci95_high: 0.30
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-first-choice
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 1.90
    ci95_low: 1.50
    ci95_high: 2.30
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-wait
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -1.05
    ci95_low: -3.70
    ci95_high: 1.60
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-wait
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 2.75
    ci95_low: 2.40
    ci95_high: 3.10
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: clamp-targets
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.65
    ci95_low: 0.10
    ci95_high: 1.20
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: clamp-targets
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -0.15
    ci95_low: -1.00
    ci95_high: 0.70
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: cycle-0-02s
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 14.05
    ci95_low: 11.80
    ci95_high: 16.30
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: cycle-0-02s
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 2.40
    ci95_low: 1.90
    ci95_high: 2.90
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: episodes-1000
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.45
    ci95_low: 0.00
    ci95_high: 0.90
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: episodes-1000
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: epsilon-0-1
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -0.20
    ci95_low: -1.30
    ci95_high: 0.90
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: epsilon-0-1
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.00
    ci95_low: -0.40
    ci95_high: 0.40
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: failure-cost-1
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 1.15
    ci95_low: 1.10
    ci95_high: 1.20
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: failure-cost-1
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -0.35
    ci95_low: -1.50
    ci95_high: 0.80
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: goal-not-terminal
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -4.15
    ci95_low: -4.40
    ci95_high: -3.90
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: goal-not-terminal
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -2.45
    ci95_low: -2.90
    ci95_high: -2.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: hint-to-goal
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 1.30
    ci95_low: 1.20
    ci95_high: 1.40
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: hint-to-goal
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.30
    ci95_low: -0.60
    ci95_high: 1.20
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-autoscale
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 1.25
    ci95_low: -1.90
    ci95_high: 4.40
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-autoscale
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.30
    ci95_low: 0.10
    ci95_high: 0.50
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-reinit
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 42.70
    ci95_low: 26.20
    ci95_high: 59.20
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-reinit
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.75
    ci95_low: 0.00
    ci95_high: 1.50
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: narrow-starts
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 5.60
    ci95_low: -1.70
    ci95_high: 12.90
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: narrow-starts
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 1.45
    ci95_low: 1.30
    ci95_high: 1.60
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: queue-first-choice
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 4.10
    ci95_low: 3.90
    ci95_high: 4.30
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: queue-first-choice
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 2.60
    ci95_low: 0.80
    ci95_high: 4.40
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: queue-wait
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 5.50
    ci95_low: 4.80
    ci95_high: 6.20
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: queue-wait
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 1.25
    ci95_low: 0.80
    ci95_high: 1.70
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: clamp-targets
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.50
    ci95_low: -2.80
    ci95_high: 3.80
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: clamp-targets
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.65
    ci95_low: -0.80
    ci95_high: 2.10
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: cycle-0-02s
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 9.25
    ci95_low: 1.10
    ci95_high: 17.40
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: cycle-0-02s
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 6.15
    ci95_low: 4.20
    ci95_high: 8.10
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: episodes-1000
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 5.10
    ci95_low: 1.70
    ci95_high: 8.50
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: episodes-1000
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.15
    ci95_low: -0.30
    ci95_high: 0.60
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: epsilon-0-1
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -0.50
    ci95_low: -2.90
    ci95_high: 1.90
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: epsilon-0-1
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -0.05
    ci95_low: -1.00
    ci95_high: 0.90
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: failure-cost-1
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 4.70
    ci95_low: -4.20
    ci95_high: 13.60
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: failure-cost-1
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.55
    ci95_low: 0.10
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: goal-not-terminal
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -5.60
    ci95_low: -7.90
    ci95_high: -3.30
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: goal-not-terminal
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -2.00
    ci95_low: -2.70
    ci95_high: -1.30
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: hint-to-goal
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 1.65
    ci95_low: -1.40
    ci95_high: 4.70
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: hint-to-goal
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 1.10
    ci95_low: -0.20
    ci95_high: 2.40
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-autoscale
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -2.35
    ci95_low: -5.00
    ci95_high: 0.30
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-autoscale
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.65
    ci95_low: 0.30
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-reinit
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 48.05
    ci95_low: 44.80
    ci95_high: 51.30
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-reinit
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.60
    ci95_low: -0.30
    ci95_high: 1.50
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: narrow-starts
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 8.80
    ci95_low: 8.10
    ci95_high: 9.50
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: narrow-starts
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.60
    ci95_low: -0.20
    ci95_high: 1.40
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-first-choice
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 3.05
    ci95_low: -2.70
    ci95_high: 8.80
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-first-choice
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 4.00
    ci95_low: 2.30
    ci95_high: 5.70
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-wait
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 1.60
    ci95_low: -2.10
    ci95_high: 5.30
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-wait
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 4.55
    ci95_low: 3.40
    ci95_high: 5.70
    p_holm: 1.00
  - learner: nfq-augmented
    factor: clamp-targets
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 16.35
    ci95_low: -16.50
    ci95_high: 49.20
    p_holm: 1.00
  - learner: nfq-augmented
    factor: clamp-targets
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -0.80
    ci95_low: -1.00
    ci95_high: -0.60
    p_holm: 1.00
  - learner: nfq-augmented
    factor: cycle-0-02s
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -15.95
    ci95_low: -28.70
    ci95_high: -3.20
    p_holm: 1.00
  - learner: nfq-augmented
    factor: cycle-0-02s
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 15.15
    ci95_low: 3.00
    ci95_high: 27.30
    p_holm: 1.00
  - learner: nfq-augmented
    factor: episodes-1000
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 20.35
    ci95_low: 0.00
    ci95_high: 40.70
    p_holm: 1.00
  - learner: nfq-augmented
    factor: episodes-1000
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 1.25
    ci95_low: 0.00
    ci95_high: 2.50
    p_holm: 1.00
  - learner: nfq-augmented
    factor: epsilon-0-1
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -33.15
    ci95_low: -60.60
    ci95_high: -5.70
    p_holm: 1.00
  - learner: nfq-augmented
    factor: epsilon-0-1
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.80
    ci95_low: 0.10
    ci95_high: 1.50
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -36.90
    ci95_low: -81.80
    ci95_high: 8.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -1.15
    ci95_low: -1.60
    ci95_high: -0.70
    p_holm: 1.00
  - learner: nfq-augmented
    factor: goal-not-terminal
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -55.60
    ci95_low: -96.30
    ci95_high: -14.90
    p_holm: 1.00
  - learner: nfq-augmented
    factor: goal-not-terminal
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -2.50
    ci95_low: -2.60
    ci95_high: -2.40
    p_holm: 1.00
  - learner: nfq-augmented
    factor: hint-to-goal
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -11.55
    ci95_low: -72.40
    ci95_high: 49.30
    p_holm: 1.00
  - learner: nfq-augmented
    factor: hint-to-goal
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 0.15
    ci95_low: -0.60
    ci95_high: 0.90
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-autoscale
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 9.20
    ci95_low: -48.90
    ci95_high: 67.30
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-autoscale
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 1.10
    ci95_low: 0.60
    ci95_high: 1.60
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-reinit
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 41.55
    ci95_low: 1.60
    ci95_high: 81.50
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-reinit
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 39.25
    ci95_low: 38.40
    ci95_high: 40.10
    p_holm: 1.00
  - learner: nfq-augmented
    factor: narrow-starts
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -29.60
    ci95_low: -59.50
    ci95_high: 0.30
    p_holm: 1.00
  - learner: nfq-augmented
    factor: narrow-starts
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 9.65
    ci95_low: 3.50
    ci95_high: 15.80
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-first-choice
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 2.55
    ci95_low: -0.50
    ci95_high: 5.60
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-first-choice
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 4.95
    ci95_low: 4.60
    ci95_high: 5.30
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-wait
    delay: 1
    measure: held_out_best
    pairs: 2
    mean_difference_pct: -36.75
    ci95_low: -67.50
    ci95_high: -6.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-wait
    delay: 5
    measure: held_out_best
    pairs: 2
    mean_difference_pct: 4.95
    ci95_low: 1.30
    ci95_high: 8.60
    p_holm: 1.00
