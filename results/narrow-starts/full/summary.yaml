# narrow-starts (full profile): the numbers its figure shows; floats to 2 decimals
target: narrow-starts
profile: full
upper_bound:
  - delay: 1
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 2
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 3
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 4
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 5
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 6
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 7
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 8
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 9
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 10
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 11
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 12
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 13
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 14
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 15
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 16
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 17
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 18
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 19
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 20
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 21
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 22
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 23
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 24
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 100.00
  - delay: 25
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 98.00
  - delay: 26
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 100.00
    oracle_bang_bang_pct: 92.00
  - delay: 27
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 99.00
    oracle_bang_bang_pct: 75.00
  - delay: 28
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 87.00
    oracle_bang_bang_pct: 62.00
  - delay: 29
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 70.00
    oracle_bang_bang_pct: 53.00
  - delay: 30
    plant: cartpole
    reachable_pct: 100.00
    oracle_beam_pct: 58.00
    oracle_bang_bang_pct: 41.00
bootstrap_means:
  - learner: esfq
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 0.10
    ci95_low: 0.00
    ci95_high: 0.30
  - learner: esfq
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 0.70
    ci95_low: 0.40
    ci95_high: 1.00
  - learner: esfq
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 0.50
    ci95_low: 0.20
    ci95_high: 0.80
  - learner: esfq
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 0.80
    ci95_low: 0.50
    ci95_high: 1.00
  - learner: esfq
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 11.70
    ci95_low: 8.00
    ci95_high: 15.30
  - learner: esfq
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 8.30
    ci95_low: 5.90
    ci95_high: 10.60
  - learner: esfq
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 9.30
    ci95_low: 7.90
    ci95_high: 10.30
  - learner: esfq
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 8.50
    ci95_low: 7.10
    ci95_high: 9.80
  - learner: esfq
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 10.90
    ci95_low: 9.70
    ci95_high: 12.40
  - learner: esfq
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 9.40
    ci95_low: 5.90
    ci95_high: 13.60
  - learner: esfq
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 8.70
    ci95_low: 7.50
    ci95_high: 9.80
  - learner: esfq
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 5.30
    ci95_high: 8.60
  - learner: esfq
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 7.80
    ci95_low: 6.00
    ci95_high: 9.60
  - learner: esfq
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 11.00
    ci95_low: 9.20
    ci95_high: 12.80
  - learner: esfq
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 9.70
    ci95_low: 7.80
    ci95_high: 11.30
  - learner: esfq
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 10.90
    ci95_low: 9.30
    ci95_high: 12.20
  - learner: esfq
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 12.00
    ci95_low: 11.00
    ci95_high: 13.20
  - learner: esfq
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 10.70
    ci95_low: 9.10
    ci95_high: 12.20
  - learner: esfq
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 13.20
    ci95_low: 12.00
    ci95_high: 14.00
  - learner: esfq
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 11.00
    ci95_low: 9.40
    ci95_high: 12.30
  - learner: esfq
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 11.30
    ci95_low: 9.90
    ci95_high: 12.40
  - learner: esfq
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 10.80
    ci95_low: 10.10
    ci95_high: 11.50
  - learner: esfq
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 9.20
    ci95_low: 8.30
    ci95_high: 10.10
  - learner: esfq
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 7.50
    ci95_low: 6.40
    ci95_high: 8.50
  - learner: esfq
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 7.60
    ci95_low: 6.80
    ci95_high: 8.40
  - learner: esfq
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 6.40
    ci95_low: 5.70
    ci95_high: 7.00
  - learner: esfq
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 6.60
    ci95_low: 5.90
    ci95_high: 7.10
  - learner: esfq
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 6.40
    ci95_low: 6.00
    ci95_high: 6.90
  - learner: esfq
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 4.80
    ci95_low: 4.20
    ci95_high: 5.50
  - learner: esfq
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 4.30
    ci95_low: 3.50
    ci95_high: 5.00
  - learner: esfq-action-feedback
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 14.40
    ci95_low: 10.20
    ci95_high: 19.20
  - learner: esfq-action-feedback
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 21.30
    ci95_low: 15.80
    ci95_high: 27.90
  - learner: esfq-action-feedback
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 11.90
    ci95_low: 8.50
    ci95_high: 14.80
  - learner: esfq-action-feedback
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 14.40
    ci95_low: 9.70
    ci95_high: 18.70
  - learner: esfq-action-feedback
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 11.40
    ci95_low: 8.70
    ci95_high: 14.30
  - learner: esfq-action-feedback
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 9.40
    ci95_low: 6.20
    ci95_high: 12.80
  - learner: esfq-action-feedback
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 10.20
    ci95_low: 6.80
    ci95_high: 13.70
  - learner: esfq-action-feedback
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 9.40
    ci95_low: 7.10
    ci95_high: 11.80
  - learner: esfq-action-feedback
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 11.70
    ci95_low: 9.00
    ci95_high: 14.70
  - learner: esfq-action-feedback
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 8.60
    ci95_low: 5.90
    ci95_high: 11.20
  - learner: esfq-action-feedback
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 8.80
    ci95_low: 6.40
    ci95_high: 11.40
  - learner: esfq-action-feedback
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 9.70
    ci95_low: 8.50
    ci95_high: 10.80
  - learner: esfq-action-feedback
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 8.60
    ci95_low: 6.00
    ci95_high: 11.40
  - learner: esfq-action-feedback
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 10.20
    ci95_low: 7.20
    ci95_high: 12.80
  - learner: esfq-action-feedback
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 11.10
    ci95_low: 9.40
    ci95_high: 12.60
  - learner: esfq-action-feedback
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 11.20
    ci95_low: 10.10
    ci95_high: 12.40
  - learner: esfq-action-feedback
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 11.80
    ci95_low: 11.00
    ci95_high: 12.70
  - learner: esfq-action-feedback
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 11.80
    ci95_low: 11.00
    ci95_high: 12.90
  - learner: esfq-action-feedback
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 11.80
    ci95_low: 10.50
    ci95_high: 13.00
  - learner: esfq-action-feedback
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 10.50
    ci95_low: 9.30
    ci95_high: 11.60
  - learner: esfq-action-feedback
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 12.30
    ci95_low: 11.40
    ci95_high: 13.30
  - learner: esfq-action-feedback
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 10.90
    ci95_low: 10.10
    ci95_high: 11.80
  - learner: esfq-action-feedback
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 9.10
    ci95_low: 7.90
    ci95_high: 10.30
  - learner: esfq-action-feedback
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 7.50
    ci95_low: 6.20
    ci95_high: 8.90
  - learner: esfq-action-feedback
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 6.70
    ci95_low: 5.90
    ci95_high: 7.40
  - learner: esfq-action-feedback
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 6.90
    ci95_low: 6.40
    ci95_high: 7.40
  - learner: esfq-action-feedback
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 6.70
    ci95_low: 6.00
    ci95_high: 7.50
  - learner: esfq-action-feedback
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 6.60
    ci95_low: 5.60
    ci95_high: 7.60
  - learner: esfq-action-feedback
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 4.10
    ci95_low: 3.40
    ci95_high: 4.80
  - learner: esfq-action-feedback
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 4.10
    ci95_low: 3.50
    ci95_high: 4.60
  - learner: esfq-washout-1
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 11.90
    ci95_low: 7.80
    ci95_high: 16.70
  - learner: esfq-washout-1
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 9.60
    ci95_low: 6.40
    ci95_high: 12.50
  - learner: esfq-washout-1
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 13.50
    ci95_low: 11.20
    ci95_high: 16.10
  - learner: esfq-washout-1
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 11.60
    ci95_low: 8.30
    ci95_high: 14.10
  - learner: esfq-washout-1
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 11.90
    ci95_low: 9.60
    ci95_high: 13.90
  - learner: esfq-washout-1
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 9.00
    ci95_low: 5.60
    ci95_high: 12.10
  - learner: esfq-washout-1
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 8.60
    ci95_low: 6.20
    ci95_high: 10.30
  - learner: esfq-washout-1
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 6.70
    ci95_low: 4.30
    ci95_high: 8.90
  - learner: esfq-washout-1
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 8.90
    ci95_low: 7.00
    ci95_high: 10.60
  - learner: esfq-washout-1
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 7.90
    ci95_low: 5.60
    ci95_high: 10.00
  - learner: esfq-washout-1
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 9.50
    ci95_low: 8.10
    ci95_high: 10.50
  - learner: esfq-washout-1
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 8.30
    ci95_low: 7.60
    ci95_high: 8.90
  - learner: esfq-washout-1
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 9.90
    ci95_low: 8.50
    ci95_high: 11.30
  - learner: esfq-washout-1
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 9.10
    ci95_low: 7.00
    ci95_high: 11.00
  - learner: esfq-washout-1
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 11.00
    ci95_low: 8.70
    ci95_high: 12.90
  - learner: esfq-washout-1
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 10.20
    ci95_low: 8.60
    ci95_high: 11.60
  - learner: esfq-washout-1
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 11.30
    ci95_low: 10.40
    ci95_high: 12.00
  - learner: esfq-washout-1
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 11.50
    ci95_low: 10.50
    ci95_high: 12.50
  - learner: esfq-washout-1
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 12.10
    ci95_low: 9.60
    ci95_high: 14.00
  - learner: esfq-washout-1
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 11.40
    ci95_low: 9.70
    ci95_high: 12.80
  - learner: esfq-washout-1
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 11.70
    ci95_low: 10.60
    ci95_high: 12.70
  - learner: esfq-washout-1
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 9.10
    ci95_low: 7.70
    ci95_high: 10.40
  - learner: esfq-washout-1
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 9.60
    ci95_low: 8.60
    ci95_high: 10.40
  - learner: esfq-washout-1
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 9.20
    ci95_low: 8.00
    ci95_high: 10.50
  - learner: esfq-washout-1
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 7.80
    ci95_low: 6.80
    ci95_high: 8.80
  - learner: esfq-washout-1
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 7.20
    ci95_low: 6.70
    ci95_high: 7.70
  - learner: esfq-washout-1
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 6.80
    ci95_low: 6.10
    ci95_high: 7.40
  - learner: esfq-washout-1
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 6.50
    ci95_high: 7.50
  - learner: esfq-washout-1
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 4.70
    ci95_low: 4.30
    ci95_high: 5.10
  - learner: esfq-washout-1
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 4.40
    ci95_low: 3.30
    ci95_high: 5.30
  - learner: nfq-augmented
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 47.60
    ci95_low: 32.90
    ci95_high: 64.70
  - learner: nfq-augmented
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 36.30
    ci95_low: 23.60
    ci95_high: 52.10
  - learner: nfq-augmented
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 31.70
    ci95_low: 22.70
    ci95_high: 41.20
  - learner: nfq-augmented
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 30.20
    ci95_low: 18.50
    ci95_high: 46.30
  - learner: nfq-augmented
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 22.00
    ci95_low: 15.40
    ci95_high: 29.60
  - learner: nfq-augmented
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 15.00
    ci95_low: 12.70
    ci95_high: 17.20
  - learner: nfq-augmented
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 15.10
    ci95_low: 11.40
    ci95_high: 19.30
  - learner: nfq-augmented
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 14.40
    ci95_low: 11.50
    ci95_high: 18.20
  - learner: nfq-augmented
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 19.70
    ci95_low: 13.40
    ci95_high: 28.50
  - learner: nfq-augmented
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 18.40
    ci95_low: 12.80
    ci95_high: 25.80
  - learner: nfq-augmented
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 16.50
    ci95_low: 12.70
    ci95_high: 21.70
  - learner: nfq-augmented
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 14.80
    ci95_low: 11.30
    ci95_high: 19.20
  - learner: nfq-augmented
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 13.70
    ci95_low: 11.80
    ci95_high: 16.00
  - learner: nfq-augmented
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 12.60
    ci95_low: 10.80
    ci95_high: 14.60
  - learner: nfq-augmented
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 12.30
    ci95_low: 11.30
    ci95_high: 13.40
  - learner: nfq-augmented
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 12.50
    ci95_low: 11.00
    ci95_high: 14.10
  - learner: nfq-augmented
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 12.60
    ci95_low: 11.50
    ci95_high: 13.60
  - learner: nfq-augmented
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 12.20
    ci95_low: 11.80
    ci95_high: 12.60
  - learner: nfq-augmented
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 13.00
    ci95_low: 12.20
    ci95_high: 13.60
  - learner: nfq-augmented
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 13.80
    ci95_low: 12.60
    ci95_high: 15.20
  - learner: nfq-augmented
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 14.00
    ci95_low: 13.00
    ci95_high: 15.20
  - learner: nfq-augmented
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 14.70
    ci95_low: 13.40
    ci95_high: 15.90
  - learner: nfq-augmented
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 12.40
    ci95_low: 11.10
    ci95_high: 13.70
  - learner: nfq-augmented
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 10.70
    ci95_low: 9.50
    ci95_high: 12.00
  - learner: nfq-augmented
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 10.20
    ci95_low: 8.80
    ci95_high: 12.20
  - learner: nfq-augmented
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 8.00
    ci95_low: 7.20
    ci95_high: 8.90
  - learner: nfq-augmented
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 8.90
    ci95_low: 7.00
    ci95_high: 12.00
  - learner: nfq-augmented
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 7.90
    ci95_low: 7.20
    ci95_high: 8.60
  - learner: nfq-augmented
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 6.60
    ci95_low: 6.10
    ci95_high: 7.20
  - learner: nfq-augmented
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 5.70
    ci95_low: 4.90
    ci95_high: 6.60
  - learner: nfq-delay-line
    delay: 1
    seeds: 10
    mean_max_goal_reach_pct: 17.40
    ci95_low: 14.30
    ci95_high: 20.60
  - learner: nfq-delay-line
    delay: 2
    seeds: 10
    mean_max_goal_reach_pct: 7.30
    ci95_low: 6.60
    ci95_high: 8.10
  - learner: nfq-delay-line
    delay: 3
    seeds: 10
    mean_max_goal_reach_pct: 6.60
    ci95_low: 5.90
    ci95_high: 7.40
  - learner: nfq-delay-line
    delay: 4
    seeds: 10
    mean_max_goal_reach_pct: 6.10
    ci95_low: 5.10
    ci95_high: 7.30
  - learner: nfq-delay-line
    delay: 5
    seeds: 10
    mean_max_goal_reach_pct: 7.00
    ci95_low: 6.00
    ci95_high: 8.00
  - learner: nfq-delay-line
    delay: 6
    seeds: 10
    mean_max_goal_reach_pct: 5.70
    ci95_low: 5.10
    ci95_high: 6.40
  - learner: nfq-delay-line
    delay: 7
    seeds: 10
    mean_max_goal_reach_pct: 6.20
    ci95_low: 5.60
    ci95_high: 6.80
  - learner: nfq-delay-line
    delay: 8
    seeds: 10
    mean_max_goal_reach_pct: 6.50
    ci95_low: 5.00
    ci95_high: 8.20
  - learner: nfq-delay-line
    delay: 9
    seeds: 10
    mean_max_goal_reach_pct: 4.90
    ci95_low: 4.10
    ci95_high: 5.70
  - learner: nfq-delay-line
    delay: 10
    seeds: 10
    mean_max_goal_reach_pct: 4.90
    ci95_low: 4.10
    ci95_high: 5.70
  - learner: nfq-delay-line
    delay: 11
    seeds: 10
    mean_max_goal_reach_pct: 5.30
    ci95_low: 4.30
    ci95_high: 6.50
  - learner: nfq-delay-line
    delay: 12
    seeds: 10
    mean_max_goal_reach_pct: 4.30
    ci95_low: 3.80
    ci95_high: 4.90
  - learner: nfq-delay-line
    delay: 13
    seeds: 10
    mean_max_goal_reach_pct: 4.60
    ci95_low: 4.00
    ci95_high: 5.20
  - learner: nfq-delay-line
    delay: 14
    seeds: 10
    mean_max_goal_reach_pct: 5.90
    ci95_low: 5.30
    ci95_high: 6.50
  - learner: nfq-delay-line
    delay: 15
    seeds: 10
    mean_max_goal_reach_pct: 5.70
    ci95_low: 5.30
    ci95_high: 6.10
  - learner: nfq-delay-line
    delay: 16
    seeds: 10
    mean_max_goal_reach_pct: 6.70
    ci95_low: 6.30
    ci95_high: 7.10
  - learner: nfq-delay-line
    delay: 17
    seeds: 10
    mean_max_goal_reach_pct: 8.80
    ci95_low: 7.90
    ci95_high: 9.60
  - learner: nfq-delay-line
    delay: 18
    seeds: 10
    mean_max_goal_reach_pct: 9.20
    ci95_low: 8.70
    ci95_high: 9.70
  - learner: nfq-delay-line
    delay: 19
    seeds: 10
    mean_max_goal_reach_pct: 8.80
    ci95_low: 8.20
    ci95_high: 9.30
  - learner: nfq-delay-line
    delay: 20
    seeds: 10
    mean_max_goal_reach_pct: 10.00
    ci95_low: 9.50
    ci95_high: 10.50
  - learner: nfq-delay-line
    delay: 21
    seeds: 10
    mean_max_goal_reach_pct: 9.90
    ci95_low: 9.30
    ci95_high: 10.60
  - learner: nfq-delay-line
    delay: 22
    seeds: 10
    mean_max_goal_reach_pct: 13.30
    ci95_low: 12.90
    ci95_high: 13.70
  - learner: nfq-delay-line
    delay: 23
    seeds: 10
    mean_max_goal_reach_pct: 12.50
    ci95_low: 11.80
    ci95_high: 13.20
  - learner: nfq-delay-line
    delay: 24
    seeds: 10
    mean_max_goal_reach_pct: 10.80
    ci95_low: 10.30
    ci95_high: 11.20
  - learner: nfq-delay-line
    delay: 25
    seeds: 10
    mean_max_goal_reach_pct: 9.40
    ci95_low: 8.80
    ci95_high: 10.00
  - learner: nfq-delay-line
    delay: 26
    seeds: 10
    mean_max_goal_reach_pct: 8.90
    ci95_low: 8.50
    ci95_high: 9.30
  - learner: nfq-delay-line
    delay: 27
    seeds: 10
    mean_max_goal_reach_pct: 5.40
    ci95_low: 5.10
    ci95_high: 5.70
  - learner: nfq-delay-line
    delay: 28
    seeds: 10
    mean_max_goal_reach_pct: 7.60
    ci95_low: 7.20
    ci95_high: 8.00
  - learner: nfq-delay-line
    delay: 29
    seeds: 10
    mean_max_goal_reach_pct: 5.90
    ci95_low: 5.50
    ci95_high: 6.30
  - learner: nfq-delay-line
    delay: 30
    seeds: 10
    mean_max_goal_reach_pct: 5.40
    ci95_low: 4.80
    ci95_high: 6.00
