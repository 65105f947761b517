# sensitivity (full profile): the numbers its figure shows; floats to 2 decimals
target: sensitivity
profile: full
sensitivity:
  - learner: esfq-washout-1
    factor: cycle-0-02s
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: -1.20
    ci95_low: -28.65
    ci95_high: 12.85
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: cycle-0-02s
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 11.50
    ci95_low: 5.69
    ci95_high: 18.37
    p_holm: 0.06
  - learner: esfq-washout-1
    factor: cycle-0-02s
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 6.20
    ci95_low: 3.59
    ci95_high: 9.70
    p_holm: 0.01
  - learner: esfq-washout-1
    factor: cycle-0-02s
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 6.50
    ci95_low: 4.73
    ci95_high: 8.43
    p_holm: 0.01
  - learner: esfq-washout-1
    factor: cycle-0-02s
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 8.20
    ci95_low: 6.55
    ci95_high: 10.12
    p_holm: 0.01
  - learner: esfq-washout-1
    factor: episodes-1000
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 5.40
    ci95_low: 0.00
    ci95_high: 43.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: episodes-1000
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 0.10
    ci95_low: 0.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: episodes-1000
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: episodes-1000
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 0.10
    ci95_low: 0.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: episodes-1000
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: epsilon-0-1
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 0.30
    ci95_low: -7.58
    ci95_high: 7.60
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: epsilon-0-1
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: -0.50
    ci95_low: -1.77
    ci95_high: 1.56
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: epsilon-0-1
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 0.80
    ci95_low: -0.66
    ci95_high: 2.14
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: epsilon-0-1
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 0.60
    ci95_low: -0.68
    ci95_high: 1.42
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: epsilon-0-1
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 0.20
    ci95_low: -0.27
    ci95_high: 0.80
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: failure-cost-1
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: -6.00
    ci95_low: -52.74
    ci95_high: 4.57
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: failure-cost-1
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: -0.10
    ci95_low: -1.52
    ci95_high: 0.73
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: failure-cost-1
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 1.70
    ci95_low: 0.34
    ci95_high: 3.79
    p_holm: 0.51
  - learner: esfq-washout-1
    factor: failure-cost-1
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 0.20
    ci95_low: -0.36
    ci95_high: 1.07
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: failure-cost-1
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: -0.20
    ci95_low: -0.70
    ci95_high: 0.41
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: goal-not-terminal
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: -18.40
    ci95_low: -70.00
    ci95_high: -8.41
    p_holm: 0.03
  - learner: esfq-washout-1
    factor: goal-not-terminal
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: -7.70
    ci95_low: -9.46
    ci95_high: -6.21
    p_holm: 0.01
  - learner: esfq-washout-1
    factor: goal-not-terminal
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: -5.60
    ci95_low: -8.23
    ci95_high: -4.42
    p_holm: 0.01
  - learner: esfq-washout-1
    factor: goal-not-terminal
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: -3.80
    ci95_low: -4.41
    ci95_high: -3.30
    p_holm: 0.01
  - learner: esfq-washout-1
    factor: goal-not-terminal
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: -0.40
    ci95_low: -0.89
    ci95_high: -0.08
    p_holm: 0.63
  - learner: esfq-washout-1
    factor: hint-to-goal
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: -0.60
    ci95_low: -41.17
    ci95_high: 12.12
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: hint-to-goal
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 3.30
    ci95_low: 1.10
    ci95_high: 5.57
    p_holm: 0.28
  - learner: esfq-washout-1
    factor: hint-to-goal
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 1.20
    ci95_low: -0.11
    ci95_high: 2.85
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: hint-to-goal
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 0.20
    ci95_low: -0.79
    ci95_high: 1.48
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: hint-to-goal
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 0.40
    ci95_low: -0.37
    ci95_high: 1.05
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-autoscale
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 22.90
    ci95_low: 0.43
    ci95_high: 42.61
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-autoscale
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 3.80
    ci95_low: 1.91
    ci95_high: 5.58
    p_holm: 0.06
  - learner: esfq-washout-1
    factor: mlp-autoscale
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 2.40
    ci95_low: 0.73
    ci95_high: 3.73
    p_holm: 0.46
  - learner: esfq-washout-1
    factor: mlp-autoscale
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 2.40
    ci95_low: 1.69
    ci95_high: 3.05
    p_holm: 0.03
  - learner: esfq-washout-1
    factor: mlp-autoscale
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 1.00
    ci95_low: 0.53
    ci95_high: 1.52
    p_holm: 0.01
  - learner: esfq-washout-1
    factor: mlp-reinit
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 67.60
    ci95_low: 33.18
    ci95_high: 83.84
    p_holm: 0.20
  - learner: esfq-washout-1
    factor: mlp-reinit
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 14.00
    ci95_low: 10.25
    ci95_high: 18.35
    p_holm: 0.01
  - learner: esfq-washout-1
    factor: mlp-reinit
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 4.20
    ci95_low: 2.67
    ci95_high: 5.72
    p_holm: 0.04
  - learner: esfq-washout-1
    factor: mlp-reinit
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 2.10
    ci95_low: 1.03
    ci95_high: 2.76
    p_holm: 0.31
  - learner: esfq-washout-1
    factor: mlp-reinit
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 0.60
    ci95_low: 0.18
    ci95_high: 1.26
    p_holm: 0.51
  - learner: esfq-washout-1
    factor: narrow-starts
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 13.20
    ci95_low: -8.08
    ci95_high: 69.23
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: narrow-starts
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 14.30
    ci95_low: 8.55
    ci95_high: 20.81
    p_holm: 0.04
  - learner: esfq-washout-1
    factor: narrow-starts
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 8.80
    ci95_low: 5.18
    ci95_high: 11.17
    p_holm: 0.02
  - learner: esfq-washout-1
    factor: narrow-starts
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 8.90
    ci95_low: 2.87
    ci95_high: 12.49
    p_holm: 0.20
  - learner: esfq-washout-1
    factor: narrow-starts
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 8.10
    ci95_low: 6.45
    ci95_high: 9.35
    p_holm: 0.01
  - learner: esfq-washout-1
    factor: queue-first-choice
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-first-choice
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 2.80
    ci95_low: 0.59
    ci95_high: 5.47
    p_holm: 0.56
  - learner: esfq-washout-1
    factor: queue-first-choice
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 2.60
    ci95_low: -1.05
    ci95_high: 4.21
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-first-choice
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 3.20
    ci95_low: 2.59
    ci95_high: 3.70
    p_holm: 0.02
  - learner: esfq-washout-1
    factor: queue-first-choice
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 6.60
    ci95_low: 6.11
    ci95_high: 6.92
    p_holm: 0.33
  - learner: esfq-washout-1
    factor: queue-wait
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-wait
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 2.30
    ci95_low: 0.27
    ci95_high: 4.76
    p_holm: 0.79
  - learner: esfq-washout-1
    factor: queue-wait
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 3.80
    ci95_low: 1.77
    ci95_high: 5.80
    p_holm: 0.06
  - learner: esfq-washout-1
    factor: queue-wait
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 4.80
    ci95_low: 3.53
    ci95_high: 5.47
    p_holm: 0.05
  - learner: esfq-washout-1
    factor: queue-wait
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 8.60
    ci95_low: 6.93
    ci95_high: 10.22
    p_holm: 0.01
  - learner: nfq-delay-line
    factor: cycle-0-02s
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 18.90
    ci95_low: -3.73
    ci95_high: 41.39
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: cycle-0-02s
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 8.80
    ci95_low: 2.99
    ci95_high: 17.99
    p_holm: 0.21
  - learner: nfq-delay-line
    factor: cycle-0-02s
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 5.90
    ci95_low: 1.68
    ci95_high: 11.69
    p_holm: 0.51
  - learner: nfq-delay-line
    factor: cycle-0-02s
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 4.40
    ci95_low: 2.75
    ci95_high: 5.69
    p_holm: 0.01
  - learner: nfq-delay-line
    factor: cycle-0-02s
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 7.10
    ci95_low: 6.39
    ci95_high: 8.56
    p_holm: 0.01
  - learner: nfq-delay-line
    factor: episodes-1000
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 49.50
    ci95_low: 28.58
    ci95_high: 61.70
    p_holm: 0.01
  - learner: nfq-delay-line
    factor: episodes-1000
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 1.10
    ci95_low: 0.36
    ci95_high: 2.30
    p_holm: 0.27
  - learner: nfq-delay-line
    factor: episodes-1000
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 0.50
    ci95_low: 0.12
    ci95_high: 0.88
    p_holm: 0.63
  - learner: nfq-delay-line
    factor: episodes-1000
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 0.70
    ci95_low: 0.11
    ci95_high: 2.71
    p_holm: 0.79
  - learner: nfq-delay-line
    factor: episodes-1000
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 0.30
    ci95_low: 0.02
    ci95_high: 1.00
    p_holm: 0.77
  - learner: nfq-delay-line
    factor: epsilon-0-1
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: -6.40
    ci95_low: -22.22
    ci95_high: 8.34
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: epsilon-0-1
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 0.40
    ci95_low: -2.17
    ci95_high: 2.85
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: epsilon-0-1
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: -0.40
    ci95_low: -1.21
    ci95_high: 3.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: epsilon-0-1
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 0.30
    ci95_low: -0.38
    ci95_high: 0.82
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: epsilon-0-1
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: -0.52
    ci95_high: 0.41
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: failure-cost-1
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 5.40
    ci95_low: -29.39
    ci95_high: 39.45
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: failure-cost-1
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: -1.30
    ci95_low: -3.41
    ci95_high: 0.75
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: failure-cost-1
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: -0.40
    ci95_low: -2.18
    ci95_high: 1.18
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: failure-cost-1
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 0.20
    ci95_low: -0.80
    ci95_high: 2.04
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: failure-cost-1
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: -0.67
    ci95_high: 0.67
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: goal-not-terminal
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: -31.60
    ci95_low: -52.92
    ci95_high: -11.80
    p_holm: 0.13
  - learner: nfq-delay-line
    factor: goal-not-terminal
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: -10.40
    ci95_low: -12.82
    ci95_high: -8.91
    p_holm: 0.01
  - learner: nfq-delay-line
    factor: goal-not-terminal
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: -7.80
    ci95_low: -8.68
    ci95_high: -7.08
    p_holm: 0.01
  - learner: nfq-delay-line
    factor: goal-not-terminal
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: -5.90
    ci95_low: -6.86
    ci95_high: -5.31
    p_holm: 0.02
  - learner: nfq-delay-line
    factor: goal-not-terminal
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: -1.60
    ci95_low: -1.92
    ci95_high: -1.11
    p_holm: 0.56
  - learner: nfq-delay-line
    factor: hint-to-goal
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 21.50
    ci95_low: -25.84
    ci95_high: 51.99
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: hint-to-goal
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: -0.60
    ci95_low: -3.32
    ci95_high: 1.76
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: hint-to-goal
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: -0.10
    ci95_low: -1.42
    ci95_high: 1.30
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: hint-to-goal
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 0.20
    ci95_low: -0.36
    ci95_high: 1.07
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: hint-to-goal
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: -0.10
    ci95_low: -0.63
    ci95_high: 0.46
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-autoscale
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 17.00
    ci95_low: -5.33
    ci95_high: 36.27
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-autoscale
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 1.30
    ci95_low: -1.29
    ci95_high: 3.44
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-autoscale
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: -0.30
    ci95_low: -0.98
    ci95_high: 1.11
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-autoscale
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 0.30
    ci95_low: -1.10
    ci95_high: 1.33
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-autoscale
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 0.10
    ci95_low: -0.23
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-reinit
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 57.40
    ci95_low: 36.57
    ci95_high: 69.16
    p_holm: 0.08
  - learner: nfq-delay-line
    factor: mlp-reinit
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 41.40
    ci95_low: 35.29
    ci95_high: 52.12
    p_holm: 0.01
  - learner: nfq-delay-line
    factor: mlp-reinit
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 0.60
    ci95_low: -0.66
    ci95_high: 1.76
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-reinit
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 0.60
    ci95_low: -1.20
    ci95_high: 1.32
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-reinit
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: -0.50
    ci95_low: -0.88
    ci95_high: 0.39
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: narrow-starts
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 12.60
    ci95_low: -26.74
    ci95_high: 31.18
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: narrow-starts
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 2.90
    ci95_low: -0.59
    ci95_high: 6.62
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: narrow-starts
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: -1.00
    ci95_low: -1.85
    ci95_high: 0.69
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: narrow-starts
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 0.10
    ci95_low: -1.50
    ci95_high: 0.87
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: narrow-starts
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 3.20
    ci95_low: 2.19
    ci95_high: 4.74
    p_holm: 0.01
  - learner: nfq-delay-line
    factor: queue-first-choice
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: queue-first-choice
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 2.00
    ci95_low: -1.03
    ci95_high: 4.48
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: queue-first-choice
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 1.00
    ci95_low: 0.37
    ci95_high: 1.39
    p_holm: 0.06
  - learner: nfq-delay-line
    factor: queue-first-choice
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 1.40
    ci95_low: 0.07
    ci95_high: 1.88
    p_holm: 0.56
  - learner: nfq-delay-line
    factor: queue-first-choice
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 5.40
    ci95_low: 5.08
    ci95_high: 5.89
    p_holm: 0.04
  - learner: nfq-delay-line
    factor: queue-wait
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: queue-wait
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 1.70
    ci95_low: -1.42
    ci95_high: 3.26
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: queue-wait
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 0.80
    ci95_low: -0.22
    ci95_high: 1.60
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: queue-wait
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 1.30
    ci95_low: 0.24
    ci95_high: 1.99
    p_holm: 0.58
  - learner: nfq-delay-line
    factor: queue-wait
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 5.40
    ci95_low: 5.08
    ci95_high: 5.89
    p_holm: 0.05
  - learner: nfq-memoryless
    factor: cycle-0-02s
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: -7.10
    ci95_low: -40.86
    ci95_high: 27.17
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: cycle-0-02s
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 9.20
    ci95_low: 4.62
    ci95_high: 12.90
    p_holm: 0.06
  - learner: nfq-memoryless
    factor: cycle-0-02s
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 6.60
    ci95_low: 5.23
    ci95_high: 10.22
    p_holm: 0.01
  - learner: nfq-memoryless
    factor: cycle-0-02s
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 5.60
    ci95_low: 4.61
    ci95_high: 7.30
    p_holm: 0.01
  - learner: nfq-memoryless
    factor: cycle-0-02s
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 8.10
    ci95_low: 7.05
    ci95_high: 9.22
    p_holm: 0.01
  - learner: nfq-memoryless
    factor: episodes-1000
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 31.20
    ci95_low: 11.86
    ci95_high: 49.07
    p_holm: 0.24
  - learner: nfq-memoryless
    factor: episodes-1000
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 7.50
    ci95_low: 1.24
    ci95_high: 45.00
    p_holm: 0.79
  - learner: nfq-memoryless
    factor: episodes-1000
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 1.30
    ci95_low: 0.43
    ci95_high: 3.72
    p_holm: 0.24
  - learner: nfq-memoryless
    factor: episodes-1000
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 1.10
    ci95_low: 0.36
    ci95_high: 2.30
    p_holm: 0.27
  - learner: nfq-memoryless
    factor: episodes-1000
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 0.50
    ci95_low: 0.12
    ci95_high: 0.88
    p_holm: 0.65
  - learner: nfq-memoryless
    factor: epsilon-0-1
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 0.30
    ci95_low: -21.07
    ci95_high: 24.48
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: epsilon-0-1
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: -1.80
    ci95_low: -5.20
    ci95_high: 0.96
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: epsilon-0-1
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 0.40
    ci95_low: -0.42
    ci95_high: 1.68
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: epsilon-0-1
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 0.50
    ci95_low: -0.37
    ci95_high: 1.64
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: epsilon-0-1
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: -0.10
    ci95_low: -0.63
    ci95_high: 0.46
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: failure-cost-1
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 13.00
    ci95_low: -23.09
    ci95_high: 37.39
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: failure-cost-1
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: -0.60
    ci95_low: -3.42
    ci95_high: 5.98
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: failure-cost-1
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 0.90
    ci95_low: -0.22
    ci95_high: 2.95
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: failure-cost-1
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: -0.10
    ci95_low: -1.09
    ci95_high: 1.07
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: failure-cost-1
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 0.10
    ci95_low: -0.56
    ci95_high: 0.73
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: goal-not-terminal
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: -37.00
    ci95_low: -56.40
    ci95_high: -17.23
    p_holm: 0.13
  - learner: nfq-memoryless
    factor: goal-not-terminal
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: -12.60
    ci95_low: -16.14
    ci95_high: -10.55
    p_holm: 0.01
  - learner: nfq-memoryless
    factor: goal-not-terminal
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: -7.30
    ci95_low: -8.05
    ci95_high: -6.65
    p_holm: 0.01
  - learner: nfq-memoryless
    factor: goal-not-terminal
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: -5.40
    ci95_low: -5.88
    ci95_high: -4.07
    p_holm: 0.41
  - learner: nfq-memoryless
    factor: goal-not-terminal
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: -1.30
    ci95_low: -2.00
    ci95_high: -1.02
    p_holm: 0.01
  - learner: nfq-memoryless
    factor: hint-to-goal
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 16.40
    ci95_low: -23.07
    ci95_high: 45.11
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: hint-to-goal
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: -1.30
    ci95_low: -5.63
    ci95_high: 0.73
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: hint-to-goal
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: -0.10
    ci95_low: -1.19
    ci95_high: 0.63
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: hint-to-goal
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 0.10
    ci95_low: -0.89
    ci95_high: 1.13
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: hint-to-goal
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: -0.47
    ci95_high: 0.52
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-autoscale
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 15.50
    ci95_low: -3.60
    ci95_high: 45.65
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-autoscale
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: -1.90
    ci95_low: -7.20
    ci95_high: 0.24
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-autoscale
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 0.30
    ci95_low: -1.06
    ci95_high: 1.41
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-autoscale
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 0.70
    ci95_low: -0.03
    ci95_high: 1.66
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-autoscale
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: -0.58
    ci95_high: 0.58
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-reinit
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 44.00
    ci95_low: 22.72
    ci95_high: 64.69
    p_holm: 0.17
  - learner: nfq-memoryless
    factor: mlp-reinit
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 42.70
    ci95_low: 30.41
    ci95_high: 52.66
    p_holm: 0.01
  - learner: nfq-memoryless
    factor: mlp-reinit
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 1.10
    ci95_low: -0.13
    ci95_high: 2.04
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-reinit
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 0.50
    ci95_low: -0.28
    ci95_high: 1.73
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-reinit
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: -0.30
    ci95_low: -1.00
    ci95_high: -0.02
    p_holm: 0.68
  - learner: nfq-memoryless
    factor: narrow-starts
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 20.10
    ci95_low: -5.77
    ci95_high: 40.27
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: narrow-starts
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 5.80
    ci95_low: 2.96
    ci95_high: 9.03
    p_holm: 0.09
  - learner: nfq-memoryless
    factor: narrow-starts
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: -0.30
    ci95_low: -1.97
    ci95_high: 1.73
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: narrow-starts
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 1.30
    ci95_low: 0.17
    ci95_high: 2.83
    p_holm: 0.79
  - learner: nfq-memoryless
    factor: narrow-starts
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 4.30
    ci95_low: 3.44
    ci95_high: 5.41
    p_holm: 0.02
  - learner: nfq-memoryless
    factor: queue-first-choice
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-first-choice
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 0.70
    ci95_low: -2.78
    ci95_high: 4.14
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-first-choice
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 1.80
    ci95_low: 0.65
    ci95_high: 2.85
    p_holm: 0.26
  - learner: nfq-memoryless
    factor: queue-first-choice
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 1.90
    ci95_low: 1.20
    ci95_high: 2.78
    p_holm: 0.09
  - learner: nfq-memoryless
    factor: queue-first-choice
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 5.70
    ci95_low: 5.00
    ci95_high: 5.98
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-wait
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-wait
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 0.50
    ci95_low: -1.96
    ci95_high: 3.07
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-wait
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 1.60
    ci95_low: 0.92
    ci95_high: 3.26
    p_holm: 0.01
  - learner: nfq-memoryless
    factor: queue-wait
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 1.70
    ci95_low: 1.11
    ci95_high: 2.96
    p_holm: 0.02
  - learner: nfq-memoryless
    factor: queue-wait
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 5.60
    ci95_low: 5.11
    ci95_high: 5.92
    p_holm: 0.52
  - learner: nfq-augmented
    factor: cycle-0-02s
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: -2.80
    ci95_low: -40.61
    ci95_high: 30.94
    p_holm: 1.00
  - learner: nfq-augmented
    factor: cycle-0-02s
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 11.60
    ci95_low: -15.19
    ci95_high: 42.58
    p_holm: 1.00
  - learner: nfq-augmented
    factor: cycle-0-02s
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 8.40
    ci95_low: 1.57
    ci95_high: 33.41
    p_holm: 0.58
  - learner: nfq-augmented
    factor: cycle-0-02s
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 7.40
    ci95_low: 2.29
    ci95_high: 29.63
    p_holm: 0.20
  - learner: nfq-augmented
    factor: cycle-0-02s
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 6.10
    ci95_low: 4.45
    ci95_high: 8.04
    p_holm: 0.01
  - learner: nfq-augmented
    factor: episodes-1000
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 44.70
    ci95_low: 21.38
    ci95_high: 62.82
    p_holm: 0.42
  - learner: nfq-augmented
    factor: episodes-1000
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 42.60
    ci95_low: 19.26
    ci95_high: 61.75
    p_holm: 0.18
  - learner: nfq-augmented
    factor: episodes-1000
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 27.80
    ci95_low: 7.59
    ci95_high: 48.65
    p_holm: 0.73
  - learner: nfq-augmented
    factor: episodes-1000
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 1.30
    ci95_low: 0.40
    ci95_high: 3.52
    p_holm: 0.20
  - learner: nfq-augmented
    factor: episodes-1000
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 1.40
    ci95_low: 0.18
    ci95_high: 7.59
    p_holm: 0.88
  - learner: nfq-augmented
    factor: epsilon-0-1
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 17.50
    ci95_low: -11.64
    ci95_high: 39.64
    p_holm: 1.00
  - learner: nfq-augmented
    factor: epsilon-0-1
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: -0.50
    ci95_low: -23.40
    ci95_high: 23.85
    p_holm: 1.00
  - learner: nfq-augmented
    factor: epsilon-0-1
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 8.00
    ci95_low: -4.43
    ci95_high: 52.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: epsilon-0-1
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 0.10
    ci95_low: -1.06
    ci95_high: 1.26
    p_holm: 1.00
  - learner: nfq-augmented
    factor: epsilon-0-1
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: -0.29
    ci95_high: 0.29
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 21.30
    ci95_low: -7.11
    ci95_high: 50.08
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: -5.60
    ci95_low: -44.30
    ci95_high: 9.81
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: -2.10
    ci95_low: -12.00
    ci95_high: 0.50
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 1.30
    ci95_low: -0.74
    ci95_high: 3.27
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 0.10
    ci95_low: -0.56
    ci95_high: 0.73
    p_holm: 1.00
  - learner: nfq-augmented
    factor: goal-not-terminal
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: -39.20
    ci95_low: -73.49
    ci95_high: -25.97
    p_holm: 0.01
  - learner: nfq-augmented
    factor: goal-not-terminal
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: -30.40
    ci95_low: -73.47
    ci95_high: -15.14
    p_holm: 0.03
  - learner: nfq-augmented
    factor: goal-not-terminal
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: -11.70
    ci95_low: -19.50
    ci95_high: -8.62
    p_holm: 0.01
  - learner: nfq-augmented
    factor: goal-not-terminal
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: -6.60
    ci95_low: -7.46
    ci95_high: -5.71
    p_holm: 0.01
  - learner: nfq-augmented
    factor: goal-not-terminal
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: -1.40
    ci95_low: -1.89
    ci95_high: -1.08
    p_holm: 0.02
  - learner: nfq-augmented
    factor: hint-to-goal
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 19.40
    ci95_low: -26.50
    ci95_high: 46.99
    p_holm: 1.00
  - learner: nfq-augmented
    factor: hint-to-goal
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 14.20
    ci95_low: -22.09
    ci95_high: 40.32
    p_holm: 1.00
  - learner: nfq-augmented
    factor: hint-to-goal
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: -3.00
    ci95_low: -8.28
    ci95_high: -0.18
    p_holm: 1.00
  - learner: nfq-augmented
    factor: hint-to-goal
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 1.30
    ci95_low: -0.47
    ci95_high: 2.62
    p_holm: 1.00
  - learner: nfq-augmented
    factor: hint-to-goal
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 0.50
    ci95_low: -0.10
    ci95_high: 1.53
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-autoscale
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 41.90
    ci95_low: 25.43
    ci95_high: 59.85
    p_holm: 0.04
  - learner: nfq-augmented
    factor: mlp-autoscale
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 9.60
    ci95_low: -21.79
    ci95_high: 34.84
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-autoscale
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 15.20
    ci95_low: -0.31
    ci95_high: 36.97
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-autoscale
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 1.30
    ci95_low: -0.61
    ci95_high: 3.37
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-autoscale
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 0.20
    ci95_low: -0.36
    ci95_high: 1.07
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-reinit
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 58.10
    ci95_low: 22.89
    ci95_high: 71.56
    p_holm: 0.12
  - learner: nfq-augmented
    factor: mlp-reinit
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 66.20
    ci95_low: 6.91
    ci95_high: 80.29
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-reinit
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 58.30
    ci95_low: 51.71
    ci95_high: 61.56
    p_holm: 0.01
  - learner: nfq-augmented
    factor: mlp-reinit
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 41.40
    ci95_low: 39.98
    ci95_high: 42.54
    p_holm: 0.01
  - learner: nfq-augmented
    factor: mlp-reinit
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 3.30
    ci95_low: 1.91
    ci95_high: 5.24
    p_holm: 0.03
  - learner: nfq-augmented
    factor: narrow-starts
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 34.10
    ci95_low: -30.29
    ci95_high: 56.93
    p_holm: 1.00
  - learner: nfq-augmented
    factor: narrow-starts
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 13.60
    ci95_low: -17.84
    ci95_high: 32.70
    p_holm: 1.00
  - learner: nfq-augmented
    factor: narrow-starts
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 16.80
    ci95_low: 10.09
    ci95_high: 34.30
    p_holm: 0.01
  - learner: nfq-augmented
    factor: narrow-starts
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 11.50
    ci95_low: 7.06
    ci95_high: 17.00
    p_holm: 0.03
  - learner: nfq-augmented
    factor: narrow-starts
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 10.90
    ci95_low: 8.76
    ci95_high: 13.44
    p_holm: 0.01
  - learner: nfq-augmented
    factor: queue-first-choice
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-first-choice
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: 1.30
    ci95_low: -11.17
    ci95_high: 22.15
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-first-choice
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 1.00
    ci95_low: -1.70
    ci95_high: 6.52
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-first-choice
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 1.10
    ci95_low: 0.06
    ci95_high: 2.05
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-first-choice
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 5.60
    ci95_low: 5.11
    ci95_high: 5.92
    p_holm: 0.43
  - learner: nfq-augmented
    factor: queue-wait
    delay: 0
    measure: best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-wait
    delay: 1
    measure: best
    pairs: 10
    mean_difference_pct: -0.90
    ci95_low: -26.08
    ci95_high: 13.20
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-wait
    delay: 3
    measure: best
    pairs: 10
    mean_difference_pct: 3.90
    ci95_low: -2.32
    ci95_high: 17.80
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-wait
    delay: 5
    measure: best
    pairs: 10
    mean_difference_pct: 5.40
    ci95_low: 4.02
    ci95_high: 10.84
    p_holm: 0.01
  - learner: nfq-augmented
    factor: queue-wait
    delay: 10
    measure: best
    pairs: 10
    mean_difference_pct: 8.40
    ci95_low: 7.29
    ci95_high: 9.62
    p_holm: 0.01
  - learner: esfq-washout-1
    factor: cycle-0-02s
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 0.30
    ci95_low: -3.46
    ci95_high: 3.21
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: cycle-0-02s
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 1.00
    ci95_low: -2.59
    ci95_high: 3.48
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: cycle-0-02s
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 3.10
    ci95_low: 0.76
    ci95_high: 9.82
    p_holm: 0.49
  - learner: esfq-washout-1
    factor: cycle-0-02s
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 2.50
    ci95_low: 0.52
    ci95_high: 4.21
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: cycle-0-02s
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 4.90
    ci95_low: 3.00
    ci95_high: 5.53
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: episodes-1000
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 0.20
    ci95_low: -2.44
    ci95_high: 2.38
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: episodes-1000
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -0.10
    ci95_low: -5.00
    ci95_high: 1.14
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: episodes-1000
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 0.20
    ci95_low: 0.00
    ci95_high: 2.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: episodes-1000
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: -0.30
    ci95_low: -3.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: episodes-1000
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: epsilon-0-1
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 0.80
    ci95_low: -0.62
    ci95_high: 4.58
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: epsilon-0-1
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 0.30
    ci95_low: -0.32
    ci95_high: 4.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: epsilon-0-1
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: -0.90
    ci95_low: -4.00
    ci95_high: -0.16
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: epsilon-0-1
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: -0.50
    ci95_low: -2.03
    ci95_high: 0.49
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: epsilon-0-1
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: failure-cost-1
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 0.90
    ci95_low: -0.29
    ci95_high: 6.81
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: failure-cost-1
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -0.70
    ci95_low: -2.28
    ci95_high: 0.95
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: failure-cost-1
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: -0.10
    ci95_low: -4.00
    ci95_high: 0.85
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: failure-cost-1
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: -0.10
    ci95_low: -3.00
    ci95_high: 0.56
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: failure-cost-1
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: goal-not-terminal
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: -6.00
    ci95_low: -7.08
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: goal-not-terminal
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -4.60
    ci95_low: -5.00
    ci95_high: -1.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: goal-not-terminal
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: -3.50
    ci95_low: -4.00
    ci95_high: -1.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: goal-not-terminal
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: -2.80
    ci95_low: -3.00
    ci95_high: -1.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: goal-not-terminal
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: hint-to-goal
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: -0.30
    ci95_low: -3.58
    ci95_high: 2.32
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: hint-to-goal
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -0.80
    ci95_low: -3.24
    ci95_high: 0.77
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: hint-to-goal
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: -0.40
    ci95_low: -2.12
    ci95_high: 1.04
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: hint-to-goal
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: -0.10
    ci95_low: -3.00
    ci95_high: 0.56
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: hint-to-goal
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-autoscale
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 12.10
    ci95_low: 4.14
    ci95_high: 26.33
    p_holm: 0.29
  - learner: esfq-washout-1
    factor: mlp-autoscale
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -0.10
    ci95_low: -1.89
    ci95_high: 1.91
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-autoscale
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: -0.80
    ci95_low: -1.86
    ci95_high: 1.08
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-autoscale
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 0.10
    ci95_low: -0.85
    ci95_high: 2.37
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-autoscale
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-reinit
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 21.20
    ci95_low: 6.19
    ci95_high: 45.16
    p_holm: 0.36
  - learner: esfq-washout-1
    factor: mlp-reinit
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 4.90
    ci95_low: 1.25
    ci95_high: 10.41
    p_holm: 0.85
  - learner: esfq-washout-1
    factor: mlp-reinit
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 0.70
    ci95_low: -1.41
    ci95_high: 4.04
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-reinit
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: -1.60
    ci95_low: -2.40
    ci95_high: -0.55
    p_holm: 0.87
  - learner: esfq-washout-1
    factor: mlp-reinit
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 0.10
    ci95_low: 0.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: narrow-starts
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: -6.00
    ci95_low: -7.08
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: narrow-starts
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -3.60
    ci95_low: -4.80
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: narrow-starts
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: -1.40
    ci95_low: -3.22
    ci95_high: 2.63
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: narrow-starts
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: -2.30
    ci95_low: -2.98
    ci95_high: 1.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: narrow-starts
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 0.20
    ci95_low: 0.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-first-choice
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-first-choice
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 1.20
    ci95_low: -4.00
    ci95_high: 2.75
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-first-choice
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 2.60
    ci95_low: -0.17
    ci95_high: 3.94
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-first-choice
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 3.40
    ci95_low: -3.00
    ci95_high: 4.54
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-first-choice
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 4.10
    ci95_low: 1.07
    ci95_high: 6.29
    p_holm: 0.53
  - learner: esfq-washout-1
    factor: queue-wait
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-wait
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 1.40
    ci95_low: -5.00
    ci95_high: 2.92
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-wait
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 2.20
    ci95_low: -0.73
    ci95_high: 3.72
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-wait
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 3.00
    ci95_low: -2.00
    ci95_high: 4.42
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-wait
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 6.40
    ci95_low: 1.00
    ci95_high: 7.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: cycle-0-02s
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: -0.60
    ci95_low: -15.08
    ci95_high: 11.69
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: cycle-0-02s
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 2.10
    ci95_low: -2.00
    ci95_high: 8.08
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: cycle-0-02s
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 4.10
    ci95_low: 0.68
    ci95_high: 12.32
    p_holm: 0.80
  - learner: nfq-delay-line
    factor: cycle-0-02s
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 3.00
    ci95_low: 1.27
    ci95_high: 5.21
    p_holm: 0.19
  - learner: nfq-delay-line
    factor: cycle-0-02s
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 2.40
    ci95_low: 1.30
    ci95_high: 3.20
    p_holm: 0.12
  - learner: nfq-delay-line
    factor: episodes-1000
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 26.10
    ci95_low: -4.07
    ci95_high: 58.21
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: episodes-1000
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -0.70
    ci95_low: -4.17
    ci95_high: 2.42
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: episodes-1000
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: -0.20
    ci95_low: -2.19
    ci95_high: 2.20
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: episodes-1000
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: -0.10
    ci95_low: -1.82
    ci95_high: 1.09
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: episodes-1000
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 0.20
    ci95_low: 0.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: epsilon-0-1
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: -5.10
    ci95_low: -38.00
    ci95_high: 4.28
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: epsilon-0-1
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -1.00
    ci95_low: -3.73
    ci95_high: 2.49
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: epsilon-0-1
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: -0.50
    ci95_low: -2.50
    ci95_high: 0.92
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: epsilon-0-1
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 0.40
    ci95_low: -0.93
    ci95_high: 2.19
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: epsilon-0-1
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 0.10
    ci95_low: 0.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: failure-cost-1
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 6.00
    ci95_low: -9.62
    ci95_high: 30.48
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: failure-cost-1
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 0.60
    ci95_low: -1.91
    ci95_high: 2.98
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: failure-cost-1
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 0.40
    ci95_low: -1.01
    ci95_high: 1.76
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: failure-cost-1
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 0.40
    ci95_low: -0.90
    ci95_high: 2.19
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: failure-cost-1
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 0.30
    ci95_low: 0.02
    ci95_high: 1.00
    p_holm: 0.86
  - learner: nfq-delay-line
    factor: goal-not-terminal
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: -11.10
    ci95_low: -25.85
    ci95_high: 7.30
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: goal-not-terminal
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -4.80
    ci95_low: -7.34
    ci95_high: -2.73
    p_holm: 0.03
  - learner: nfq-delay-line
    factor: goal-not-terminal
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: -3.10
    ci95_low: -4.29
    ci95_high: -1.75
    p_holm: 0.20
  - learner: nfq-delay-line
    factor: goal-not-terminal
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: -1.80
    ci95_low: -3.32
    ci95_high: -0.96
    p_holm: 0.09
  - learner: nfq-delay-line
    factor: goal-not-terminal
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: hint-to-goal
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 2.00
    ci95_low: -17.07
    ci95_high: 13.32
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: hint-to-goal
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -0.30
    ci95_low: -2.34
    ci95_high: 2.26
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: hint-to-goal
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 0.80
    ci95_low: -0.55
    ci95_high: 2.52
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: hint-to-goal
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 0.80
    ci95_low: -0.49
    ci95_high: 2.25
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: hint-to-goal
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 0.10
    ci95_low: 0.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-autoscale
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 4.90
    ci95_low: -15.19
    ci95_high: 24.91
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-autoscale
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 0.60
    ci95_low: -2.32
    ci95_high: 6.57
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-autoscale
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 0.70
    ci95_low: -1.34
    ci95_high: 4.12
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-autoscale
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 0.10
    ci95_low: -1.78
    ci95_high: 1.57
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-autoscale
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 0.10
    ci95_low: 0.00
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-reinit
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 65.20
    ci95_low: 46.26
    ci95_high: 82.69
    p_holm: 0.02
  - learner: nfq-delay-line
    factor: mlp-reinit
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 24.10
    ci95_low: 14.22
    ci95_high: 36.33
    p_holm: 0.01
  - learner: nfq-delay-line
    factor: mlp-reinit
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: -0.10
    ci95_low: -1.55
    ci95_high: 1.83
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-reinit
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: -0.50
    ci95_low: -1.63
    ci95_high: 0.40
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-reinit
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: narrow-starts
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 4.40
    ci95_low: -14.65
    ci95_high: 33.93
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: narrow-starts
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -1.50
    ci95_low: -3.34
    ci95_high: 4.45
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: narrow-starts
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: -1.10
    ci95_low: -2.43
    ci95_high: 0.81
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: narrow-starts
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 0.20
    ci95_low: -1.48
    ci95_high: 1.85
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: narrow-starts
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 1.30
    ci95_low: 0.65
    ci95_high: 2.05
    p_holm: 0.14
  - learner: nfq-delay-line
    factor: queue-first-choice
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: queue-first-choice
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 1.40
    ci95_low: -1.86
    ci95_high: 4.23
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: queue-first-choice
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 3.10
    ci95_low: 2.39
    ci95_high: 4.56
    p_holm: 0.01
  - learner: nfq-delay-line
    factor: queue-first-choice
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 4.50
    ci95_low: 3.33
    ci95_high: 5.77
    p_holm: 0.02
  - learner: nfq-delay-line
    factor: queue-first-choice
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 5.30
    ci95_low: 4.41
    ci95_high: 6.49
    p_holm: 0.01
  - learner: nfq-delay-line
    factor: queue-wait
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: queue-wait
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 1.50
    ci95_low: -5.42
    ci95_high: 4.40
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: queue-wait
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 3.10
    ci95_low: 0.90
    ci95_high: 4.68
    p_holm: 0.71
  - learner: nfq-delay-line
    factor: queue-wait
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 3.20
    ci95_low: 1.41
    ci95_high: 4.60
    p_holm: 0.16
  - learner: nfq-delay-line
    factor: queue-wait
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 4.60
    ci95_low: 2.59
    ci95_high: 6.11
    p_holm: 0.12
  - learner: nfq-memoryless
    factor: cycle-0-02s
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 14.60
    ci95_low: 0.70
    ci95_high: 43.52
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: cycle-0-02s
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 0.90
    ci95_low: -2.36
    ci95_high: 14.06
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: cycle-0-02s
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 3.10
    ci95_low: 0.62
    ci95_high: 4.89
    p_holm: 0.99
  - learner: nfq-memoryless
    factor: cycle-0-02s
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 3.90
    ci95_low: 1.82
    ci95_high: 5.96
    p_holm: 0.07
  - learner: nfq-memoryless
    factor: cycle-0-02s
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 3.30
    ci95_low: 2.10
    ci95_high: 5.41
    p_holm: 0.01
  - learner: nfq-memoryless
    factor: episodes-1000
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 8.10
    ci95_low: -3.58
    ci95_high: 29.82
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: episodes-1000
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 3.70
    ci95_low: -1.39
    ci95_high: 19.45
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: episodes-1000
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 0.60
    ci95_low: -0.64
    ci95_high: 2.91
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: episodes-1000
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 0.80
    ci95_low: -0.18
    ci95_high: 1.73
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: episodes-1000
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: -0.10
    ci95_low: -2.00
    ci95_high: 0.28
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: epsilon-0-1
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 14.80
    ci95_low: -1.00
    ci95_high: 68.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: epsilon-0-1
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 0.20
    ci95_low: -3.83
    ci95_high: 3.77
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: epsilon-0-1
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: -0.50
    ci95_low: -1.69
    ci95_high: 0.99
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: epsilon-0-1
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 1.10
    ci95_low: -0.01
    ci95_high: 2.48
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: epsilon-0-1
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 0.10
    ci95_low: -0.23
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: failure-cost-1
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 3.00
    ci95_low: -2.50
    ci95_high: 9.31
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: failure-cost-1
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 1.00
    ci95_low: -1.25
    ci95_high: 4.03
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: failure-cost-1
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 0.80
    ci95_low: -1.52
    ci95_high: 2.42
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: failure-cost-1
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 1.10
    ci95_low: -0.22
    ci95_high: 2.29
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: failure-cost-1
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: -0.10
    ci95_low: -2.00
    ci95_high: 0.28
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: goal-not-terminal
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: -7.20
    ci95_low: -11.12
    ci95_high: -3.44
    p_holm: 0.15
  - learner: nfq-memoryless
    factor: goal-not-terminal
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -4.90
    ci95_low: -6.99
    ci95_high: -2.42
    p_holm: 0.08
  - learner: nfq-memoryless
    factor: goal-not-terminal
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: -2.70
    ci95_low: -3.67
    ci95_high: -1.67
    p_holm: 0.02
  - learner: nfq-memoryless
    factor: goal-not-terminal
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: -1.30
    ci95_low: -2.05
    ci95_high: -0.65
    p_holm: 0.16
  - learner: nfq-memoryless
    factor: goal-not-terminal
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: -0.20
    ci95_low: -2.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: hint-to-goal
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 22.60
    ci95_low: 9.35
    ci95_high: 35.13
    p_holm: 0.26
  - learner: nfq-memoryless
    factor: hint-to-goal
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -0.10
    ci95_low: -3.25
    ci95_high: 4.88
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: hint-to-goal
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 0.50
    ci95_low: -0.64
    ci95_high: 1.99
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: hint-to-goal
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 0.90
    ci95_low: 0.24
    ci95_high: 1.97
    p_holm: 0.46
  - learner: nfq-memoryless
    factor: hint-to-goal
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: -0.20
    ci95_low: -2.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-autoscale
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 11.40
    ci95_low: 0.55
    ci95_high: 43.39
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-autoscale
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -1.00
    ci95_low: -3.45
    ci95_high: 1.25
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-autoscale
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 1.50
    ci95_low: -0.43
    ci95_high: 2.71
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-autoscale
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 0.50
    ci95_low: -0.82
    ci95_high: 2.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-autoscale
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: -0.10
    ci95_low: -2.00
    ci95_high: 0.28
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-reinit
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 69.90
    ci95_low: 37.92
    ci95_high: 87.92
    p_holm: 0.29
  - learner: nfq-memoryless
    factor: mlp-reinit
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 24.70
    ci95_low: 19.23
    ci95_high: 39.32
    p_holm: 0.01
  - learner: nfq-memoryless
    factor: mlp-reinit
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 1.20
    ci95_low: -0.33
    ci95_high: 2.68
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-reinit
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 0.80
    ci95_low: -0.14
    ci95_high: 2.05
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-reinit
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: -0.20
    ci95_low: -2.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: narrow-starts
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 23.10
    ci95_low: 7.27
    ci95_high: 51.27
    p_holm: 0.26
  - learner: nfq-memoryless
    factor: narrow-starts
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -2.40
    ci95_low: -5.42
    ci95_high: 0.72
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: narrow-starts
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: -1.00
    ci95_low: -2.10
    ci95_high: 0.10
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: narrow-starts
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 1.10
    ci95_low: -0.50
    ci95_high: 2.87
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: narrow-starts
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 0.80
    ci95_low: -0.07
    ci95_high: 1.36
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-first-choice
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-first-choice
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 1.40
    ci95_low: -1.46
    ci95_high: 5.08
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-first-choice
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 3.50
    ci95_low: 1.07
    ci95_high: 4.68
    p_holm: 0.34
  - learner: nfq-memoryless
    factor: queue-first-choice
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 4.70
    ci95_low: 2.48
    ci95_high: 5.57
    p_holm: 0.06
  - learner: nfq-memoryless
    factor: queue-first-choice
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 6.10
    ci95_low: 3.45
    ci95_high: 6.89
    p_holm: 0.45
  - learner: nfq-memoryless
    factor: queue-wait
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-wait
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 1.00
    ci95_low: -3.49
    ci95_high: 5.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-wait
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 2.60
    ci95_low: 1.43
    ci95_high: 5.54
    p_holm: 0.05
  - learner: nfq-memoryless
    factor: queue-wait
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 4.10
    ci95_low: 2.85
    ci95_high: 4.98
    p_holm: 0.05
  - learner: nfq-memoryless
    factor: queue-wait
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 3.60
    ci95_low: 2.65
    ci95_high: 4.73
    p_holm: 0.01
  - learner: nfq-augmented
    factor: cycle-0-02s
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: -1.50
    ci95_low: -21.69
    ci95_high: 17.80
    p_holm: 1.00
  - learner: nfq-augmented
    factor: cycle-0-02s
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -5.60
    ci95_low: -31.04
    ci95_high: 13.12
    p_holm: 1.00
  - learner: nfq-augmented
    factor: cycle-0-02s
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 6.20
    ci95_low: 0.46
    ci95_high: 43.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: cycle-0-02s
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 4.80
    ci95_low: 1.61
    ci95_high: 12.17
    p_holm: 0.18
  - learner: nfq-augmented
    factor: cycle-0-02s
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 3.10
    ci95_low: 1.66
    ci95_high: 4.26
    p_holm: 0.17
  - learner: nfq-augmented
    factor: episodes-1000
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 18.50
    ci95_low: 2.11
    ci95_high: 95.00
    p_holm: 0.99
  - learner: nfq-augmented
    factor: episodes-1000
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -5.60
    ci95_low: -43.27
    ci95_high: 15.80
    p_holm: 1.00
  - learner: nfq-augmented
    factor: episodes-1000
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 15.50
    ci95_low: 2.01
    ci95_high: 59.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: episodes-1000
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 0.70
    ci95_low: -1.10
    ci95_high: 2.33
    p_holm: 1.00
  - learner: nfq-augmented
    factor: episodes-1000
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 0.70
    ci95_low: -0.44
    ci95_high: 8.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: epsilon-0-1
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 13.50
    ci95_low: -10.94
    ci95_high: 33.69
    p_holm: 1.00
  - learner: nfq-augmented
    factor: epsilon-0-1
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -8.70
    ci95_low: -58.13
    ci95_high: 7.38
    p_holm: 1.00
  - learner: nfq-augmented
    factor: epsilon-0-1
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 4.00
    ci95_low: -1.01
    ci95_high: 23.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: epsilon-0-1
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 0.20
    ci95_low: -0.72
    ci95_high: 1.60
    p_holm: 1.00
  - learner: nfq-augmented
    factor: epsilon-0-1
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: -0.10
    ci95_low: -1.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 0.60
    ci95_low: -14.10
    ci95_high: 18.29
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -5.80
    ci95_low: -49.87
    ci95_high: 11.44
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: -0.80
    ci95_low: -3.05
    ci95_high: 1.23
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: -0.10
    ci95_low: -2.03
    ci95_high: 1.32
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: -0.10
    ci95_low: -1.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: goal-not-terminal
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: -14.30
    ci95_low: -61.61
    ci95_high: -3.81
    p_holm: 0.39
  - learner: nfq-augmented
    factor: goal-not-terminal
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -19.10
    ci95_low: -91.00
    ci95_high: -6.36
    p_holm: 0.21
  - learner: nfq-augmented
    factor: goal-not-terminal
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: -3.90
    ci95_low: -6.03
    ci95_high: -2.31
    p_holm: 0.02
  - learner: nfq-augmented
    factor: goal-not-terminal
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: -2.40
    ci95_low: -3.48
    ci95_high: -1.15
    p_holm: 0.04
  - learner: nfq-augmented
    factor: goal-not-terminal
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: -0.10
    ci95_low: -1.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: hint-to-goal
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 8.00
    ci95_low: -18.07
    ci95_high: 30.17
    p_holm: 1.00
  - learner: nfq-augmented
    factor: hint-to-goal
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 7.10
    ci95_low: -26.57
    ci95_high: 45.99
    p_holm: 1.00
  - learner: nfq-augmented
    factor: hint-to-goal
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 0.30
    ci95_low: -2.58
    ci95_high: 2.88
    p_holm: 1.00
  - learner: nfq-augmented
    factor: hint-to-goal
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: -1.89
    ci95_high: 4.06
    p_holm: 1.00
  - learner: nfq-augmented
    factor: hint-to-goal
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: -0.29
    ci95_high: 0.29
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-autoscale
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 8.60
    ci95_low: -18.03
    ci95_high: 39.06
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-autoscale
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -3.90
    ci95_low: -34.60
    ci95_high: 17.64
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-autoscale
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 8.30
    ci95_low: 0.89
    ci95_high: 23.89
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-autoscale
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 0.50
    ci95_low: -0.56
    ci95_high: 1.95
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-autoscale
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 0.10
    ci95_low: -0.23
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-reinit
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 56.00
    ci95_low: 33.57
    ci95_high: 82.89
    p_holm: 0.07
  - learner: nfq-augmented
    factor: mlp-reinit
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: 69.60
    ci95_low: 37.99
    ci95_high: 86.36
    p_holm: 0.33
  - learner: nfq-augmented
    factor: mlp-reinit
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 42.50
    ci95_low: 29.35
    ci95_high: 57.47
    p_holm: 0.02
  - learner: nfq-augmented
    factor: mlp-reinit
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 29.60
    ci95_low: 19.88
    ci95_high: 39.02
    p_holm: 0.08
  - learner: nfq-augmented
    factor: mlp-reinit
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 1.70
    ci95_low: 0.78
    ci95_high: 2.49
    p_holm: 0.43
  - learner: nfq-augmented
    factor: narrow-starts
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 23.20
    ci95_low: -4.68
    ci95_high: 98.87
    p_holm: 1.00
  - learner: nfq-augmented
    factor: narrow-starts
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -1.80
    ci95_low: -31.01
    ci95_high: 21.77
    p_holm: 1.00
  - learner: nfq-augmented
    factor: narrow-starts
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 4.30
    ci95_low: -0.98
    ci95_high: 11.62
    p_holm: 1.00
  - learner: nfq-augmented
    factor: narrow-starts
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 1.90
    ci95_low: -0.93
    ci95_high: 9.97
    p_holm: 1.00
  - learner: nfq-augmented
    factor: narrow-starts
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 0.90
    ci95_low: 0.31
    ci95_high: 1.86
    p_holm: 0.23
  - learner: nfq-augmented
    factor: queue-first-choice
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-first-choice
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -8.10
    ci95_low: -45.29
    ci95_high: 5.65
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-first-choice
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 5.40
    ci95_low: 2.39
    ci95_high: 7.51
    p_holm: 0.37
  - learner: nfq-augmented
    factor: queue-first-choice
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 4.80
    ci95_low: 3.54
    ci95_high: 6.13
    p_holm: 0.01
  - learner: nfq-augmented
    factor: queue-first-choice
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 6.60
    ci95_low: 5.00
    ci95_high: 6.95
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-wait
    delay: 0
    measure: final
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-wait
    delay: 1
    measure: final
    pairs: 10
    mean_difference_pct: -7.20
    ci95_low: -46.13
    ci95_high: 7.87
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-wait
    delay: 3
    measure: final
    pairs: 10
    mean_difference_pct: 0.30
    ci95_low: -1.24
    ci95_high: 1.77
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-wait
    delay: 5
    measure: final
    pairs: 10
    mean_difference_pct: 4.70
    ci95_low: 3.23
    ci95_high: 7.12
    p_holm: 0.01
  - learner: nfq-augmented
    factor: queue-wait
    delay: 10
    measure: final
    pairs: 10
    mean_difference_pct: 4.50
    ci95_low: 2.71
    ci95_high: 5.92
    p_holm: 0.02
  - learner: esfq-washout-1
    factor: cycle-0-02s
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -2.37
    ci95_low: -30.33
    ci95_high: 11.44
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: cycle-0-02s
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 9.65
    ci95_low: 4.38
    ci95_high: 15.65
    p_holm: 0.05
  - learner: esfq-washout-1
    factor: cycle-0-02s
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 5.25
    ci95_low: 2.06
    ci95_high: 20.60
    p_holm: 0.10
  - learner: esfq-washout-1
    factor: cycle-0-02s
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 4.99
    ci95_low: 3.26
    ci95_high: 7.23
    p_holm: 0.02
  - learner: esfq-washout-1
    factor: cycle-0-02s
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 4.14
    ci95_low: 2.58
    ci95_high: 5.05
    p_holm: 0.01
  - learner: esfq-washout-1
    factor: episodes-1000
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 4.84
    ci95_low: 0.00
    ci95_high: 38.50
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: episodes-1000
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.18
    ci95_low: -1.80
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: episodes-1000
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: episodes-1000
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.04
    ci95_low: 0.00
    ci95_high: 0.40
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: episodes-1000
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: epsilon-0-1
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.85
    ci95_low: -8.46
    ci95_high: 8.76
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: epsilon-0-1
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -1.11
    ci95_low: -2.73
    ci95_high: 0.65
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: epsilon-0-1
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.01
    ci95_low: -0.70
    ci95_high: 0.51
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: epsilon-0-1
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.23
    ci95_low: -0.51
    ci95_high: 0.50
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: epsilon-0-1
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: -0.19
    ci95_high: 0.20
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: failure-cost-1
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -7.54
    ci95_low: -57.87
    ci95_high: 2.70
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: failure-cost-1
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.30
    ci95_low: -2.22
    ci95_high: 1.88
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: failure-cost-1
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.65
    ci95_low: 0.04
    ci95_high: 2.04
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: failure-cost-1
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.15
    ci95_low: -0.93
    ci95_high: 0.40
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: failure-cost-1
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.03
    ci95_low: -0.20
    ci95_high: 0.11
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: goal-not-terminal
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -15.62
    ci95_low: -66.20
    ci95_high: -6.02
    p_holm: 0.09
  - learner: esfq-washout-1
    factor: goal-not-terminal
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -4.34
    ci95_low: -6.00
    ci95_high: -3.12
    p_holm: 0.01
  - learner: esfq-washout-1
    factor: goal-not-terminal
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -2.78
    ci95_low: -3.36
    ci95_high: -2.27
    p_holm: 0.02
  - learner: esfq-washout-1
    factor: goal-not-terminal
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -2.06
    ci95_low: -2.37
    ci95_high: -1.74
    p_holm: 0.01
  - learner: esfq-washout-1
    factor: goal-not-terminal
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.40
    ci95_low: -0.52
    ci95_high: -0.27
    p_holm: 0.04
  - learner: esfq-washout-1
    factor: hint-to-goal
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.78
    ci95_low: -39.78
    ci95_high: 13.90
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: hint-to-goal
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 2.09
    ci95_low: 0.31
    ci95_high: 5.43
    p_holm: 0.66
  - learner: esfq-washout-1
    factor: hint-to-goal
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 1.04
    ci95_low: 0.05
    ci95_high: 2.21
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: hint-to-goal
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.02
    ci95_low: -0.82
    ci95_high: 0.44
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: hint-to-goal
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.03
    ci95_low: -0.12
    ci95_high: 0.26
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-autoscale
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 20.07
    ci95_low: 2.14
    ci95_high: 39.08
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-autoscale
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.57
    ci95_low: -1.13
    ci95_high: 2.06
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-autoscale
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.95
    ci95_low: 0.09
    ci95_high: 1.93
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-autoscale
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.62
    ci95_low: 0.24
    ci95_high: 1.23
    p_holm: 0.10
  - learner: esfq-washout-1
    factor: mlp-autoscale
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: -0.12
    ci95_high: 0.18
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-reinit
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 68.87
    ci95_low: 33.02
    ci95_high: 85.79
    p_holm: 0.48
  - learner: esfq-washout-1
    factor: mlp-reinit
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 11.90
    ci95_low: 9.24
    ci95_high: 14.14
    p_holm: 0.01
  - learner: esfq-washout-1
    factor: mlp-reinit
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 1.92
    ci95_low: 1.02
    ci95_high: 2.80
    p_holm: 0.03
  - learner: esfq-washout-1
    factor: mlp-reinit
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.41
    ci95_low: -0.06
    ci95_high: 1.04
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: mlp-reinit
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.02
    ci95_low: -0.11
    ci95_high: 0.34
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: narrow-starts
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 15.61
    ci95_low: -5.91
    ci95_high: 80.96
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: narrow-starts
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 17.08
    ci95_low: 9.67
    ci95_high: 25.21
    p_holm: 0.03
  - learner: esfq-washout-1
    factor: narrow-starts
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 10.65
    ci95_low: 7.70
    ci95_high: 16.63
    p_holm: 0.01
  - learner: esfq-washout-1
    factor: narrow-starts
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 10.15
    ci95_low: 5.58
    ci95_high: 14.26
    p_holm: 0.10
  - learner: esfq-washout-1
    factor: narrow-starts
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 6.43
    ci95_low: 4.10
    ci95_high: 7.10
    p_holm: 0.02
  - learner: esfq-washout-1
    factor: queue-first-choice
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-first-choice
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 1.78
    ci95_low: -0.25
    ci95_high: 3.75
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-first-choice
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 3.10
    ci95_low: 1.09
    ci95_high: 4.57
    p_holm: 0.65
  - learner: esfq-washout-1
    factor: queue-first-choice
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 2.50
    ci95_low: 1.74
    ci95_high: 4.58
    p_holm: 0.01
  - learner: esfq-washout-1
    factor: queue-first-choice
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 3.98
    ci95_low: 3.37
    ci95_high: 6.80
    p_holm: 0.01
  - learner: esfq-washout-1
    factor: queue-wait
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-wait
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 1.68
    ci95_low: -0.38
    ci95_high: 3.11
    p_holm: 1.00
  - learner: esfq-washout-1
    factor: queue-wait
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 1.65
    ci95_low: 1.01
    ci95_high: 2.09
    p_holm: 0.05
  - learner: esfq-washout-1
    factor: queue-wait
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 2.47
    ci95_low: 1.91
    ci95_high: 3.16
    p_holm: 0.01
  - learner: esfq-washout-1
    factor: queue-wait
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 4.89
    ci95_low: 3.79
    ci95_high: 6.67
    p_holm: 0.01
  - learner: nfq-delay-line
    factor: cycle-0-02s
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 18.72
    ci95_low: -4.05
    ci95_high: 40.76
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: cycle-0-02s
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 8.35
    ci95_low: 3.23
    ci95_high: 14.87
    p_holm: 0.22
  - learner: nfq-delay-line
    factor: cycle-0-02s
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 4.55
    ci95_low: 1.75
    ci95_high: 10.52
    p_holm: 0.11
  - learner: nfq-delay-line
    factor: cycle-0-02s
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 3.42
    ci95_low: 2.41
    ci95_high: 5.54
    p_holm: 0.01
  - learner: nfq-delay-line
    factor: cycle-0-02s
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 3.52
    ci95_low: 2.19
    ci95_high: 5.06
    p_holm: 0.03
  - learner: nfq-delay-line
    factor: episodes-1000
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 50.64
    ci95_low: 31.21
    ci95_high: 63.52
    p_holm: 0.03
  - learner: nfq-delay-line
    factor: episodes-1000
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.12
    ci95_low: -1.68
    ci95_high: 1.09
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: episodes-1000
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.32
    ci95_low: -1.92
    ci95_high: 0.04
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: episodes-1000
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.11
    ci95_low: -0.59
    ci95_high: 0.24
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: episodes-1000
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.02
    ci95_low: -0.14
    ci95_high: 0.50
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: epsilon-0-1
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -6.32
    ci95_low: -23.59
    ci95_high: 10.22
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: epsilon-0-1
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.38
    ci95_low: -1.06
    ci95_high: 1.71
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: epsilon-0-1
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.09
    ci95_low: -0.97
    ci95_high: 0.80
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: epsilon-0-1
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.27
    ci95_low: -0.30
    ci95_high: 1.39
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: epsilon-0-1
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.11
    ci95_low: -0.44
    ci95_high: 0.16
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: failure-cost-1
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 4.44
    ci95_low: -30.03
    ci95_high: 37.14
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: failure-cost-1
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.33
    ci95_low: -1.56
    ci95_high: 1.51
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: failure-cost-1
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.58
    ci95_low: -0.16
    ci95_high: 1.68
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: failure-cost-1
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.07
    ci95_low: -1.02
    ci95_high: 0.77
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: failure-cost-1
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.03
    ci95_low: -0.17
    ci95_high: 0.20
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: goal-not-terminal
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -28.29
    ci95_low: -49.64
    ci95_high: -9.11
    p_holm: 0.23
  - learner: nfq-delay-line
    factor: goal-not-terminal
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -5.09
    ci95_low: -6.75
    ci95_high: -4.25
    p_holm: 0.01
  - learner: nfq-delay-line
    factor: goal-not-terminal
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -3.68
    ci95_low: -4.26
    ci95_high: -3.04
    p_holm: 0.01
  - learner: nfq-delay-line
    factor: goal-not-terminal
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -2.21
    ci95_low: -2.65
    ci95_high: -1.24
    p_holm: 0.45
  - learner: nfq-delay-line
    factor: goal-not-terminal
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.45
    ci95_low: -0.71
    ci95_high: -0.29
    p_holm: 0.01
  - learner: nfq-delay-line
    factor: hint-to-goal
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 21.30
    ci95_low: -23.53
    ci95_high: 53.22
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: hint-to-goal
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.38
    ci95_low: -2.56
    ci95_high: 1.91
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: hint-to-goal
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.70
    ci95_low: 0.12
    ci95_high: 1.89
    p_holm: 0.53
  - learner: nfq-delay-line
    factor: hint-to-goal
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.38
    ci95_low: -0.19
    ci95_high: 1.34
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: hint-to-goal
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.15
    ci95_low: -0.25
    ci95_high: -0.05
    p_holm: 0.44
  - learner: nfq-delay-line
    factor: mlp-autoscale
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 14.92
    ci95_low: -5.24
    ci95_high: 37.25
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-autoscale
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 1.93
    ci95_low: -0.34
    ci95_high: 3.76
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-autoscale
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.09
    ci95_low: -1.24
    ci95_high: 0.66
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-autoscale
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.01
    ci95_low: -0.95
    ci95_high: 0.82
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-autoscale
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.17
    ci95_low: -0.35
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: mlp-reinit
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 60.23
    ci95_low: 39.31
    ci95_high: 72.47
    p_holm: 0.04
  - learner: nfq-delay-line
    factor: mlp-reinit
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 45.51
    ci95_low: 36.46
    ci95_high: 54.48
    p_holm: 0.04
  - learner: nfq-delay-line
    factor: mlp-reinit
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.80
    ci95_low: 0.18
    ci95_high: 1.63
    p_holm: 0.57
  - learner: nfq-delay-line
    factor: mlp-reinit
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.96
    ci95_low: 0.35
    ci95_high: 1.67
    p_holm: 0.23
  - learner: nfq-delay-line
    factor: mlp-reinit
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.14
    ci95_low: -0.42
    ci95_high: 0.09
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: narrow-starts
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 16.40
    ci95_low: -24.81
    ci95_high: 34.79
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: narrow-starts
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 5.57
    ci95_low: 2.69
    ci95_high: 8.30
    p_holm: 0.02
  - learner: nfq-delay-line
    factor: narrow-starts
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.84
    ci95_low: -0.28
    ci95_high: 2.29
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: narrow-starts
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 1.79
    ci95_low: 1.21
    ci95_high: 3.14
    p_holm: 0.01
  - learner: nfq-delay-line
    factor: narrow-starts
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 2.16
    ci95_low: 1.58
    ci95_high: 3.05
    p_holm: 0.01
  - learner: nfq-delay-line
    factor: queue-first-choice
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: queue-first-choice
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 2.93
    ci95_low: 0.79
    ci95_high: 4.98
    p_holm: 0.65
  - learner: nfq-delay-line
    factor: queue-first-choice
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 3.50
    ci95_low: 2.32
    ci95_high: 4.53
    p_holm: 0.02
  - learner: nfq-delay-line
    factor: queue-first-choice
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 2.73
    ci95_low: 1.51
    ci95_high: 4.09
    p_holm: 0.07
  - learner: nfq-delay-line
    factor: queue-first-choice
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 5.06
    ci95_low: 3.70
    ci95_high: 6.37
    p_holm: 0.06
  - learner: nfq-delay-line
    factor: queue-wait
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-delay-line
    factor: queue-wait
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 3.78
    ci95_low: 1.65
    ci95_high: 6.54
    p_holm: 0.12
  - learner: nfq-delay-line
    factor: queue-wait
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 2.75
    ci95_low: 1.73
    ci95_high: 3.47
    p_holm: 0.01
  - learner: nfq-delay-line
    factor: queue-wait
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 2.04
    ci95_low: 1.37
    ci95_high: 3.19
    p_holm: 0.01
  - learner: nfq-delay-line
    factor: queue-wait
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 4.94
    ci95_low: 3.70
    ci95_high: 6.21
    p_holm: 0.02
  - learner: nfq-memoryless
    factor: cycle-0-02s
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -9.01
    ci95_low: -42.07
    ci95_high: 27.36
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: cycle-0-02s
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 10.97
    ci95_low: 6.54
    ci95_high: 17.23
    p_holm: 0.02
  - learner: nfq-memoryless
    factor: cycle-0-02s
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 4.48
    ci95_low: 1.58
    ci95_high: 7.23
    p_holm: 0.27
  - learner: nfq-memoryless
    factor: cycle-0-02s
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 4.04
    ci95_low: 2.64
    ci95_high: 5.64
    p_holm: 0.01
  - learner: nfq-memoryless
    factor: cycle-0-02s
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 4.96
    ci95_low: 3.69
    ci95_high: 5.70
    p_holm: 0.01
  - learner: nfq-memoryless
    factor: episodes-1000
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 32.56
    ci95_low: 12.02
    ci95_high: 52.40
    p_holm: 0.34
  - learner: nfq-memoryless
    factor: episodes-1000
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 6.86
    ci95_low: 0.65
    ci95_high: 43.43
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: episodes-1000
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.67
    ci95_low: -1.91
    ci95_high: 0.24
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: episodes-1000
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.03
    ci95_low: -0.33
    ci95_high: 0.38
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: episodes-1000
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.02
    ci95_low: -0.16
    ci95_high: 0.16
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: epsilon-0-1
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 1.81
    ci95_low: -19.94
    ci95_high: 27.23
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: epsilon-0-1
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -1.98
    ci95_low: -5.90
    ci95_high: 0.79
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: epsilon-0-1
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.84
    ci95_low: -1.55
    ci95_high: -0.01
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: epsilon-0-1
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.71
    ci95_low: -1.27
    ci95_high: 0.01
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: epsilon-0-1
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.03
    ci95_low: -0.13
    ci95_high: 0.37
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: failure-cost-1
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 13.16
    ci95_low: -25.05
    ci95_high: 37.77
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: failure-cost-1
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.26
    ci95_low: -3.35
    ci95_high: 5.27
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: failure-cost-1
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.49
    ci95_low: -1.31
    ci95_high: 0.95
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: failure-cost-1
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.25
    ci95_low: -1.26
    ci95_high: 0.47
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: failure-cost-1
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.01
    ci95_low: -0.21
    ci95_high: 0.32
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: goal-not-terminal
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -35.99
    ci95_low: -57.93
    ci95_high: -17.52
    p_holm: 0.05
  - learner: nfq-memoryless
    factor: goal-not-terminal
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -7.50
    ci95_low: -12.22
    ci95_high: -5.26
    p_holm: 0.01
  - learner: nfq-memoryless
    factor: goal-not-terminal
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -4.51
    ci95_low: -5.61
    ci95_high: -3.59
    p_holm: 0.01
  - learner: nfq-memoryless
    factor: goal-not-terminal
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -2.80
    ci95_low: -3.35
    ci95_high: -2.09
    p_holm: 0.01
  - learner: nfq-memoryless
    factor: goal-not-terminal
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.30
    ci95_low: -0.43
    ci95_high: -0.17
    p_holm: 0.04
  - learner: nfq-memoryless
    factor: hint-to-goal
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 16.87
    ci95_low: -24.70
    ci95_high: 47.49
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: hint-to-goal
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.66
    ci95_low: -7.37
    ci95_high: 1.83
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: hint-to-goal
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.93
    ci95_low: -2.13
    ci95_high: 0.30
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: hint-to-goal
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.12
    ci95_low: -0.96
    ci95_high: 0.83
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: hint-to-goal
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.04
    ci95_low: -0.23
    ci95_high: 0.32
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-autoscale
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 13.81
    ci95_low: -5.29
    ci95_high: 40.44
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-autoscale
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -1.16
    ci95_low: -5.63
    ci95_high: 1.08
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-autoscale
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.80
    ci95_low: -1.74
    ci95_high: 0.10
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-autoscale
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.27
    ci95_low: -1.12
    ci95_high: 0.70
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-autoscale
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.04
    ci95_low: -0.19
    ci95_high: 0.24
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-reinit
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 46.58
    ci95_low: 22.66
    ci95_high: 68.49
    p_holm: 0.19
  - learner: nfq-memoryless
    factor: mlp-reinit
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 41.78
    ci95_low: 30.53
    ci95_high: 51.37
    p_holm: 0.01
  - learner: nfq-memoryless
    factor: mlp-reinit
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.22
    ci95_low: -1.46
    ci95_high: 2.27
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-reinit
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.27
    ci95_low: -1.05
    ci95_high: 0.76
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: mlp-reinit
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.05
    ci95_low: -0.19
    ci95_high: 0.41
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: narrow-starts
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 20.69
    ci95_low: -2.58
    ci95_high: 40.67
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: narrow-starts
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 9.83
    ci95_low: 6.51
    ci95_high: 18.26
    p_holm: 0.01
  - learner: nfq-memoryless
    factor: narrow-starts
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.11
    ci95_low: -1.12
    ci95_high: 1.79
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: narrow-starts
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 1.10
    ci95_low: 0.42
    ci95_high: 2.77
    p_holm: 0.09
  - learner: nfq-memoryless
    factor: narrow-starts
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 2.06
    ci95_low: 1.71
    ci95_high: 2.48
    p_holm: 0.01
  - learner: nfq-memoryless
    factor: queue-first-choice
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-first-choice
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 1.78
    ci95_low: -2.61
    ci95_high: 4.93
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-first-choice
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 2.37
    ci95_low: 0.92
    ci95_high: 3.74
    p_holm: 0.11
  - learner: nfq-memoryless
    factor: queue-first-choice
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 3.16
    ci95_low: 1.57
    ci95_high: 4.37
    p_holm: 0.05
  - learner: nfq-memoryless
    factor: queue-first-choice
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 4.91
    ci95_low: 3.83
    ci95_high: 6.26
    p_holm: 0.02
  - learner: nfq-memoryless
    factor: queue-wait
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-wait
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 2.01
    ci95_low: -0.79
    ci95_high: 5.28
    p_holm: 1.00
  - learner: nfq-memoryless
    factor: queue-wait
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 1.72
    ci95_low: 0.84
    ci95_high: 3.07
    p_holm: 0.08
  - learner: nfq-memoryless
    factor: queue-wait
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 3.03
    ci95_low: 1.94
    ci95_high: 4.14
    p_holm: 0.02
  - learner: nfq-memoryless
    factor: queue-wait
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 4.36
    ci95_low: 3.52
    ci95_high: 7.50
    p_holm: 0.01
  - learner: nfq-augmented
    factor: cycle-0-02s
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.82
    ci95_low: -37.97
    ci95_high: 34.11
    p_holm: 1.00
  - learner: nfq-augmented
    factor: cycle-0-02s
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 9.71
    ci95_low: -19.21
    ci95_high: 42.74
    p_holm: 1.00
  - learner: nfq-augmented
    factor: cycle-0-02s
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 7.33
    ci95_low: 0.59
    ci95_high: 31.32
    p_holm: 1.00
  - learner: nfq-augmented
    factor: cycle-0-02s
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 5.97
    ci95_low: 2.38
    ci95_high: 27.30
    p_holm: 0.04
  - learner: nfq-augmented
    factor: cycle-0-02s
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 3.22
    ci95_low: 2.02
    ci95_high: 4.65
    p_holm: 0.03
  - learner: nfq-augmented
    factor: episodes-1000
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 47.21
    ci95_low: 23.51
    ci95_high: 65.39
    p_holm: 0.27
  - learner: nfq-augmented
    factor: episodes-1000
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 41.46
    ci95_low: 17.66
    ci95_high: 61.22
    p_holm: 0.21
  - learner: nfq-augmented
    factor: episodes-1000
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 27.25
    ci95_low: 7.27
    ci95_high: 48.44
    p_holm: 0.61
  - learner: nfq-augmented
    factor: episodes-1000
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 1.33
    ci95_low: 0.39
    ci95_high: 2.72
    p_holm: 0.35
  - learner: nfq-augmented
    factor: episodes-1000
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.93
    ci95_low: -0.37
    ci95_high: 9.60
    p_holm: 1.00
  - learner: nfq-augmented
    factor: epsilon-0-1
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 17.50
    ci95_low: -8.52
    ci95_high: 39.44
    p_holm: 1.00
  - learner: nfq-augmented
    factor: epsilon-0-1
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -2.07
    ci95_low: -31.39
    ci95_high: 24.09
    p_holm: 1.00
  - learner: nfq-augmented
    factor: epsilon-0-1
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 6.86
    ci95_low: -4.72
    ci95_high: 49.30
    p_holm: 1.00
  - learner: nfq-augmented
    factor: epsilon-0-1
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.02
    ci95_low: -0.70
    ci95_high: 1.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: epsilon-0-1
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.04
    ci95_low: -0.11
    ci95_high: 0.18
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 22.84
    ci95_low: -6.08
    ci95_high: 51.88
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -7.19
    ci95_low: -49.80
    ci95_high: 8.78
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -2.37
    ci95_low: -13.20
    ci95_high: 0.37
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 1.19
    ci95_low: -0.11
    ci95_high: 3.65
    p_holm: 1.00
  - learner: nfq-augmented
    factor: failure-cost-1
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.07
    ci95_low: -0.08
    ci95_high: 0.25
    p_holm: 1.00
  - learner: nfq-augmented
    factor: goal-not-terminal
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -36.10
    ci95_low: -66.83
    ci95_high: -22.80
    p_holm: 0.02
  - learner: nfq-augmented
    factor: goal-not-terminal
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -28.10
    ci95_low: -73.03
    ci95_high: -11.97
    p_holm: 0.08
  - learner: nfq-augmented
    factor: goal-not-terminal
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -7.32
    ci95_low: -19.20
    ci95_high: -4.48
    p_holm: 0.01
  - learner: nfq-augmented
    factor: goal-not-terminal
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -2.42
    ci95_low: -2.90
    ci95_high: -1.77
    p_holm: 0.03
  - learner: nfq-augmented
    factor: goal-not-terminal
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -0.37
    ci95_low: -0.46
    ci95_high: -0.26
    p_holm: 0.05
  - learner: nfq-augmented
    factor: hint-to-goal
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 18.99
    ci95_low: -25.96
    ci95_high: 44.93
    p_holm: 1.00
  - learner: nfq-augmented
    factor: hint-to-goal
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 11.95
    ci95_low: -26.23
    ci95_high: 39.32
    p_holm: 1.00
  - learner: nfq-augmented
    factor: hint-to-goal
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -2.43
    ci95_low: -9.67
    ci95_high: 0.04
    p_holm: 1.00
  - learner: nfq-augmented
    factor: hint-to-goal
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.78
    ci95_low: 0.01
    ci95_high: 1.85
    p_holm: 1.00
  - learner: nfq-augmented
    factor: hint-to-goal
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.01
    ci95_low: -0.14
    ci95_high: 0.13
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-autoscale
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 46.27
    ci95_low: 29.98
    ci95_high: 63.30
    p_holm: 0.02
  - learner: nfq-augmented
    factor: mlp-autoscale
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 7.49
    ci95_low: -28.31
    ci95_high: 33.15
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-autoscale
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 14.19
    ci95_low: 1.36
    ci95_high: 34.01
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-autoscale
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.29
    ci95_low: -0.51
    ci95_high: 0.86
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-autoscale
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.08
    ci95_low: -0.05
    ci95_high: 0.18
    p_holm: 1.00
  - learner: nfq-augmented
    factor: mlp-reinit
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 61.79
    ci95_low: 32.91
    ci95_high: 75.03
    p_holm: 0.07
  - learner: nfq-augmented
    factor: mlp-reinit
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 67.33
    ci95_low: 18.57
    ci95_high: 83.14
    p_holm: 0.59
  - learner: nfq-augmented
    factor: mlp-reinit
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 58.07
    ci95_low: 49.79
    ci95_high: 61.19
    p_holm: 0.01
  - learner: nfq-augmented
    factor: mlp-reinit
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 38.24
    ci95_low: 36.51
    ci95_high: 39.89
    p_holm: 0.01
  - learner: nfq-augmented
    factor: mlp-reinit
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 3.69
    ci95_low: 1.94
    ci95_high: 6.58
    p_holm: 0.03
  - learner: nfq-augmented
    factor: narrow-starts
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 38.16
    ci95_low: -21.39
    ci95_high: 61.60
    p_holm: 1.00
  - learner: nfq-augmented
    factor: narrow-starts
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 11.36
    ci95_low: -15.60
    ci95_high: 33.90
    p_holm: 1.00
  - learner: nfq-augmented
    factor: narrow-starts
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 20.19
    ci95_low: 13.35
    ci95_high: 37.35
    p_holm: 0.02
  - learner: nfq-augmented
    factor: narrow-starts
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 14.89
    ci95_low: 10.18
    ci95_high: 22.96
    p_holm: 0.01
  - learner: nfq-augmented
    factor: narrow-starts
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 10.41
    ci95_low: 7.76
    ci95_high: 13.44
    p_holm: 0.01
  - learner: nfq-augmented
    factor: queue-first-choice
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-first-choice
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.63
    ci95_low: -16.10
    ci95_high: 18.80
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-first-choice
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 2.91
    ci95_low: -1.29
    ci95_high: 5.95
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-first-choice
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 3.45
    ci95_low: 1.83
    ci95_high: 4.85
    p_holm: 0.27
  - learner: nfq-augmented
    factor: queue-first-choice
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 4.35
    ci95_low: 3.43
    ci95_high: 7.13
    p_holm: 0.01
  - learner: nfq-augmented
    factor: queue-wait
    delay: 0
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 0.00
    ci95_low: 0.00
    ci95_high: 0.00
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-wait
    delay: 1
    measure: held_out_best
    pairs: 10
    mean_difference_pct: -2.68
    ci95_low: -29.26
    ci95_high: 11.10
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-wait
    delay: 3
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 3.21
    ci95_low: -3.07
    ci95_high: 12.94
    p_holm: 1.00
  - learner: nfq-augmented
    factor: queue-wait
    delay: 5
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 4.14
    ci95_low: 2.67
    ci95_high: 6.40
    p_holm: 0.01
  - learner: nfq-augmented
    factor: queue-wait
    delay: 10
    measure: held_out_best
    pairs: 10
    mean_difference_pct: 4.44
    ci95_low: 3.80
    ci95_high: 5.43
    p_holm: 0.01
