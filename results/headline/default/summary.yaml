# headline (default profile): the numbers its figure shows; floats to 2 decimals
target: headline
profile: default
headline:
  - reading: answer
    source: working-reading
    learner: esfq
    delay: 1
    seeds: 2
    held_out_mean_pct: 9.95
    ci95_low: 3.70
    ci95_high: 16.20
    best_seed_held_out_pct: 16.20
  - reading: answer
    source: working-reading
    learner: esfq
    delay: 3
    seeds: 2
    held_out_mean_pct: 4.80
    ci95_low: 3.70
    ci95_high: 5.90
    best_seed_held_out_pct: 5.90
  - reading: answer
    source: working-reading
    learner: esfq
    delay: 5
    seeds: 2
    held_out_mean_pct: 3.70
    ci95_low: 3.70
    ci95_high: 3.70
    best_seed_held_out_pct: 3.70
  - reading: answer
    source: working-reading
    learner: esfq
    delay: 10
    seeds: 2
    held_out_mean_pct: 3.70
    ci95_low: 3.70
    ci95_high: 3.70
    best_seed_held_out_pct: 3.70
  - reading: answer
    source: working-reading
    learner: esfq-washout-1
    delay: 1
    seeds: 2
    held_out_mean_pct: 16.45
    ci95_low: 6.70
    ci95_high: 26.20
    best_seed_held_out_pct: 26.20
  - reading: answer
    source: working-reading
    learner: esfq-washout-1
    delay: 3
    seeds: 2
    held_out_mean_pct: 5.35
    ci95_low: 3.80
    ci95_high: 6.90
    best_seed_held_out_pct: 6.90
  - reading: answer
    source: working-reading
    learner: esfq-washout-1
    delay: 5
    seeds: 2
    held_out_mean_pct: 6.95
    ci95_low: 6.20
    ci95_high: 7.70
    best_seed_held_out_pct: 7.70
  - reading: answer
    source: working-reading
    learner: esfq-washout-1
    delay: 10
    seeds: 2
    held_out_mean_pct: 3.70
    ci95_low: 3.70
    ci95_high: 3.70
    best_seed_held_out_pct: 3.70
  - reading: answer
    source: working-reading
    learner: esfq-action-feedback
    delay: 1
    seeds: 2
    held_out_mean_pct: 33.80
    ci95_low: 7.80
    ci95_high: 59.80
    best_seed_held_out_pct: 59.80
  - reading: answer
    source: working-reading
    learner: esfq-action-feedback
    delay: 3
    seeds: 2
    held_out_mean_pct: 8.80
    ci95_low: 8.40
    ci95_high: 9.20
    best_seed_held_out_pct: 9.20
  - reading: answer
    source: working-reading
    learner: esfq-action-feedback
    delay: 5
    seeds: 2
    held_out_mean_pct: 4.15
    ci95_low: 3.70
    ci95_high: 4.60
    best_seed_held_out_pct: 4.60
  - reading: answer
    source: working-reading
    learner: esfq-action-feedback
    delay: 10
    seeds: 2
    held_out_mean_pct: 3.70
    ci95_low: 3.70
    ci95_high: 3.70
    best_seed_held_out_pct: 3.70
  - reading: answer
    source: working-reading
    learner: nfq-delay-line
    delay: 1
    seeds: 2
    held_out_mean_pct: 45.50
    ci95_low: 44.80
    ci95_high: 46.20
    best_seed_held_out_pct: 46.20
  - reading: answer
    source: working-reading
    learner: nfq-delay-line
    delay: 3
    seeds: 2
    held_out_mean_pct: 7.35
    ci95_low: 7.00
    ci95_high: 7.70
    best_seed_held_out_pct: 7.70
  - reading: answer
    source: working-reading
    learner: nfq-delay-line
    delay: 5
    seeds: 2
    held_out_mean_pct: 5.60
    ci95_low: 3.70
    ci95_high: 7.50
    best_seed_held_out_pct: 7.50
  - reading: answer
    source: working-reading
    learner: nfq-delay-line
    delay: 10
    seeds: 2
    held_out_mean_pct: 4.20
    ci95_low: 3.70
    ci95_high: 4.70
    best_seed_held_out_pct: 4.70
  - reading: answer
    source: working-reading
    learner: nfq-augmented
    delay: 1
    seeds: 2
    held_out_mean_pct: 99.55
    ci95_low: 99.10
    ci95_high: 100.00
    best_seed_held_out_pct: 100.00
  - reading: answer
    source: working-reading
    learner: nfq-augmented
    delay: 3
    seeds: 2
    held_out_mean_pct: 70.05
    ci95_low: 68.10
    ci95_high: 72.00
    best_seed_held_out_pct: 72.00
  - reading: answer
    source: working-reading
    learner: nfq-augmented
    delay: 5
    seeds: 2
    held_out_mean_pct: 9.30
    ci95_low: 8.90
    ci95_high: 9.70
    best_seed_held_out_pct: 9.70
  - reading: answer
    source: working-reading
    learner: nfq-augmented
    delay: 10
    seeds: 2
    held_out_mean_pct: 3.70
    ci95_low: 3.70
    ci95_high: 3.70
    best_seed_held_out_pct: 3.70
  - reading: literal
    source: fig5.8
    learner: esfq
    delay: 1
    seeds: 2
    held_out_mean_pct: 6.60
    ci95_low: 5.60
    ci95_high: 7.60
    best_seed_held_out_pct: 7.60
  - reading: literal
    source: fig5.8
    learner: esfq
    delay: 3
    seeds: 2
    held_out_mean_pct: 3.85
    ci95_low: 3.70
    ci95_high: 4.00
    best_seed_held_out_pct: 4.00
  - reading: literal
    source: fig5.8
    learner: esfq
    delay: 5
    seeds: 2
    held_out_mean_pct: 1.75
    ci95_low: 1.30
    ci95_high: 2.20
    best_seed_held_out_pct: 2.20
  - reading: literal
    source: fig5.8
    learner: esfq
    delay: 10
    seeds: 2
    held_out_mean_pct: 0.35
    ci95_low: 0.20
    ci95_high: 0.50
    best_seed_held_out_pct: 0.50
  - reading: literal
    source: fig5.8
    learner: esfq-washout-1
    delay: 1
    seeds: 2
    held_out_mean_pct: 2.40
    ci95_low: 2.10
    ci95_high: 2.70
    best_seed_held_out_pct: 2.70
  - reading: literal
    source: fig5.8
    learner: esfq-washout-1
    delay: 3
    seeds: 2
    held_out_mean_pct: 3.35
    ci95_low: 2.80
    ci95_high: 3.90
    best_seed_held_out_pct: 3.90
  - reading: literal
    source: fig5.8
    learner: esfq-washout-1
    delay: 5
    seeds: 2
    held_out_mean_pct: 2.05
    ci95_low: 1.80
    ci95_high: 2.30
    best_seed_held_out_pct: 2.30
  - reading: literal
    source: fig5.8
    learner: esfq-washout-1
    delay: 10
    seeds: 2
    held_out_mean_pct: 0.30
    ci95_low: 0.30
    ci95_high: 0.30
    best_seed_held_out_pct: 0.30
  - reading: literal
    source: fig5.8
    learner: esfq-action-feedback
    delay: 1
    seeds: 2
    held_out_mean_pct: 2.90
    ci95_low: 2.10
    ci95_high: 3.70
    best_seed_held_out_pct: 3.70
  - reading: literal
    source: fig5.8
    learner: esfq-action-feedback
    delay: 3
    seeds: 2
    held_out_mean_pct: 3.00
    ci95_low: 1.20
    ci95_high: 4.80
    best_seed_held_out_pct: 4.80
  - reading: literal
    source: fig5.8
    learner: esfq-action-feedback
    delay: 5
    seeds: 2
    held_out_mean_pct: 2.20
    ci95_low: 2.20
    ci95_high: 2.20
    best_seed_held_out_pct: 2.20
  - reading: literal
    source: fig5.8
    learner: esfq-action-feedback
    delay: 10
    seeds: 2
    held_out_mean_pct: 0.50
    ci95_low: 0.50
    ci95_high: 0.50
    best_seed_held_out_pct: 0.50
  - reading: literal
    source: fig5.8
    learner: nfq-delay-line
    delay: 1
    seeds: 2
    held_out_mean_pct: 5.45
    ci95_low: 5.10
    ci95_high: 5.80
    best_seed_held_out_pct: 5.80
  - reading: literal
    source: fig5.8
    learner: nfq-delay-line
    delay: 3
    seeds: 2
    held_out_mean_pct: 3.00
    ci95_low: 2.10
    ci95_high: 3.90
    best_seed_held_out_pct: 3.90
  - reading: literal
    source: fig5.8
    learner: nfq-delay-line
    delay: 5
    seeds: 2
    held_out_mean_pct: 2.70
    ci95_low: 1.30
    ci95_high: 4.10
    best_seed_held_out_pct: 4.10
  - reading: literal
    source: fig5.8
    learner: nfq-delay-line
    delay: 10
    seeds: 2
    held_out_mean_pct: 0.30
    ci95_low: 0.30
    ci95_high: 0.30
    best_seed_held_out_pct: 0.30
  - reading: literal
    source: fig5.8
    learner: nfq-augmented
    delay: 1
    seeds: 2
    held_out_mean_pct: 38.35
    ci95_low: 16.90
    ci95_high: 59.80
    best_seed_held_out_pct: 59.80
  - reading: literal
    source: fig5.8
    learner: nfq-augmented
    delay: 3
    seeds: 2
    held_out_mean_pct: 4.15
    ci95_low: 3.50
    ci95_high: 4.80
    best_seed_held_out_pct: 4.80
  - reading: literal
    source: fig5.8
    learner: nfq-augmented
    delay: 5
    seeds: 2
    held_out_mean_pct: 2.30
    ci95_low: 2.20
    ci95_high: 2.40
    best_seed_held_out_pct: 2.40
  - reading: literal
    source: fig5.8
    learner: nfq-augmented
    delay: 10
    seeds: 2
    held_out_mean_pct: 0.45
    ci95_low: 0.40
    ci95_high: 0.50
    best_seed_held_out_pct: 0.50
headline_bounds:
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
