# headline (full profile): the numbers its figure shows; floats to 2 decimals
target: headline
profile: full
headline:
  - reading: answer
    source: working-reading
    learner: esfq
    delay: 0
    seeds: 10
    held_out_mean_pct: 35.66
    ci95_low: 12.67
    ci95_high: 81.16
    best_seed_held_out_pct: 96.80
  - reading: answer
    source: working-reading
    learner: esfq
    delay: 1
    seeds: 10
    held_out_mean_pct: 9.24
    ci95_low: 4.62
    ci95_high: 21.59
    best_seed_held_out_pct: 31.20
  - reading: answer
    source: working-reading
    learner: esfq
    delay: 2
    seeds: 10
    held_out_mean_pct: 4.66
    ci95_low: 3.79
    ci95_high: 8.80
    best_seed_held_out_pct: 8.80
  - reading: answer
    source: working-reading
    learner: esfq
    delay: 3
    seeds: 10
    held_out_mean_pct: 5.09
    ci95_low: 4.03
    ci95_high: 6.84
    best_seed_held_out_pct: 8.30
  - reading: answer
    source: working-reading
    learner: esfq
    delay: 4
    seeds: 10
    held_out_mean_pct: 3.70
    ci95_low: 3.70
    ci95_high: 3.70
    best_seed_held_out_pct: 3.70
  - reading: answer
    source: working-reading
    learner: esfq
    delay: 5
    seeds: 10
    held_out_mean_pct: 4.12
    ci95_low: 3.70
    ci95_high: 7.90
    best_seed_held_out_pct: 7.90
  - reading: answer
    source: working-reading
    learner: esfq
    delay: 6
    seeds: 10
    held_out_mean_pct: 3.70
    ci95_low: 3.70
    ci95_high: 3.70
    best_seed_held_out_pct: 3.70
  - reading: answer
    source: working-reading
    learner: esfq
    delay: 7
    seeds: 10
    held_out_mean_pct: 3.70
    ci95_low: 3.70
    ci95_high: 3.70
    best_seed_held_out_pct: 3.70
  - reading: answer
    source: working-reading
    learner: esfq
    delay: 8
    seeds: 10
    held_out_mean_pct: 3.70
    ci95_low: 3.70
    ci95_high: 3.70
    best_seed_held_out_pct: 3.70
  - reading: answer
    source: working-reading
    learner: esfq
    delay: 9
    seeds: 10
    held_out_mean_pct: 3.70
    ci95_low: 3.70
    ci95_high: 3.70
    best_seed_held_out_pct: 3.70
  - reading: answer
    source: working-reading
    learner: esfq
    delay: 10
    seeds: 10
    held_out_mean_pct: 3.70
    ci95_low: 3.70
    ci95_high: 3.70
    best_seed_held_out_pct: 3.70
  - reading: answer
    source: working-reading
    learner: esfq-washout-1
    delay: 0
    seeds: 20
    held_out_mean_pct: 86.38
    ci95_low: 71.36
    ci95_high: 93.33
    best_seed_held_out_pct: 100.00
  - reading: answer
    source: working-reading
    learner: esfq-washout-1
    delay: 1
    seeds: 20
    held_out_mean_pct: 19.46
    ci95_low: 15.12
    ci95_high: 24.89
    best_seed_held_out_pct: 44.60
  - reading: answer
    source: working-reading
    learner: esfq-washout-1
    delay: 2
    seeds: 20
    held_out_mean_pct: 8.48
    ci95_low: 6.98
    ci95_high: 9.82
    best_seed_held_out_pct: 13.70
  - reading: answer
    source: working-reading
    learner: esfq-washout-1
    delay: 3
    seeds: 20
    held_out_mean_pct: 6.47
    ci95_low: 5.44
    ci95_high: 7.33
    best_seed_held_out_pct: 9.00
  - reading: answer
    source: working-reading
    learner: esfq-washout-1
    delay: 4
    seeds: 10
    held_out_mean_pct: 4.54
    ci95_low: 3.74
    ci95_high: 7.00
    best_seed_held_out_pct: 7.00
  - reading: answer
    source: working-reading
    learner: esfq-washout-1
    delay: 5
    seeds: 10
    held_out_mean_pct: 4.36
    ci95_low: 3.70
    ci95_high: 7.70
    best_seed_held_out_pct: 7.70
  - reading: answer
    source: working-reading
    learner: esfq-washout-1
    delay: 6
    seeds: 10
    held_out_mean_pct: 3.70
    ci95_low: 3.70
    ci95_high: 3.70
    best_seed_held_out_pct: 3.70
  - reading: answer
    source: working-reading
    learner: esfq-washout-1
    delay: 7
    seeds: 10
    held_out_mean_pct: 3.92
    ci95_low: 3.70
    ci95_high: 5.90
    best_seed_held_out_pct: 5.90
  - reading: answer
    source: working-reading
    learner: esfq-washout-1
    delay: 8
    seeds: 10
    held_out_mean_pct: 4.51
    ci95_low: 3.83
    ci95_high: 7.05
    best_seed_held_out_pct: 7.40
  - reading: answer
    source: working-reading
    learner: esfq-washout-1
    delay: 9
    seeds: 10
    held_out_mean_pct: 3.70
    ci95_low: 3.70
    ci95_high: 3.70
    best_seed_held_out_pct: 3.70
  - reading: answer
    source: working-reading
    learner: esfq-washout-1
    delay: 10
    seeds: 10
    held_out_mean_pct: 3.99
    ci95_low: 3.70
    ci95_high: 6.60
    best_seed_held_out_pct: 6.60
  - reading: answer
    source: working-reading
    learner: esfq-action-feedback
    delay: 0
    seeds: 20
    held_out_mean_pct: 81.08
    ci95_low: 70.78
    ci95_high: 88.27
    best_seed_held_out_pct: 100.00
  - reading: answer
    source: working-reading
    learner: esfq-action-feedback
    delay: 1
    seeds: 20
    held_out_mean_pct: 74.69
    ci95_low: 60.08
    ci95_high: 83.15
    best_seed_held_out_pct: 98.30
  - reading: answer
    source: working-reading
    learner: esfq-action-feedback
    delay: 2
    seeds: 20
    held_out_mean_pct: 26.51
    ci95_low: 18.22
    ci95_high: 39.28
    best_seed_held_out_pct: 81.80
  - reading: answer
    source: working-reading
    learner: esfq-action-feedback
    delay: 3
    seeds: 20
    held_out_mean_pct: 8.69
    ci95_low: 7.27
    ci95_high: 9.69
    best_seed_held_out_pct: 11.90
  - reading: answer
    source: working-reading
    learner: esfq-action-feedback
    delay: 4
    seeds: 10
    held_out_mean_pct: 4.62
    ci95_low: 3.86
    ci95_high: 6.73
    best_seed_held_out_pct: 7.60
  - reading: answer
    source: working-reading
    learner: esfq-action-feedback
    delay: 5
    seeds: 10
    held_out_mean_pct: 4.11
    ci95_low: 3.73
    ci95_high: 6.20
    best_seed_held_out_pct: 6.20
  - reading: answer
    source: working-reading
    learner: esfq-action-feedback
    delay: 6
    seeds: 10
    held_out_mean_pct: 4.09
    ci95_low: 3.70
    ci95_high: 7.20
    best_seed_held_out_pct: 7.20
  - reading: answer
    source: working-reading
    learner: esfq-action-feedback
    delay: 7
    seeds: 10
    held_out_mean_pct: 3.85
    ci95_low: 3.61
    ci95_high: 5.40
    best_seed_held_out_pct: 5.40
  - reading: answer
    source: working-reading
    learner: esfq-action-feedback
    delay: 8
    seeds: 10
    held_out_mean_pct: 3.70
    ci95_low: 3.70
    ci95_high: 3.70
    best_seed_held_out_pct: 3.70
  - reading: answer
    source: working-reading
    learner: esfq-action-feedback
    delay: 9
    seeds: 10
    held_out_mean_pct: 4.09
    ci95_low: 3.72
    ci95_high: 5.80
    best_seed_held_out_pct: 5.80
  - reading: answer
    source: working-reading
    learner: esfq-action-feedback
    delay: 10
    seeds: 10
    held_out_mean_pct: 3.87
    ci95_low: 3.70
    ci95_high: 5.40
    best_seed_held_out_pct: 5.40
  - reading: answer
    source: working-reading
    learner: esfq-extended-action-feedback
    delay: 0
    seeds: 20
    held_out_mean_pct: 99.28
    ci95_low: 98.65
    ci95_high: 99.64
    best_seed_held_out_pct: 100.00
  - reading: answer
    source: working-reading
    learner: esfq-extended-action-feedback
    delay: 1
    seeds: 20
    held_out_mean_pct: 99.00
    ci95_low: 98.39
    ci95_high: 99.39
    best_seed_held_out_pct: 100.00
  - reading: answer
    source: working-reading
    learner: esfq-extended-action-feedback
    delay: 2
    seeds: 20
    held_out_mean_pct: 82.57
    ci95_low: 77.10
    ci95_high: 85.84
    best_seed_held_out_pct: 95.10
  - reading: answer
    source: working-reading
    learner: esfq-extended-action-feedback
    delay: 3
    seeds: 20
    held_out_mean_pct: 11.65
    ci95_low: 10.24
    ci95_high: 14.48
    best_seed_held_out_pct: 25.10
  - reading: answer
    source: working-reading
    learner: esfq-extended-action-feedback
    delay: 4
    seeds: 10
    held_out_mean_pct: 6.15
    ci95_low: 5.43
    ci95_high: 7.09
    best_seed_held_out_pct: 8.20
  - reading: answer
    source: working-reading
    learner: esfq-extended-action-feedback
    delay: 5
    seeds: 10
    held_out_mean_pct: 5.16
    ci95_low: 3.95
    ci95_high: 6.51
    best_seed_held_out_pct: 7.50
  - reading: answer
    source: working-reading
    learner: esfq-extended-action-feedback
    delay: 6
    seeds: 10
    held_out_mean_pct: 4.65
    ci95_low: 3.70
    ci95_high: 7.60
    best_seed_held_out_pct: 7.60
  - reading: answer
    source: working-reading
    learner: esfq-extended-action-feedback
    delay: 7
    seeds: 10
    held_out_mean_pct: 4.12
    ci95_low: 3.70
    ci95_high: 6.60
    best_seed_held_out_pct: 6.60
  - reading: answer
    source: working-reading
    learner: esfq-extended-action-feedback
    delay: 8
    seeds: 10
    held_out_mean_pct: 4.01
    ci95_low: 3.70
    ci95_high: 5.40
    best_seed_held_out_pct: 5.40
  - reading: answer
    source: working-reading
    learner: esfq-extended-action-feedback
    delay: 9
    seeds: 10
    held_out_mean_pct: 4.43
    ci95_low: 3.74
    ci95_high: 6.60
    best_seed_held_out_pct: 6.60
  - reading: answer
    source: working-reading
    learner: esfq-extended-action-feedback
    delay: 10
    seeds: 10
    held_out_mean_pct: 3.96
    ci95_low: 3.70
    ci95_high: 5.90
    best_seed_held_out_pct: 5.90
  - reading: answer
    source: working-reading
    learner: nfq-delay-line
    delay: 0
    seeds: 10
    held_out_mean_pct: 99.09
    ci95_low: 98.31
    ci95_high: 99.56
    best_seed_held_out_pct: 100.00
  - reading: answer
    source: working-reading
    learner: nfq-delay-line
    delay: 1
    seeds: 10
    held_out_mean_pct: 43.63
    ci95_low: 37.29
    ci95_high: 52.19
    best_seed_held_out_pct: 62.50
  - reading: answer
    source: working-reading
    learner: nfq-delay-line
    delay: 2
    seeds: 10
    held_out_mean_pct: 9.56
    ci95_low: 7.09
    ci95_high: 10.83
    best_seed_held_out_pct: 12.80
  - reading: answer
    source: working-reading
    learner: nfq-delay-line
    delay: 3
    seeds: 10
    held_out_mean_pct: 7.93
    ci95_low: 7.55
    ci95_high: 8.55
    best_seed_held_out_pct: 9.20
  - reading: answer
    source: working-reading
    learner: nfq-delay-line
    delay: 4
    seeds: 10
    held_out_mean_pct: 7.06
    ci95_low: 4.20
    ci95_high: 7.59
    best_seed_held_out_pct: 7.90
  - reading: answer
    source: working-reading
    learner: nfq-delay-line
    delay: 5
    seeds: 10
    held_out_mean_pct: 5.15
    ci95_low: 4.00
    ci95_high: 6.62
    best_seed_held_out_pct: 7.50
  - reading: answer
    source: working-reading
    learner: nfq-delay-line
    delay: 6
    seeds: 10
    held_out_mean_pct: 5.16
    ci95_low: 3.98
    ci95_high: 6.86
    best_seed_held_out_pct: 7.50
  - reading: answer
    source: working-reading
    learner: nfq-delay-line
    delay: 7
    seeds: 10
    held_out_mean_pct: 4.43
    ci95_low: 3.76
    ci95_high: 7.00
    best_seed_held_out_pct: 7.00
  - reading: answer
    source: working-reading
    learner: nfq-delay-line
    delay: 8
    seeds: 10
    held_out_mean_pct: 4.32
    ci95_low: 3.74
    ci95_high: 7.10
    best_seed_held_out_pct: 7.10
  - reading: answer
    source: working-reading
    learner: nfq-delay-line
    delay: 9
    seeds: 10
    held_out_mean_pct: 4.23
    ci95_low: 3.70
    ci95_high: 6.50
    best_seed_held_out_pct: 6.50
  - reading: answer
    source: working-reading
    learner: nfq-delay-line
    delay: 10
    seeds: 10
    held_out_mean_pct: 4.18
    ci95_low: 3.72
    ci95_high: 6.30
    best_seed_held_out_pct: 6.30
  - reading: answer
    source: working-reading
    learner: nfq-augmented
    delay: 0
    seeds: 20
    held_out_mean_pct: 99.66
    ci95_low: 99.28
    ci95_high: 99.83
    best_seed_held_out_pct: 100.00
  - reading: answer
    source: working-reading
    learner: nfq-augmented
    delay: 1
    seeds: 20
    held_out_mean_pct: 99.39
    ci95_low: 98.84
    ci95_high: 99.70
    best_seed_held_out_pct: 100.00
  - reading: answer
    source: working-reading
    learner: nfq-augmented
    delay: 2
    seeds: 20
    held_out_mean_pct: 95.14
    ci95_low: 94.20
    ci95_high: 96.13
    best_seed_held_out_pct: 99.30
  - reading: answer
    source: working-reading
    learner: nfq-augmented
    delay: 3
    seeds: 20
    held_out_mean_pct: 70.72
    ci95_low: 68.47
    ci95_high: 72.18
    best_seed_held_out_pct: 74.60
  - reading: answer
    source: working-reading
    learner: nfq-augmented
    delay: 4
    seeds: 10
    held_out_mean_pct: 30.18
    ci95_low: 26.29
    ci95_high: 37.84
    best_seed_held_out_pct: 42.60
  - reading: answer
    source: working-reading
    learner: nfq-augmented
    delay: 5
    seeds: 10
    held_out_mean_pct: 9.53
    ci95_low: 8.45
    ci95_high: 11.60
    best_seed_held_out_pct: 14.30
  - reading: answer
    source: working-reading
    learner: nfq-augmented
    delay: 6
    seeds: 10
    held_out_mean_pct: 6.60
    ci95_low: 3.70
    ci95_high: 7.41
    best_seed_held_out_pct: 7.60
  - reading: answer
    source: working-reading
    learner: nfq-augmented
    delay: 7
    seeds: 10
    held_out_mean_pct: 4.20
    ci95_low: 3.68
    ci95_high: 6.20
    best_seed_held_out_pct: 6.20
  - reading: answer
    source: working-reading
    learner: nfq-augmented
    delay: 8
    seeds: 10
    held_out_mean_pct: 3.87
    ci95_low: 3.67
    ci95_high: 5.10
    best_seed_held_out_pct: 5.10
  - reading: answer
    source: working-reading
    learner: nfq-augmented
    delay: 9
    seeds: 10
    held_out_mean_pct: 3.66
    ci95_low: 3.40
    ci95_high: 3.70
    best_seed_held_out_pct: 3.70
  - reading: answer
    source: working-reading
    learner: nfq-augmented
    delay: 10
    seeds: 10
    held_out_mean_pct: 4.08
    ci95_low: 3.70
    ci95_high: 7.50
    best_seed_held_out_pct: 7.50
  - reading: literal
    source: fig5.8
    learner: esfq
    delay: 0
    seeds: 10
    held_out_mean_pct: 7.43
    ci95_low: 4.55
    ci95_high: 16.68
    best_seed_held_out_pct: 20.30
  - reading: literal
    source: fig5.8
    learner: esfq
    delay: 1
    seeds: 10
    held_out_mean_pct: 5.56
    ci95_low: 4.29
    ci95_high: 7.15
    best_seed_held_out_pct: 9.50
  - reading: literal
    source: fig5.8
    learner: esfq
    delay: 2
    seeds: 10
    held_out_mean_pct: 2.71
    ci95_low: 2.07
    ci95_high: 3.54
    best_seed_held_out_pct: 4.70
  - reading: literal
    source: fig5.8
    learner: esfq
    delay: 3
    seeds: 10
    held_out_mean_pct: 3.08
    ci95_low: 2.51
    ci95_high: 3.61
    best_seed_held_out_pct: 4.00
  - reading: literal
    source: fig5.8
    learner: esfq
    delay: 4
    seeds: 10
    held_out_mean_pct: 1.52
    ci95_low: 1.22
    ci95_high: 2.26
    best_seed_held_out_pct: 3.10
  - reading: literal
    source: fig5.8
    learner: esfq
    delay: 5
    seeds: 10
    held_out_mean_pct: 2.22
    ci95_low: 1.76
    ci95_high: 2.74
    best_seed_held_out_pct: 3.60
  - reading: literal
    source: fig5.8
    learner: esfq
    delay: 6
    seeds: 10
    held_out_mean_pct: 1.36
    ci95_low: 1.23
    ci95_high: 1.85
    best_seed_held_out_pct: 1.90
  - reading: literal
    source: fig5.8
    learner: esfq
    delay: 7
    seeds: 10
    held_out_mean_pct: 1.58
    ci95_low: 1.40
    ci95_high: 1.60
    best_seed_held_out_pct: 1.60
  - reading: literal
    source: fig5.8
    learner: esfq
    delay: 8
    seeds: 10
    held_out_mean_pct: 0.47
    ci95_low: 0.20
    ci95_high: 0.52
    best_seed_held_out_pct: 0.60
  - reading: literal
    source: fig5.8
    learner: esfq
    delay: 9
    seeds: 10
    held_out_mean_pct: 0.37
    ci95_low: 0.25
    ci95_high: 0.64
    best_seed_held_out_pct: 0.90
  - reading: literal
    source: fig5.8
    learner: esfq
    delay: 10
    seeds: 10
    held_out_mean_pct: 0.40
    ci95_low: 0.27
    ci95_high: 0.47
    best_seed_held_out_pct: 0.50
  - reading: literal
    source: fig5.8
    learner: esfq-washout-1
    delay: 0
    seeds: 10
    held_out_mean_pct: 6.54
    ci95_low: 4.46
    ci95_high: 12.77
    best_seed_held_out_pct: 17.00
  - reading: literal
    source: fig5.8
    learner: esfq-washout-1
    delay: 1
    seeds: 10
    held_out_mean_pct: 4.38
    ci95_low: 3.06
    ci95_high: 7.35
    best_seed_held_out_pct: 9.50
  - reading: literal
    source: fig5.8
    learner: esfq-washout-1
    delay: 2
    seeds: 10
    held_out_mean_pct: 3.31
    ci95_low: 2.29
    ci95_high: 4.44
    best_seed_held_out_pct: 5.70
  - reading: literal
    source: fig5.8
    learner: esfq-washout-1
    delay: 3
    seeds: 10
    held_out_mean_pct: 3.09
    ci95_low: 2.15
    ci95_high: 3.69
    best_seed_held_out_pct: 4.30
  - reading: literal
    source: fig5.8
    learner: esfq-washout-1
    delay: 4
    seeds: 10
    held_out_mean_pct: 2.47
    ci95_low: 1.76
    ci95_high: 3.46
    best_seed_held_out_pct: 4.70
  - reading: literal
    source: fig5.8
    learner: esfq-washout-1
    delay: 5
    seeds: 10
    held_out_mean_pct: 2.13
    ci95_low: 1.77
    ci95_high: 2.62
    best_seed_held_out_pct: 3.40
  - reading: literal
    source: fig5.8
    learner: esfq-washout-1
    delay: 6
    seeds: 10
    held_out_mean_pct: 1.50
    ci95_low: 1.24
    ci95_high: 2.50
    best_seed_held_out_pct: 2.50
  - reading: literal
    source: fig5.8
    learner: esfq-washout-1
    delay: 7
    seeds: 10
    held_out_mean_pct: 1.58
    ci95_low: 1.05
    ci95_high: 1.80
    best_seed_held_out_pct: 2.00
  - reading: literal
    source: fig5.8
    learner: esfq-washout-1
    delay: 8
    seeds: 10
    held_out_mean_pct: 0.48
    ci95_low: 0.33
    ci95_high: 0.65
    best_seed_held_out_pct: 0.90
  - reading: literal
    source: fig5.8
    learner: esfq-washout-1
    delay: 9
    seeds: 10
    held_out_mean_pct: 0.34
    ci95_low: 0.25
    ci95_high: 0.53
    best_seed_held_out_pct: 0.70
  - reading: literal
    source: fig5.8
    learner: esfq-washout-1
    delay: 10
    seeds: 10
    held_out_mean_pct: 0.30
    ci95_low: 0.21
    ci95_high: 0.43
    best_seed_held_out_pct: 0.50
  - reading: literal
    source: fig5.8
    learner: esfq-action-feedback
    delay: 0
    seeds: 10
    held_out_mean_pct: 8.31
    ci95_low: 5.20
    ci95_high: 18.87
    best_seed_held_out_pct: 20.40
  - reading: literal
    source: fig5.8
    learner: esfq-action-feedback
    delay: 1
    seeds: 10
    held_out_mean_pct: 5.24
    ci95_low: 3.30
    ci95_high: 10.83
    best_seed_held_out_pct: 14.00
  - reading: literal
    source: fig5.8
    learner: esfq-action-feedback
    delay: 2
    seeds: 10
    held_out_mean_pct: 3.61
    ci95_low: 2.56
    ci95_high: 5.37
    best_seed_held_out_pct: 6.90
  - reading: literal
    source: fig5.8
    learner: esfq-action-feedback
    delay: 3
    seeds: 10
    held_out_mean_pct: 3.23
    ci95_low: 2.04
    ci95_high: 4.00
    best_seed_held_out_pct: 4.80
  - reading: literal
    source: fig5.8
    learner: esfq-action-feedback
    delay: 4
    seeds: 10
    held_out_mean_pct: 2.40
    ci95_low: 1.63
    ci95_high: 3.41
    best_seed_held_out_pct: 4.70
  - reading: literal
    source: fig5.8
    learner: esfq-action-feedback
    delay: 5
    seeds: 10
    held_out_mean_pct: 2.29
    ci95_low: 2.03
    ci95_high: 2.57
    best_seed_held_out_pct: 3.00
  - reading: literal
    source: fig5.8
    learner: esfq-action-feedback
    delay: 6
    seeds: 10
    held_out_mean_pct: 1.27
    ci95_low: 1.19
    ci95_high: 1.47
    best_seed_held_out_pct: 1.60
  - reading: literal
    source: fig5.8
    learner: esfq-action-feedback
    delay: 7
    seeds: 10
    held_out_mean_pct: 1.73
    ci95_low: 1.59
    ci95_high: 2.20
    best_seed_held_out_pct: 2.20
  - reading: literal
    source: fig5.8
    learner: esfq-action-feedback
    delay: 8
    seeds: 10
    held_out_mean_pct: 0.50
    ci95_low: 0.39
    ci95_high: 0.64
    best_seed_held_out_pct: 0.90
  - reading: literal
    source: fig5.8
    learner: esfq-action-feedback
    delay: 9
    seeds: 10
    held_out_mean_pct: 0.27
    ci95_low: 0.21
    ci95_high: 0.47
    best_seed_held_out_pct: 0.50
  - reading: literal
    source: fig5.8
    learner: esfq-action-feedback
    delay: 10
    seeds: 10
    held_out_mean_pct: 0.35
    ci95_low: 0.22
    ci95_high: 0.44
    best_seed_held_out_pct: 0.50
  - reading: literal
    source: fig5.8
    learner: esfq-extended-action-feedback
    delay: 0
    seeds: 10
    held_out_mean_pct: 43.20
    ci95_low: 29.69
    ci95_high: 64.96
    best_seed_held_out_pct: 84.90
  - reading: literal
    source: fig5.8
    learner: esfq-extended-action-feedback
    delay: 1
    seeds: 10
    held_out_mean_pct: 38.02
    ci95_low: 19.53
    ci95_high: 73.81
    best_seed_held_out_pct: 94.40
  - reading: literal
    source: fig5.8
    learner: esfq-extended-action-feedback
    delay: 2
    seeds: 10
    held_out_mean_pct: 9.83
    ci95_low: 5.62
    ci95_high: 20.37
    best_seed_held_out_pct: 22.70
  - reading: literal
    source: fig5.8
    learner: esfq-extended-action-feedback
    delay: 3
    seeds: 10
    held_out_mean_pct: 4.60
    ci95_low: 3.95
    ci95_high: 5.45
    best_seed_held_out_pct: 6.30
  - reading: literal
    source: fig5.8
    learner: esfq-extended-action-feedback
    delay: 4
    seeds: 10
    held_out_mean_pct: 2.55
    ci95_low: 2.14
    ci95_high: 2.94
    best_seed_held_out_pct: 3.50
  - reading: literal
    source: fig5.8
    learner: esfq-extended-action-feedback
    delay: 5
    seeds: 10
    held_out_mean_pct: 2.78
    ci95_low: 2.09
    ci95_high: 3.40
    best_seed_held_out_pct: 4.30
  - reading: literal
    source: fig5.8
    learner: esfq-extended-action-feedback
    delay: 6
    seeds: 10
    held_out_mean_pct: 1.80
    ci95_low: 1.51
    ci95_high: 2.31
    best_seed_held_out_pct: 2.90
  - reading: literal
    source: fig5.8
    learner: esfq-extended-action-feedback
    delay: 7
    seeds: 10
    held_out_mean_pct: 1.61
    ci95_low: 1.43
    ci95_high: 1.79
    best_seed_held_out_pct: 2.10
  - reading: literal
    source: fig5.8
    learner: esfq-extended-action-feedback
    delay: 8
    seeds: 10
    held_out_mean_pct: 0.91
    ci95_low: 0.68
    ci95_high: 1.21
    best_seed_held_out_pct: 1.60
  - reading: literal
    source: fig5.8
    learner: esfq-extended-action-feedback
    delay: 9
    seeds: 10
    held_out_mean_pct: 0.37
    ci95_low: 0.21
    ci95_high: 0.63
    best_seed_held_out_pct: 0.90
  - reading: literal
    source: fig5.8
    learner: esfq-extended-action-feedback
    delay: 10
    seeds: 10
    held_out_mean_pct: 0.32
    ci95_low: 0.21
    ci95_high: 0.46
    best_seed_held_out_pct: 0.60
  - reading: literal
    source: fig5.8
    learner: nfq-delay-line
    delay: 0
    seeds: 10
    held_out_mean_pct: 58.47
    ci95_low: 24.73
    ci95_high: 81.46
    best_seed_held_out_pct: 92.90
  - reading: literal
    source: fig5.8
    learner: nfq-delay-line
    delay: 1
    seeds: 10
    held_out_mean_pct: 5.77
    ci95_low: 4.99
    ci95_high: 6.70
    best_seed_held_out_pct: 7.70
  - reading: literal
    source: fig5.8
    learner: nfq-delay-line
    delay: 2
    seeds: 10
    held_out_mean_pct: 3.45
    ci95_low: 2.73
    ci95_high: 4.51
    best_seed_held_out_pct: 5.40
  - reading: literal
    source: fig5.8
    learner: nfq-delay-line
    delay: 3
    seeds: 10
    held_out_mean_pct: 3.50
    ci95_low: 2.58
    ci95_high: 4.29
    best_seed_held_out_pct: 5.20
  - reading: literal
    source: fig5.8
    learner: nfq-delay-line
    delay: 4
    seeds: 10
    held_out_mean_pct: 2.61
    ci95_low: 2.20
    ci95_high: 3.02
    best_seed_held_out_pct: 3.50
  - reading: literal
    source: fig5.8
    learner: nfq-delay-line
    delay: 5
    seeds: 10
    held_out_mean_pct: 2.24
    ci95_low: 1.65
    ci95_high: 3.19
    best_seed_held_out_pct: 4.10
  - reading: literal
    source: fig5.8
    learner: nfq-delay-line
    delay: 6
    seeds: 10
    held_out_mean_pct: 1.69
    ci95_low: 1.42
    ci95_high: 1.90
    best_seed_held_out_pct: 2.20
  - reading: literal
    source: fig5.8
    learner: nfq-delay-line
    delay: 7
    seeds: 10
    held_out_mean_pct: 1.69
    ci95_low: 1.50
    ci95_high: 1.94
    best_seed_held_out_pct: 2.30
  - reading: literal
    source: fig5.8
    learner: nfq-delay-line
    delay: 8
    seeds: 10
    held_out_mean_pct: 0.68
    ci95_low: 0.37
    ci95_high: 0.86
    best_seed_held_out_pct: 1.00
  - reading: literal
    source: fig5.8
    learner: nfq-delay-line
    delay: 9
    seeds: 10
    held_out_mean_pct: 0.60
    ci95_low: 0.36
    ci95_high: 0.91
    best_seed_held_out_pct: 1.30
  - reading: literal
    source: fig5.8
    learner: nfq-delay-line
    delay: 10
    seeds: 10
    held_out_mean_pct: 0.39
    ci95_low: 0.23
    ci95_high: 0.53
    best_seed_held_out_pct: 0.70
  - reading: literal
    source: fig5.8
    learner: nfq-augmented
    delay: 0
    seeds: 10
    held_out_mean_pct: 57.33
    ci95_low: 29.07
    ci95_high: 84.68
    best_seed_held_out_pct: 99.90
  - reading: literal
    source: fig5.8
    learner: nfq-augmented
    delay: 1
    seeds: 10
    held_out_mean_pct: 21.98
    ci95_low: 11.45
    ci95_high: 51.41
    best_seed_held_out_pct: 59.80
  - reading: literal
    source: fig5.8
    learner: nfq-augmented
    delay: 2
    seeds: 10
    held_out_mean_pct: 24.99
    ci95_low: 10.47
    ci95_high: 77.40
    best_seed_held_out_pct: 77.40
  - reading: literal
    source: fig5.8
    learner: nfq-augmented
    delay: 3
    seeds: 10
    held_out_mean_pct: 9.43
    ci95_low: 3.75
    ci95_high: 46.00
    best_seed_held_out_pct: 46.00
  - reading: literal
    source: fig5.8
    learner: nfq-augmented
    delay: 4
    seeds: 10
    held_out_mean_pct: 5.53
    ci95_low: 3.86
    ci95_high: 9.36
    best_seed_held_out_pct: 9.90
  - reading: literal
    source: fig5.8
    learner: nfq-augmented
    delay: 5
    seeds: 10
    held_out_mean_pct: 2.44
    ci95_low: 2.00
    ci95_high: 3.13
    best_seed_held_out_pct: 3.90
  - reading: literal
    source: fig5.8
    learner: nfq-augmented
    delay: 6
    seeds: 10
    held_out_mean_pct: 1.71
    ci95_low: 1.45
    ci95_high: 2.39
    best_seed_held_out_pct: 2.70
  - reading: literal
    source: fig5.8
    learner: nfq-augmented
    delay: 7
    seeds: 10
    held_out_mean_pct: 1.56
    ci95_low: 1.40
    ci95_high: 1.78
    best_seed_held_out_pct: 2.10
  - reading: literal
    source: fig5.8
    learner: nfq-augmented
    delay: 8
    seeds: 10
    held_out_mean_pct: 0.67
    ci95_low: 0.48
    ci95_high: 1.23
    best_seed_held_out_pct: 1.60
  - reading: literal
    source: fig5.8
    learner: nfq-augmented
    delay: 9
    seeds: 10
    held_out_mean_pct: 0.42
    ci95_low: 0.32
    ci95_high: 0.53
    best_seed_held_out_pct: 0.70
  - reading: literal
    source: fig5.8
    learner: nfq-augmented
    delay: 10
    seeds: 10
    held_out_mean_pct: 0.32
    ci95_low: 0.22
    ci95_high: 0.41
    best_seed_held_out_pct: 0.50
