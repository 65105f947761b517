# fig5.8 (default profile): the numbers its figure shows; floats to 2 decimals
target: fig5.8
profile: default
max_goal_reach:
  - learner: esfq
    delay: 1
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 6.50
    std_over_seeds: 0.71
  - learner: esfq
    delay: 3
    seeds: 2
    max_over_seeds: 8.00
    mean_over_seeds: 7.00
    std_over_seeds: 1.41
  - learner: esfq
    delay: 5
    seeds: 2
    max_over_seeds: 4.00
    mean_over_seeds: 3.50
    std_over_seeds: 0.71
  - learner: esfq
    delay: 10
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.71
  - learner: esfq
    delay: 20
    seeds: 2
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
  - learner: esfq
    delay: 27
    seeds: 2
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
  - learner: esfq-searched
    delay: 1
    seeds: 2
    max_over_seeds: 8.00
    mean_over_seeds: 6.50
    std_over_seeds: 2.12
  - learner: esfq-searched
    delay: 3
    seeds: 2
    max_over_seeds: 4.00
    mean_over_seeds: 4.00
    std_over_seeds: 0.00
  - learner: esfq-searched
    delay: 5
    seeds: 2
    max_over_seeds: 3.00
    mean_over_seeds: 2.00
    std_over_seeds: 1.41
  - learner: esfq-searched
    delay: 10
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
  - learner: esfq-searched
    delay: 20
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
  - learner: esfq-searched
    delay: 27
    seeds: 2
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
  - learner: esfq-washout-1
    delay: 1
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 6.00
    std_over_seeds: 1.41
  - learner: esfq-washout-1
    delay: 3
    seeds: 2
    max_over_seeds: 8.00
    mean_over_seeds: 6.00
    std_over_seeds: 2.83
  - learner: esfq-washout-1
    delay: 5
    seeds: 2
    max_over_seeds: 4.00
    mean_over_seeds: 3.50
    std_over_seeds: 0.71
  - learner: esfq-washout-1
    delay: 10
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 0.50
    std_over_seeds: 0.71
  - learner: esfq-washout-1
    delay: 20
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
  - learner: esfq-washout-1
    delay: 27
    seeds: 2
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
  - learner: nfq-delay-line
    delay: 1
    seeds: 2
    max_over_seeds: 10.00
    mean_over_seeds: 9.50
    std_over_seeds: 0.71
  - learner: nfq-delay-line
    delay: 3
    seeds: 2
    max_over_seeds: 9.00
    mean_over_seeds: 8.50
    std_over_seeds: 0.71
  - learner: nfq-delay-line
    delay: 5
    seeds: 2
    max_over_seeds: 7.00
    mean_over_seeds: 6.50
    std_over_seeds: 0.71
  - learner: nfq-delay-line
    delay: 10
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
  - learner: nfq-delay-line
    delay: 20
    seeds: 2
    max_over_seeds: 1.00
    mean_over_seeds: 1.00
    std_over_seeds: 0.00
  - learner: nfq-delay-line
    delay: 27
    seeds: 2
    max_over_seeds: 0.00
    mean_over_seeds: 0.00
    std_over_seeds: 0.00