bootstrap_differences:
  - learner: esfq
    versus: nfq-delay-line
    delay: 1
    difference_pct: -17.30
    ci95_low: -20.50
    ci95_high: -14.30
  - learner: esfq
    versus: nfq-delay-line
    delay: 2
    difference_pct: -6.60
    ci95_low: -7.40
    ci95_high: -5.80
  - learner: esfq
    versus: nfq-delay-line
    delay: 3
    difference_pct: -6.10
    ci95_low: -6.90
    ci95_high: -5.30
  - learner: esfq
    versus: nfq-delay-line
    delay: 4
    difference_pct: -5.30
    ci95_low: -6.50
    ci95_high: -4.30
  - learner: esfq
    versus: nfq-delay-line
    delay: 5
    difference_pct: 4.70
    ci95_low: 0.90
    ci95_high: 8.50
  - learner: esfq
    versus: nfq-delay-line
    delay: 6
    difference_pct: 2.60
    ci95_low: 0.10
    ci95_high: 5.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 7
    difference_pct: 3.10
    ci95_low: 1.60
    ci95_high: 4.30
  - learner: esfq
    versus: nfq-delay-line
    delay: 8
    difference_pct: 2.00
    ci95_low: -0.20
    ci95_high: 4.10
  - learner: esfq
    versus: nfq-delay-line
    delay: 9
    difference_pct: 6.00
    ci95_low: 4.50
    ci95_high: 7.60
  - learner: esfq
    versus: nfq-delay-line
    delay: 10
    difference_pct: 4.50
    ci95_low: 1.00
    ci95_high: 8.80
  - learner: esfq
    versus: nfq-delay-line
    delay: 11
    difference_pct: 3.40
    ci95_low: 1.70
    ci95_high: 5.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 12
    difference_pct: 2.70
    ci95_low: 0.90
    ci95_high: 4.40
  - learner: esfq
    versus: nfq-delay-line
    delay: 13
    difference_pct: 3.20
    ci95_low: 1.30
    ci95_high: 5.10
  - learner: esfq
    versus: nfq-delay-line
    delay: 14
    difference_pct: 5.10
    ci95_low: 3.20
    ci95_high: 7.00
  - learner: esfq
    versus: nfq-delay-line
    delay: 15
    difference_pct: 4.00
    ci95_low: 2.10
    ci95_high: 5.70
  - learner: esfq
    versus: nfq-delay-line
    delay: 16
    difference_pct: 4.20
    ci95_low: 2.60
    ci95_high: 5.50
  - learner: esfq
    versus: nfq-delay-line
    delay: 17
    difference_pct: 3.20
    ci95_low: 1.90
    ci95_high: 4.60
  - learner: esfq
    versus: nfq-delay-line
    delay: 18
    difference_pct: 1.50
    ci95_low: -0.20
    ci95_high: 3.10
  - learner: esfq
    versus: nfq-delay-line
    delay: 19
    difference_pct: 4.40
    ci95_low: 3.10
    ci95_high: 5.40
  - learner: esfq
    versus: nfq-delay-line
    delay: 20
    difference_pct: 1.00
    ci95_low: -0.60
    ci95_high: 2.40
  - learner: esfq
    versus: nfq-delay-line
    delay: 21
    difference_pct: 1.40
    ci95_low: -0.10
    ci95_high: 2.70
  - learner: esfq
    versus: nfq-delay-line
    delay: 22
    difference_pct: -2.50
    ci95_low: -3.30
    ci95_high: -1.60
  - learner: esfq
    versus: nfq-delay-line
    delay: 23
    difference_pct: -3.30
    ci95_low: -4.40
    ci95_high: -2.20
  - learner: esfq
    versus: nfq-delay-line
    delay: 24
    difference_pct: -3.30
    ci95_low: -4.50
    ci95_high: -2.20
  - learner: esfq
    versus: nfq-delay-line
    delay: 25
    difference_pct: -1.80
    ci95_low: -2.80
    ci95_high: -0.80
  - learner: esfq
    versus: nfq-delay-line
    delay: 26
    difference_pct: -2.50
    ci95_low: -3.30
    ci95_high: -1.80
  - learner: esfq
    versus: nfq-delay-line
    delay: 27
    difference_pct: 1.20
    ci95_low: 0.40
    ci95_high: 1.80
  - learner: esfq
    versus: nfq-delay-line
    delay: 28
    difference_pct: -1.20
    ci95_low: -1.70
    ci95_high: -0.60
  - learner: esfq
    versus: nfq-delay-line
    delay: 29
    difference_pct: -1.10
    ci95_low: -1.90
    ci95_high: -0.30
  - learner: esfq
    versus: nfq-delay-line
    delay: 30
    difference_pct: -1.10
    ci95_low: -2.10
    ci95_high: -0.10
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 1
    difference_pct: -3.00
    ci95_low: -8.30
    ci95_high: 2.60
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 2
    difference_pct: 14.00
    ci95_low: 8.50
    ci95_high: 20.70
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 3
    difference_pct: 5.30
    ci95_low: 1.90
    ci95_high: 8.30
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 4
    difference_pct: 8.30
    ci95_low: 3.50
    ci95_high: 12.80
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 5
    difference_pct: 4.40
    ci95_low: 1.50
    ci95_high: 7.40
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 6
    difference_pct: 3.70
    ci95_low: 0.40
    ci95_high: 7.20
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 7
    difference_pct: 4.00
    ci95_low: 0.60
    ci95_high: 7.50
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 8
    difference_pct: 2.90
    ci95_low: 0.10
    ci95_high: 5.80
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 9
    difference_pct: 6.80
    ci95_low: 4.00
    ci95_high: 9.90
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 10
    difference_pct: 3.70
    ci95_low: 0.80
    ci95_high: 6.40
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 11
    difference_pct: 3.50
    ci95_low: 0.80
    ci95_high: 6.30
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 12
    difference_pct: 5.40
    ci95_low: 4.10
    ci95_high: 6.60
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 13
    difference_pct: 4.00
    ci95_low: 1.40
    ci95_high: 6.90
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 14
    difference_pct: 4.30
    ci95_low: 1.30
    ci95_high: 7.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 15
    difference_pct: 5.40
    ci95_low: 3.70
    ci95_high: 7.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 16
    difference_pct: 4.50
    ci95_low: 3.30
    ci95_high: 5.70
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 17
    difference_pct: 3.00
    ci95_low: 1.90
    ci95_high: 4.20
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 18
    difference_pct: 2.60
    ci95_low: 1.60
    ci95_high: 3.80
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 19
    difference_pct: 3.00
    ci95_low: 1.60
    ci95_high: 4.30
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 20
    difference_pct: 0.50
    ci95_low: -0.80
    ci95_high: 1.70
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 21
    difference_pct: 2.40
    ci95_low: 1.20
    ci95_high: 3.60
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 22
    difference_pct: -2.40
    ci95_low: -3.30
    ci95_high: -1.40
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 23
    difference_pct: -3.40
    ci95_low: -4.80
    ci95_high: -2.00
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 24
    difference_pct: -3.30
    ci95_low: -4.80
    ci95_high: -1.80
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 25
    difference_pct: -2.70
    ci95_low: -3.70
    ci95_high: -1.80
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 26
    difference_pct: -2.00
    ci95_low: -2.70
    ci95_high: -1.30
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 27
    difference_pct: 1.30
    ci95_low: 0.50
    ci95_high: 2.10
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 28
    difference_pct: -1.00
    ci95_low: -2.10
    ci95_high: 0.10
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 29
    difference_pct: -1.80
    ci95_low: -2.60
    ci95_high: -0.90
  - learner: esfq-action-feedback
    versus: nfq-delay-line
    delay: 30
    difference_pct: -1.30
    ci95_low: -2.20
    ci95_high: -0.50
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 1
    difference_pct: -5.50
    ci95_low: -10.80
    ci95_high: 0.10
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 2
    difference_pct: 2.30
    ci95_low: -0.90
    ci95_high: 5.20
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 3
    difference_pct: 6.90
    ci95_low: 4.40
    ci95_high: 9.70
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 4
    difference_pct: 5.50
    ci95_low: 2.10
    ci95_high: 8.30
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 5
    difference_pct: 4.90
    ci95_low: 2.40
    ci95_high: 7.20
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 6
    difference_pct: 3.30
    ci95_low: -0.10
    ci95_high: 6.50
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 7
    difference_pct: 2.40
    ci95_low: 0.00
    ci95_high: 4.30
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 8
    difference_pct: 0.20
    ci95_low: -2.70
    ci95_high: 2.90
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 9
    difference_pct: 4.00
    ci95_low: 2.00
    ci95_high: 5.90
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 10
    difference_pct: 3.00
    ci95_low: 0.50
    ci95_high: 5.30
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 11
    difference_pct: 4.20
    ci95_low: 2.40
    ci95_high: 5.70
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 12
    difference_pct: 4.00
    ci95_low: 3.10
    ci95_high: 4.80
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 13
    difference_pct: 5.30
    ci95_low: 3.80
    ci95_high: 6.80
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 14
    difference_pct: 3.20
    ci95_low: 1.00
    ci95_high: 5.20
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 15
    difference_pct: 5.30
    ci95_low: 3.00
    ci95_high: 7.20
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 16
    difference_pct: 3.50
    ci95_low: 1.90
    ci95_high: 5.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 17
    difference_pct: 2.50
    ci95_low: 1.30
    ci95_high: 3.60
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 18
    difference_pct: 2.30
    ci95_low: 1.20
    ci95_high: 3.50
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 19
    difference_pct: 3.30
    ci95_low: 0.70
    ci95_high: 5.20
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 20
    difference_pct: 1.40
    ci95_low: -0.40
    ci95_high: 2.90
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 21
    difference_pct: 1.80
    ci95_low: 0.50
    ci95_high: 3.00
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 22
    difference_pct: -4.20
    ci95_low: -5.70
    ci95_high: -2.80
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 23
    difference_pct: -2.90
    ci95_low: -4.10
    ci95_high: -1.80
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 24
    difference_pct: -1.60
    ci95_low: -2.90
    ci95_high: -0.20
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 25
    difference_pct: -1.60
    ci95_low: -2.80
    ci95_high: -0.40
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 26
    difference_pct: -1.70
    ci95_low: -2.30
    ci95_high: -1.10
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 27
    difference_pct: 1.40
    ci95_low: 0.70
    ci95_high: 2.10
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 28
    difference_pct: -0.60
    ci95_low: -1.30
    ci95_high: 0.10
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 29
    difference_pct: -1.20
    ci95_low: -1.80
    ci95_high: -0.60
  - learner: esfq-washout-1
    versus: nfq-delay-line
    delay: 30
    difference_pct: -1.00
    ci95_low: -2.30
    ci95_high: 0.10
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 1
    difference_pct: 30.20
    ci95_low: 15.20
    ci95_high: 47.80
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 2
    difference_pct: 29.00
    ci95_low: 16.30
    ci95_high: 44.80
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 3
    difference_pct: 25.10
    ci95_low: 16.20
    ci95_high: 34.60
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 4
    difference_pct: 24.10
    ci95_low: 12.40
    ci95_high: 40.30
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 5
    difference_pct: 15.00
    ci95_low: 8.30
    ci95_high: 22.60
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 6
    difference_pct: 9.30
    ci95_low: 6.90
    ci95_high: 11.60
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 7
    difference_pct: 8.90
    ci95_low: 5.10
    ci95_high: 13.20
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 8
    difference_pct: 7.90
    ci95_low: 4.50
    ci95_high: 12.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 9
    difference_pct: 14.80
    ci95_low: 8.40
    ci95_high: 23.60
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 10
    difference_pct: 13.50
    ci95_low: 7.90
    ci95_high: 20.90
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 11
    difference_pct: 11.20
    ci95_low: 7.20
    ci95_high: 16.50
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 12
    difference_pct: 10.50
    ci95_low: 7.00
    ci95_high: 14.90
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 13
    difference_pct: 9.10
    ci95_low: 7.10
    ci95_high: 11.40
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 14
    difference_pct: 6.70
    ci95_low: 4.80
    ci95_high: 8.80
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 15
    difference_pct: 6.60
    ci95_low: 5.50
    ci95_high: 7.80
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 16
    difference_pct: 5.80
    ci95_low: 4.20
    ci95_high: 7.40
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 17
    difference_pct: 3.80
    ci95_low: 2.40
    ci95_high: 5.10
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 18
    difference_pct: 3.00
    ci95_low: 2.40
    ci95_high: 3.60
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 19
    difference_pct: 4.20
    ci95_low: 3.20
    ci95_high: 5.00
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 20
    difference_pct: 3.80
    ci95_low: 2.50
    ci95_high: 5.30
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 21
    difference_pct: 4.10
    ci95_low: 2.90
    ci95_high: 5.50
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 22
    difference_pct: 1.40
    ci95_low: 0.00
    ci95_high: 2.60
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 23
    difference_pct: -0.10
    ci95_low: -1.50
    ci95_high: 1.40
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 24
    difference_pct: -0.10
    ci95_low: -1.30
    ci95_high: 1.20
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 25
    difference_pct: 0.80
    ci95_low: -0.80
    ci95_high: 2.90
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 26
    difference_pct: -0.90
    ci95_low: -1.80
    ci95_high: 0.10
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 27
    difference_pct: 3.50
    ci95_low: 1.50
    ci95_high: 6.60
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 28
    difference_pct: 0.30
    ci95_low: -0.50
    ci95_high: 1.10
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 29
    difference_pct: 0.70
    ci95_low: 0.00
    ci95_high: 1.50
  - learner: nfq-augmented
    versus: nfq-delay-line
    delay: 30
    difference_pct: 0.30
    ci95_low: -0.70
    ci95_high: 1.40