headline_bounds:
  - reading: answer
    source: working-reading
    delay: 0
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    floor_held_out_pct: 3.90
  - reading: answer
    source: working-reading
    delay: 1
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    floor_held_out_pct: 3.90
  - reading: answer
    source: working-reading
    delay: 2
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    floor_held_out_pct: 3.90
  - reading: answer
    source: working-reading
    delay: 3
    reachable_pct: 100.00
    oracle_beam_pct: 72.00
    floor_held_out_pct: 4.20
  - reading: answer
    source: working-reading
    delay: 4
    reachable_pct: 100.00
    oracle_beam_pct: 47.00
    floor_held_out_pct: 3.90
  - reading: answer
    source: working-reading
    delay: 5
    reachable_pct: 99.00
    oracle_beam_pct: 26.00
    floor_held_out_pct: 4.00
  - reading: answer
    source: working-reading
    delay: 6
    reachable_pct: 72.00
    oracle_beam_pct: 16.00
    floor_held_out_pct: 4.00
  - reading: answer
    source: working-reading
    delay: 7
    reachable_pct: 47.00
    oracle_beam_pct: 7.00
    floor_held_out_pct: 4.00
  - reading: answer
    source: working-reading
    delay: 8
    reachable_pct: 26.00
    oracle_beam_pct: 7.00
    floor_held_out_pct: 4.00
  - reading: answer
    source: working-reading
    delay: 9
    reachable_pct: 16.00
    oracle_beam_pct: 7.00
    floor_held_out_pct: 4.00
  - reading: answer
    source: working-reading
    delay: 10
    reachable_pct: 7.00
    oracle_beam_pct: 7.00
    floor_held_out_pct: 4.00
  - reading: literal
    source: fig5.8
    delay: 0
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    floor_held_out_pct: 3.90
  - reading: literal
    source: fig5.8
    delay: 1
    reachable_pct: 100.00
    oracle_beam_pct: 99.00
    floor_held_out_pct: 2.80
  - reading: literal
    source: fig5.8
    delay: 2
    reachable_pct: 100.00
    oracle_beam_pct: 90.00
    floor_held_out_pct: 3.20
  - reading: literal
    source: fig5.8
    delay: 3
    reachable_pct: 100.00
    oracle_beam_pct: 74.00
    floor_held_out_pct: 3.40
  - reading: literal
    source: fig5.8
    delay: 4
    reachable_pct: 100.00
    oracle_beam_pct: 59.00
    floor_held_out_pct: 1.70
  - reading: literal
    source: fig5.8
    delay: 5
    reachable_pct: 96.00
    oracle_beam_pct: 49.00
    floor_held_out_pct: 2.20
  - reading: literal
    source: fig5.8
    delay: 6
    reachable_pct: 86.00
    oracle_beam_pct: 41.00
    floor_held_out_pct: 1.20
  - reading: literal
    source: fig5.8
    delay: 7
    reachable_pct: 70.00
    oracle_beam_pct: 34.00
    floor_held_out_pct: 1.60
  - reading: literal
    source: fig5.8
    delay: 8
    reachable_pct: 58.00
    oracle_beam_pct: 28.00
    floor_held_out_pct: 0.50
  - reading: literal
    source: fig5.8
    delay: 9
    reachable_pct: 49.00
    oracle_beam_pct: 21.00
    floor_held_out_pct: 0.70
  - reading: literal
    source: fig5.8
    delay: 10
    reachable_pct: 43.00
    oracle_beam_pct: 17.00
    floor_held_out_pct: 0.50