max_goal_reach:
  - learner: esfq
    delay: 1
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.10
    std_over_seeds: 0.32
  - learner: esfq
    delay: 2
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.70
    std_over_seeds: 0.48
  - learner: esfq
    delay: 3
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.53
  - learner: esfq
    delay: 4
    seeds: 10
    max_over_seeds: 1.00
    mean_over_seeds: 0.80
    std_over_seeds: 0.42
  - learner: esfq
    delay: 5
    seeds: 10
    max_over_seeds: 21.00
    mean_over_seeds: 11.70
    std_over_seeds: 6.24
  - learner: esfq
    delay: 6
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 8.30
    std_over_seeds: 3.92
  - learner: esfq
    delay: 7
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 9.30
    std_over_seeds: 2.16
  - learner: esfq
    delay: 8
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 8.50
    std_over_seeds: 2.37
  - learner: esfq
    delay: 9
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 10.90
    std_over_seeds: 2.33
  - learner: esfq
    delay: 10
    seeds: 10
    max_over_seeds: 25.00
    mean_over_seeds: 9.40
    std_over_seeds: 6.48
  - learner: esfq
    delay: 11
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 8.70
    std_over_seeds: 2.00
  - learner: esfq
    delay: 12
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 7.00
    std_over_seeds: 2.75
  - learner: esfq
    delay: 13
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 7.80
    std_over_seeds: 3.08
  - learner: esfq
    delay: 14
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 11.00
    std_over_seeds: 3.06
  - learner: esfq
    delay: 15
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 9.70
    std_over_seeds: 3.06
  - learner: esfq
    delay: 16
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 10.90
    std_over_seeds: 2.51
  - learner: esfq
    delay: 17
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 12.00
    std_over_seeds: 1.89
  - learner: esfq
    delay: 18
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 10.70
    std_over_seeds: 2.67
  - learner: esfq
    delay: 19
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 13.20
    std_over_seeds: 1.87
  - learner: esfq
    delay: 20
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 11.00
    std_over_seeds: 2.54
  - learner: esfq
    delay: 21
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 11.30
    std_over_seeds: 2.16
  - learner: esfq
    delay: 22
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 10.80
    std_over_seeds: 1.23
  - learner: esfq
    delay: 23
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 9.20
    std_over_seeds: 1.48
  - learner: esfq
    delay: 24
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 7.50
    std_over_seeds: 1.78
  - learner: esfq
    delay: 25
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 7.60
    std_over_seeds: 1.35
  - learner: esfq
    delay: 26
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 6.40
    std_over_seeds: 1.07
  - learner: esfq
    delay: 27
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 6.60
    std_over_seeds: 1.07
  - learner: esfq
    delay: 28
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 6.40
    std_over_seeds: 0.70
  - learner: esfq
    delay: 29
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 4.80
    std_over_seeds: 1.14
  - learner: esfq
    delay: 30
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 4.30
    std_over_seeds: 1.25
  - learner: esfq-action-feedback
    delay: 1
    seeds: 10
    max_over_seeds: 29.00
    mean_over_seeds: 14.40
    std_over_seeds: 7.60
  - learner: esfq-action-feedback
    delay: 2
    seeds: 10
    max_over_seeds: 46.00
    mean_over_seeds: 21.30
    std_over_seeds: 10.54
  - learner: esfq-action-feedback
    delay: 3
    seeds: 10
    max_over_seeds: 19.00
    mean_over_seeds: 11.90
    std_over_seeds: 5.38
  - learner: esfq-action-feedback
    delay: 4
    seeds: 10
    max_over_seeds: 25.00
    mean_over_seeds: 14.40
    std_over_seeds: 7.63
  - learner: esfq-action-feedback
    delay: 5
    seeds: 10
    max_over_seeds: 18.00
    mean_over_seeds: 11.40
    std_over_seeds: 4.74
  - learner: esfq-action-feedback
    delay: 6
    seeds: 10
    max_over_seeds: 20.00
    mean_over_seeds: 9.40
    std_over_seeds: 5.66
  - learner: esfq-action-feedback
    delay: 7
    seeds: 10
    max_over_seeds: 21.00
    mean_over_seeds: 10.20
    std_over_seeds: 5.71
  - learner: esfq-action-feedback
    delay: 8
    seeds: 10
    max_over_seeds: 17.00
    mean_over_seeds: 9.40
    std_over_seeds: 4.01
  - learner: esfq-action-feedback
    delay: 9
    seeds: 10
    max_over_seeds: 20.00
    mean_over_seeds: 11.70
    std_over_seeds: 4.90
  - learner: esfq-action-feedback
    delay: 10
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 8.60
    std_over_seeds: 4.55
  - learner: esfq-action-feedback
    delay: 11
    seeds: 10
    max_over_seeds: 17.00
    mean_over_seeds: 8.80
    std_over_seeds: 4.21
  - learner: esfq-action-feedback
    delay: 12
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 9.70
    std_over_seeds: 1.95
  - learner: esfq-action-feedback
    delay: 13
    seeds: 10
    max_over_seeds: 17.00
    mean_over_seeds: 8.60
    std_over_seeds: 4.67
  - learner: esfq-action-feedback
    delay: 14
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 10.20
    std_over_seeds: 4.89
  - learner: esfq-action-feedback
    delay: 15
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 11.10
    std_over_seeds: 2.77
  - learner: esfq-action-feedback
    delay: 16
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 11.20
    std_over_seeds: 1.93
  - learner: esfq-action-feedback
    delay: 17
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 11.80
    std_over_seeds: 1.40
  - learner: esfq-action-feedback
    delay: 18
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 11.80
    std_over_seeds: 1.62
  - learner: esfq-action-feedback
    delay: 19
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 11.80
    std_over_seeds: 2.15
  - learner: esfq-action-feedback
    delay: 20
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 10.50
    std_over_seeds: 2.01
  - learner: esfq-action-feedback
    delay: 21
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 12.30
    std_over_seeds: 1.64
  - learner: esfq-action-feedback
    delay: 22
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 10.90
    std_over_seeds: 1.45
  - learner: esfq-action-feedback
    delay: 23
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 9.10
    std_over_seeds: 2.02
  - learner: esfq-action-feedback
    delay: 24
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 7.50
    std_over_seeds: 2.42
  - learner: esfq-action-feedback
    delay: 25
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 6.70
    std_over_seeds: 1.25
  - learner: esfq-action-feedback
    delay: 26
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 6.90
    std_over_seeds: 0.88
  - learner: esfq-action-feedback
    delay: 27
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 6.70
    std_over_seeds: 1.25
  - learner: esfq-action-feedback
    delay: 28
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 6.60
    std_over_seeds: 1.71
  - learner: esfq-action-feedback
    delay: 29
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 4.10
    std_over_seeds: 1.20
  - learner: esfq-action-feedback
    delay: 30
    seeds: 10
    max_over_seeds: 5.00
    mean_over_seeds: 4.10
    std_over_seeds: 0.88
  - learner: esfq-washout-1
    delay: 1
    seeds: 10
    max_over_seeds: 28.00
    mean_over_seeds: 11.90
    std_over_seeds: 7.55
  - learner: esfq-washout-1
    delay: 2
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 9.60
    std_over_seeds: 5.25
  - learner: esfq-washout-1
    delay: 3
    seeds: 10
    max_over_seeds: 21.00
    mean_over_seeds: 13.50
    std_over_seeds: 4.28
  - learner: esfq-washout-1
    delay: 4
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 11.60
    std_over_seeds: 4.95
  - learner: esfq-washout-1
    delay: 5
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 11.90
    std_over_seeds: 3.78
  - learner: esfq-washout-1
    delay: 6
    seeds: 10
    max_over_seeds: 18.00
    mean_over_seeds: 9.00
    std_over_seeds: 5.56
  - learner: esfq-washout-1
    delay: 7
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 8.60
    std_over_seeds: 3.63
  - learner: esfq-washout-1
    delay: 8
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 6.70
    std_over_seeds: 4.00
  - learner: esfq-washout-1
    delay: 9
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 8.90
    std_over_seeds: 3.07
  - learner: esfq-washout-1
    delay: 10
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 7.90
    std_over_seeds: 3.81
  - learner: esfq-washout-1
    delay: 11
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 9.50
    std_over_seeds: 2.07
  - learner: esfq-washout-1
    delay: 12
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 8.30
    std_over_seeds: 1.16
  - learner: esfq-washout-1
    delay: 13
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 9.90
    std_over_seeds: 2.38
  - learner: esfq-washout-1
    delay: 14
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 9.10
    std_over_seeds: 3.38
  - learner: esfq-washout-1
    delay: 15
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 11.00
    std_over_seeds: 3.56
  - learner: esfq-washout-1
    delay: 16
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 10.20
    std_over_seeds: 2.57
  - learner: esfq-washout-1
    delay: 17
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 11.30
    std_over_seeds: 1.34
  - learner: esfq-washout-1
    delay: 18
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 11.50
    std_over_seeds: 1.72
  - learner: esfq-washout-1
    delay: 19
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 12.10
    std_over_seeds: 3.84
  - learner: esfq-washout-1
    delay: 20
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 11.40
    std_over_seeds: 2.72
  - learner: esfq-washout-1
    delay: 21
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 11.70
    std_over_seeds: 1.77
  - learner: esfq-washout-1
    delay: 22
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 9.10
    std_over_seeds: 2.33
  - learner: esfq-washout-1
    delay: 23
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 9.60
    std_over_seeds: 1.51
  - learner: esfq-washout-1
    delay: 24
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 9.20
    std_over_seeds: 2.20
  - learner: esfq-washout-1
    delay: 25
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 7.80
    std_over_seeds: 1.69
  - learner: esfq-washout-1
    delay: 26
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.20
    std_over_seeds: 0.79
  - learner: esfq-washout-1
    delay: 27
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 6.80
    std_over_seeds: 1.14
  - learner: esfq-washout-1
    delay: 28
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.00
    std_over_seeds: 0.94
  - learner: esfq-washout-1
    delay: 29
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 4.70
    std_over_seeds: 0.67
  - learner: esfq-washout-1
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 4.40
    std_over_seeds: 1.71
  - learner: nfq-augmented
    delay: 1
    seeds: 10
    max_over_seeds: 100.00
    mean_over_seeds: 47.60
    std_over_seeds: 27.48
  - learner: nfq-augmented
    delay: 2
    seeds: 10
    max_over_seeds: 90.00
    mean_over_seeds: 36.30
    std_over_seeds: 25.07
  - learner: nfq-augmented
    delay: 3
    seeds: 10
    max_over_seeds: 59.00
    mean_over_seeds: 31.70
    std_over_seeds: 15.76
  - learner: nfq-augmented
    delay: 4
    seeds: 10
    max_over_seeds: 94.00
    mean_over_seeds: 30.20
    std_over_seeds: 24.53
  - learner: nfq-augmented
    delay: 5
    seeds: 10
    max_over_seeds: 46.00
    mean_over_seeds: 22.00
    std_over_seeds: 12.32
  - learner: nfq-augmented
    delay: 6
    seeds: 10
    max_over_seeds: 20.00
    mean_over_seeds: 15.00
    std_over_seeds: 3.89
  - learner: nfq-augmented
    delay: 7
    seeds: 10
    max_over_seeds: 28.00
    mean_over_seeds: 15.10
    std_over_seeds: 6.84
  - learner: nfq-augmented
    delay: 8
    seeds: 10
    max_over_seeds: 28.00
    mean_over_seeds: 14.40
    std_over_seeds: 5.74
  - learner: nfq-augmented
    delay: 9
    seeds: 10
    max_over_seeds: 53.00
    mean_over_seeds: 19.70
    std_over_seeds: 13.24
  - learner: nfq-augmented
    delay: 10
    seeds: 10
    max_over_seeds: 46.00
    mean_over_seeds: 18.40
    std_over_seeds: 11.21
  - learner: nfq-augmented
    delay: 11
    seeds: 10
    max_over_seeds: 37.00
    mean_over_seeds: 16.50
    std_over_seeds: 7.92
  - learner: nfq-augmented
    delay: 12
    seeds: 10
    max_over_seeds: 31.00
    mean_over_seeds: 14.80
    std_over_seeds: 6.86
  - learner: nfq-augmented
    delay: 13
    seeds: 10
    max_over_seeds: 22.00
    mean_over_seeds: 13.70
    std_over_seeds: 3.59
  - learner: nfq-augmented
    delay: 14
    seeds: 10
    max_over_seeds: 20.00
    mean_over_seeds: 12.60
    std_over_seeds: 3.34
  - learner: nfq-augmented
    delay: 15
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 12.30
    std_over_seeds: 1.83
  - learner: nfq-augmented
    delay: 16
    seeds: 10
    max_over_seeds: 17.00
    mean_over_seeds: 12.50
    std_over_seeds: 2.68
  - learner: nfq-augmented
    delay: 17
    seeds: 10
    max_over_seeds: 15.00
    mean_over_seeds: 12.60
    std_over_seeds: 1.78
  - learner: nfq-augmented
    delay: 18
    seeds: 10
    max_over_seeds: 13.00
    mean_over_seeds: 12.20
    std_over_seeds: 0.63
  - learner: nfq-augmented
    delay: 19
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 13.00
    std_over_seeds: 1.25
  - learner: nfq-augmented
    delay: 20
    seeds: 10
    max_over_seeds: 19.00
    mean_over_seeds: 13.80
    std_over_seeds: 2.30
  - learner: nfq-augmented
    delay: 21
    seeds: 10
    max_over_seeds: 18.00
    mean_over_seeds: 14.00
    std_over_seeds: 1.94
  - learner: nfq-augmented
    delay: 22
    seeds: 10
    max_over_seeds: 18.00
    mean_over_seeds: 14.70
    std_over_seeds: 2.11
  - learner: nfq-augmented
    delay: 23
    seeds: 10
    max_over_seeds: 16.00
    mean_over_seeds: 12.40
    std_over_seeds: 2.17
  - learner: nfq-augmented
    delay: 24
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 10.70
    std_over_seeds: 2.06
  - learner: nfq-augmented
    delay: 25
    seeds: 10
    max_over_seeds: 18.00
    mean_over_seeds: 10.20
    std_over_seeds: 2.97
  - learner: nfq-augmented
    delay: 26
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 8.00
    std_over_seeds: 1.41
  - learner: nfq-augmented
    delay: 27
    seeds: 10
    max_over_seeds: 22.00
    mean_over_seeds: 8.90
    std_over_seeds: 4.72
  - learner: nfq-augmented
    delay: 28
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 7.90
    std_over_seeds: 1.20
  - learner: nfq-augmented
    delay: 29
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 6.60
    std_over_seeds: 0.97
  - learner: nfq-augmented
    delay: 30
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 5.70
    std_over_seeds: 1.49
  - learner: nfq-delay-line
    delay: 1
    seeds: 10
    max_over_seeds: 25.00
    mean_over_seeds: 17.40
    std_over_seeds: 5.27
  - learner: nfq-delay-line
    delay: 2
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 7.30
    std_over_seeds: 1.34
  - learner: nfq-delay-line
    delay: 3
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 6.60
    std_over_seeds: 1.26
  - learner: nfq-delay-line
    delay: 4
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 6.10
    std_over_seeds: 1.85
  - learner: nfq-delay-line
    delay: 5
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 7.00
    std_over_seeds: 1.70
  - learner: nfq-delay-line
    delay: 6
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 5.70
    std_over_seeds: 1.16
  - learner: nfq-delay-line
    delay: 7
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 6.20
    std_over_seeds: 1.03
  - learner: nfq-delay-line
    delay: 8
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 6.50
    std_over_seeds: 2.76
  - learner: nfq-delay-line
    delay: 9
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 4.90
    std_over_seeds: 1.37
  - learner: nfq-delay-line
    delay: 10
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 4.90
    std_over_seeds: 1.37
  - learner: nfq-delay-line
    delay: 11
    seeds: 10
    max_over_seeds: 9.00
    mean_over_seeds: 5.30
    std_over_seeds: 1.89
  - learner: nfq-delay-line
    delay: 12
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 4.30
    std_over_seeds: 0.95
  - learner: nfq-delay-line
    delay: 13
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 4.60
    std_over_seeds: 0.97
  - learner: nfq-delay-line
    delay: 14
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 5.90
    std_over_seeds: 0.99
  - learner: nfq-delay-line
    delay: 15
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 5.70
    std_over_seeds: 0.67
  - learner: nfq-delay-line
    delay: 16
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 6.70
    std_over_seeds: 0.67
  - learner: nfq-delay-line
    delay: 17
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 8.80
    std_over_seeds: 1.40
  - learner: nfq-delay-line
    delay: 18
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 9.20
    std_over_seeds: 0.92
  - learner: nfq-delay-line
    delay: 19
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 8.80
    std_over_seeds: 0.92
  - learner: nfq-delay-line
    delay: 20
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 10.00
    std_over_seeds: 0.82
  - learner: nfq-delay-line
    delay: 21
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 9.90
    std_over_seeds: 1.10
  - learner: nfq-delay-line
    delay: 22
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 13.30
    std_over_seeds: 0.67
  - learner: nfq-delay-line
    delay: 23
    seeds: 10
    max_over_seeds: 14.00
    mean_over_seeds: 12.50
    std_over_seeds: 1.18
  - learner: nfq-delay-line
    delay: 24
    seeds: 10
    max_over_seeds: 12.00
    mean_over_seeds: 10.80
    std_over_seeds: 0.79
  - learner: nfq-delay-line
    delay: 25
    seeds: 10
    max_over_seeds: 11.00
    mean_over_seeds: 9.40
    std_over_seeds: 1.07
  - learner: nfq-delay-line
    delay: 26
    seeds: 10
    max_over_seeds: 10.00
    mean_over_seeds: 8.90
    std_over_seeds: 0.74
  - learner: nfq-delay-line
    delay: 27
    seeds: 10
    max_over_seeds: 6.00
    mean_over_seeds: 5.40
    std_over_seeds: 0.52
  - learner: nfq-delay-line
    delay: 28
    seeds: 10
    max_over_seeds: 8.00
    mean_over_seeds: 7.60
    std_over_seeds: 0.70
  - learner: nfq-delay-line
    delay: 29
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 5.90
    std_over_seeds: 0.74
  - learner: nfq-delay-line
    delay: 30
    seeds: 10
    max_over_seeds: 7.00
    mean_over_seeds: 5.40
    std_over_seeds: 1.07
