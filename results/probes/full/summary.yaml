# probes (full profile): the numbers its figure shows; floats to 2 decimals
target: probes
profile: full
probe_summary:
  - memory: reservoir
    behaviour: random
    delay: 1
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir
    behaviour: random
    delay: 1
    target: in_flight
    seeds: 10
    mean_r2: -0.02
    std_r2: 0.01
  - memory: reservoir
    behaviour: random
    delay: 1
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir
    behaviour: random
    delay: 2
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir
    behaviour: random
    delay: 2
    target: in_flight
    seeds: 10
    mean_r2: -0.01
    std_r2: 0.00
  - memory: reservoir
    behaviour: random
    delay: 2
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir
    behaviour: random
    delay: 3
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir
    behaviour: random
    delay: 3
    target: in_flight
    seeds: 10
    mean_r2: -0.02
    std_r2: 0.00
  - memory: reservoir
    behaviour: random
    delay: 3
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir
    behaviour: random
    delay: 5
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir
    behaviour: random
    delay: 5
    target: in_flight
    seeds: 10
    mean_r2: -0.02
    std_r2: 0.01
  - memory: reservoir
    behaviour: random
    delay: 5
    target: past
    seeds: 10
    mean_r2: 0.94
    std_r2: 0.01
  - memory: reservoir
    behaviour: random
    delay: 10
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir
    behaviour: random
    delay: 10
    target: in_flight
    seeds: 10
    mean_r2: -0.02
    std_r2: 0.01
  - memory: reservoir
    behaviour: random
    delay: 10
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir
    behaviour: nfq-augmented
    delay: 1
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir
    behaviour: nfq-augmented
    delay: 1
    target: in_flight
    seeds: 10
    mean_r2: 0.29
    std_r2: 0.13
  - memory: reservoir
    behaviour: nfq-augmented
    delay: 1
    target: past
    seeds: 10
    mean_r2: 0.94
    std_r2: 0.01
  - memory: reservoir
    behaviour: nfq-augmented
    delay: 2
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir
    behaviour: nfq-augmented
    delay: 2
    target: in_flight
    seeds: 10
    mean_r2: 0.22
    std_r2: 0.08
  - memory: reservoir
    behaviour: nfq-augmented
    delay: 2
    target: past
    seeds: 10
    mean_r2: 0.94
    std_r2: 0.02
  - memory: reservoir
    behaviour: nfq-augmented
    delay: 3
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir
    behaviour: nfq-augmented
    delay: 3
    target: in_flight
    seeds: 10
    mean_r2: 0.17
    std_r2: 0.11
  - memory: reservoir
    behaviour: nfq-augmented
    delay: 3
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir
    behaviour: nfq-augmented
    delay: 5
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir
    behaviour: nfq-augmented
    delay: 5
    target: in_flight
    seeds: 10
    mean_r2: 0.10
    std_r2: 0.08
  - memory: reservoir
    behaviour: nfq-augmented
    delay: 5
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir
    behaviour: nfq-augmented
    delay: 10
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir
    behaviour: nfq-augmented
    delay: 10
    target: in_flight
    seeds: 10
    mean_r2: 0.09
    std_r2: 0.10
  - memory: reservoir
    behaviour: nfq-augmented
    delay: 10
    target: past
    seeds: 10
    mean_r2: 0.96
    std_r2: 0.02
  - memory: reservoir-searched
    behaviour: random
    delay: 1
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-searched
    behaviour: random
    delay: 1
    target: in_flight
    seeds: 10
    mean_r2: -0.03
    std_r2: 0.01
  - memory: reservoir-searched
    behaviour: random
    delay: 1
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir-searched
    behaviour: random
    delay: 2
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-searched
    behaviour: random
    delay: 2
    target: in_flight
    seeds: 10
    mean_r2: -0.03
    std_r2: 0.00
  - memory: reservoir-searched
    behaviour: random
    delay: 2
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir-searched
    behaviour: random
    delay: 3
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-searched
    behaviour: random
    delay: 3
    target: in_flight
    seeds: 10
    mean_r2: -0.02
    std_r2: 0.01
  - memory: reservoir-searched
    behaviour: random
    delay: 3
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir-searched
    behaviour: random
    delay: 5
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-searched
    behaviour: random
    delay: 5
    target: in_flight
    seeds: 10
    mean_r2: -0.04
    std_r2: 0.02
  - memory: reservoir-searched
    behaviour: random
    delay: 5
    target: past
    seeds: 10
    mean_r2: 0.94
    std_r2: 0.00
  - memory: reservoir-searched
    behaviour: random
    delay: 10
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-searched
    behaviour: random
    delay: 10
    target: in_flight
    seeds: 10
    mean_r2: -0.52
    std_r2: 0.33
  - memory: reservoir-searched
    behaviour: random
    delay: 10
    target: past
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-searched
    behaviour: nfq-augmented
    delay: 1
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-searched
    behaviour: nfq-augmented
    delay: 1
    target: in_flight
    seeds: 10
    mean_r2: 0.31
    std_r2: 0.11
  - memory: reservoir-searched
    behaviour: nfq-augmented
    delay: 1
    target: past
    seeds: 10
    mean_r2: 0.94
    std_r2: 0.02
  - memory: reservoir-searched
    behaviour: nfq-augmented
    delay: 2
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-searched
    behaviour: nfq-augmented
    delay: 2
    target: in_flight
    seeds: 10
    mean_r2: 0.27
    std_r2: 0.08
  - memory: reservoir-searched
    behaviour: nfq-augmented
    delay: 2
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.02
  - memory: reservoir-searched
    behaviour: nfq-augmented
    delay: 3
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-searched
    behaviour: nfq-augmented
    delay: 3
    target: in_flight
    seeds: 10
    mean_r2: 0.21
    std_r2: 0.11
  - memory: reservoir-searched
    behaviour: nfq-augmented
    delay: 3
    target: past
    seeds: 10
    mean_r2: 0.96
    std_r2: 0.01
  - memory: reservoir-searched
    behaviour: nfq-augmented
    delay: 5
    target: state
    seeds: 10
    mean_r2: 0.99
    std_r2: 0.00
  - memory: reservoir-searched
    behaviour: nfq-augmented
    delay: 5
    target: in_flight
    seeds: 10
    mean_r2: 0.12
    std_r2: 0.09
  - memory: reservoir-searched
    behaviour: nfq-augmented
    delay: 5
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir-searched
    behaviour: nfq-augmented
    delay: 10
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-searched
    behaviour: nfq-augmented
    delay: 10
    target: in_flight
    seeds: 10
    mean_r2: -1.12
    std_r2: 1.02
  - memory: reservoir-searched
    behaviour: nfq-augmented
    delay: 10
    target: past
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    behaviour: random
    delay: 1
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    behaviour: random
    delay: 1
    target: in_flight
    seeds: 10
    mean_r2: 0.97
    std_r2: 0.01
  - memory: reservoir-action-feedback
    behaviour: random
    delay: 1
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir-action-feedback
    behaviour: random
    delay: 2
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    behaviour: random
    delay: 2
    target: in_flight
    seeds: 10
    mean_r2: 0.97
    std_r2: 0.01
  - memory: reservoir-action-feedback
    behaviour: random
    delay: 2
    target: past
    seeds: 10
    mean_r2: 0.94
    std_r2: 0.00
  - memory: reservoir-action-feedback
    behaviour: random
    delay: 3
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    behaviour: random
    delay: 3
    target: in_flight
    seeds: 10
    mean_r2: 0.70
    std_r2: 0.03
  - memory: reservoir-action-feedback
    behaviour: random
    delay: 3
    target: past
    seeds: 10
    mean_r2: 0.94
    std_r2: 0.00
  - memory: reservoir-action-feedback
    behaviour: random
    delay: 5
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    behaviour: random
    delay: 5
    target: in_flight
    seeds: 10
    mean_r2: 0.46
    std_r2: 0.05
  - memory: reservoir-action-feedback
    behaviour: random
    delay: 5
    target: past
    seeds: 10
    mean_r2: 0.93
    std_r2: 0.00
  - memory: reservoir-action-feedback
    behaviour: random
    delay: 10
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    behaviour: random
    delay: 10
    target: in_flight
    seeds: 10
    mean_r2: 0.24
    std_r2: 0.03
  - memory: reservoir-action-feedback
    behaviour: random
    delay: 10
    target: past
    seeds: 10
    mean_r2: 0.94
    std_r2: 0.01
  - memory: reservoir-action-feedback
    behaviour: nfq-augmented
    delay: 1
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    behaviour: nfq-augmented
    delay: 1
    target: in_flight
    seeds: 10
    mean_r2: 0.98
    std_r2: 0.01
  - memory: reservoir-action-feedback
    behaviour: nfq-augmented
    delay: 1
    target: past
    seeds: 10
    mean_r2: 0.94
    std_r2: 0.02
  - memory: reservoir-action-feedback
    behaviour: nfq-augmented
    delay: 2
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    behaviour: nfq-augmented
    delay: 2
    target: in_flight
    seeds: 10
    mean_r2: 0.97
    std_r2: 0.02
  - memory: reservoir-action-feedback
    behaviour: nfq-augmented
    delay: 2
    target: past
    seeds: 10
    mean_r2: 0.93
    std_r2: 0.03
  - memory: reservoir-action-feedback
    behaviour: nfq-augmented
    delay: 3
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    behaviour: nfq-augmented
    delay: 3
    target: in_flight
    seeds: 10
    mean_r2: 0.73
    std_r2: 0.05
  - memory: reservoir-action-feedback
    behaviour: nfq-augmented
    delay: 3
    target: past
    seeds: 10
    mean_r2: 0.94
    std_r2: 0.02
  - memory: reservoir-action-feedback
    behaviour: nfq-augmented
    delay: 5
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    behaviour: nfq-augmented
    delay: 5
    target: in_flight
    seeds: 10
    mean_r2: 0.52
    std_r2: 0.06
  - memory: reservoir-action-feedback
    behaviour: nfq-augmented
    delay: 5
    target: past
    seeds: 10
    mean_r2: 0.94
    std_r2: 0.02
  - memory: reservoir-action-feedback
    behaviour: nfq-augmented
    delay: 10
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    behaviour: nfq-augmented
    delay: 10
    target: in_flight
    seeds: 10
    mean_r2: 0.33
    std_r2: 0.09
  - memory: reservoir-action-feedback
    behaviour: nfq-augmented
    delay: 10
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.02
  - memory: reservoir-extended
    behaviour: random
    delay: 1
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: random
    delay: 1
    target: in_flight
    seeds: 10
    mean_r2: -0.02
    std_r2: 0.01
  - memory: reservoir-extended
    behaviour: random
    delay: 1
    target: past
    seeds: 10
    mean_r2: 0.96
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: random
    delay: 2
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: random
    delay: 2
    target: in_flight
    seeds: 10
    mean_r2: -0.02
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: random
    delay: 2
    target: past
    seeds: 10
    mean_r2: 0.96
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: random
    delay: 3
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: random
    delay: 3
    target: in_flight
    seeds: 10
    mean_r2: -0.02
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: random
    delay: 3
    target: past
    seeds: 10
    mean_r2: 0.96
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: random
    delay: 5
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: random
    delay: 5
    target: in_flight
    seeds: 10
    mean_r2: -0.02
    std_r2: 0.01
  - memory: reservoir-extended
    behaviour: random
    delay: 5
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: random
    delay: 10
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: random
    delay: 10
    target: in_flight
    seeds: 10
    mean_r2: -0.03
    std_r2: 0.02
  - memory: reservoir-extended
    behaviour: random
    delay: 10
    target: past
    seeds: 10
    mean_r2: 0.96
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: nfq-augmented
    delay: 1
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: nfq-augmented
    delay: 1
    target: in_flight
    seeds: 10
    mean_r2: 0.31
    std_r2: 0.12
  - memory: reservoir-extended
    behaviour: nfq-augmented
    delay: 1
    target: past
    seeds: 10
    mean_r2: 0.96
    std_r2: 0.01
  - memory: reservoir-extended
    behaviour: nfq-augmented
    delay: 2
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: nfq-augmented
    delay: 2
    target: in_flight
    seeds: 10
    mean_r2: 0.24
    std_r2: 0.08
  - memory: reservoir-extended
    behaviour: nfq-augmented
    delay: 2
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.02
  - memory: reservoir-extended
    behaviour: nfq-augmented
    delay: 3
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: nfq-augmented
    delay: 3
    target: in_flight
    seeds: 10
    mean_r2: 0.18
    std_r2: 0.11
  - memory: reservoir-extended
    behaviour: nfq-augmented
    delay: 3
    target: past
    seeds: 10
    mean_r2: 0.97
    std_r2: 0.01
  - memory: reservoir-extended
    behaviour: nfq-augmented
    delay: 5
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: nfq-augmented
    delay: 5
    target: in_flight
    seeds: 10
    mean_r2: 0.11
    std_r2: 0.08
  - memory: reservoir-extended
    behaviour: nfq-augmented
    delay: 5
    target: past
    seeds: 10
    mean_r2: 0.96
    std_r2: 0.01
  - memory: reservoir-extended
    behaviour: nfq-augmented
    delay: 10
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: nfq-augmented
    delay: 10
    target: in_flight
    seeds: 10
    mean_r2: 0.09
    std_r2: 0.12
  - memory: reservoir-extended
    behaviour: nfq-augmented
    delay: 10
    target: past
    seeds: 10
    mean_r2: 0.97
    std_r2: 0.02
  - memory: reservoir-extended-action-feedback
    behaviour: random
    delay: 1
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: random
    delay: 1
    target: in_flight
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: random
    delay: 1
    target: past
    seeds: 10
    mean_r2: 0.96
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: random
    delay: 2
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: random
    delay: 2
    target: in_flight
    seeds: 10
    mean_r2: 0.99
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: random
    delay: 2
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: random
    delay: 3
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: random
    delay: 3
    target: in_flight
    seeds: 10
    mean_r2: 0.73
    std_r2: 0.04
  - memory: reservoir-extended-action-feedback
    behaviour: random
    delay: 3
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: random
    delay: 5
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: random
    delay: 5
    target: in_flight
    seeds: 10
    mean_r2: 0.48
    std_r2: 0.05
  - memory: reservoir-extended-action-feedback
    behaviour: random
    delay: 5
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: random
    delay: 10
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: random
    delay: 10
    target: in_flight
    seeds: 10
    mean_r2: 0.24
    std_r2: 0.04
  - memory: reservoir-extended-action-feedback
    behaviour: random
    delay: 10
    target: past
    seeds: 10
    mean_r2: 0.96
    std_r2: 0.01
  - memory: reservoir-extended-action-feedback
    behaviour: nfq-augmented
    delay: 1
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: nfq-augmented
    delay: 1
    target: in_flight
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: nfq-augmented
    delay: 1
    target: past
    seeds: 10
    mean_r2: 0.96
    std_r2: 0.01
  - memory: reservoir-extended-action-feedback
    behaviour: nfq-augmented
    delay: 2
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: nfq-augmented
    delay: 2
    target: in_flight
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.01
  - memory: reservoir-extended-action-feedback
    behaviour: nfq-augmented
    delay: 2
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.02
  - memory: reservoir-extended-action-feedback
    behaviour: nfq-augmented
    delay: 3
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: nfq-augmented
    delay: 3
    target: in_flight
    seeds: 10
    mean_r2: 0.75
    std_r2: 0.05
  - memory: reservoir-extended-action-feedback
    behaviour: nfq-augmented
    delay: 3
    target: past
    seeds: 10
    mean_r2: 0.96
    std_r2: 0.01
  - memory: reservoir-extended-action-feedback
    behaviour: nfq-augmented
    delay: 5
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: nfq-augmented
    delay: 5
    target: in_flight
    seeds: 10
    mean_r2: 0.55
    std_r2: 0.06
  - memory: reservoir-extended-action-feedback
    behaviour: nfq-augmented
    delay: 5
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir-extended-action-feedback
    behaviour: nfq-augmented
    delay: 10
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: nfq-augmented
    delay: 10
    target: in_flight
    seeds: 10
    mean_r2: 0.34
    std_r2: 0.10
  - memory: reservoir-extended-action-feedback
    behaviour: nfq-augmented
    delay: 10
    target: past
    seeds: 10
    mean_r2: 0.96
    std_r2: 0.02
  - memory: delay-line
    behaviour: random
    delay: 1
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: random
    delay: 1
    target: in_flight
    seeds: 10
    mean_r2: 0.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: random
    delay: 1
    target: past
    seeds: 10
    mean_r2: 0.87
    std_r2: 0.00
  - memory: delay-line
    behaviour: random
    delay: 2
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: random
    delay: 2
    target: in_flight
    seeds: 10
    mean_r2: 0.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: random
    delay: 2
    target: past
    seeds: 10
    mean_r2: 0.90
    std_r2: 0.00
  - memory: delay-line
    behaviour: random
    delay: 3
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: random
    delay: 3
    target: in_flight
    seeds: 10
    mean_r2: 0.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: random
    delay: 3
    target: past
    seeds: 10
    mean_r2: 0.93
    std_r2: 0.00
  - memory: delay-line
    behaviour: random
    delay: 5
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: random
    delay: 5
    target: in_flight
    seeds: 10
    mean_r2: 0.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: random
    delay: 5
    target: past
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: random
    delay: 10
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: random
    delay: 10
    target: in_flight
    seeds: 10
    mean_r2: -0.01
    std_r2: 0.00
  - memory: delay-line
    behaviour: random
    delay: 10
    target: past
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: nfq-augmented
    delay: 1
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: nfq-augmented
    delay: 1
    target: in_flight
    seeds: 10
    mean_r2: 0.23
    std_r2: 0.12
  - memory: delay-line
    behaviour: nfq-augmented
    delay: 1
    target: past
    seeds: 10
    mean_r2: 0.88
    std_r2: 0.02
  - memory: delay-line
    behaviour: nfq-augmented
    delay: 2
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: nfq-augmented
    delay: 2
    target: in_flight
    seeds: 10
    mean_r2: 0.19
    std_r2: 0.09
  - memory: delay-line
    behaviour: nfq-augmented
    delay: 2
    target: past
    seeds: 10
    mean_r2: 0.91
    std_r2: 0.03
  - memory: delay-line
    behaviour: nfq-augmented
    delay: 3
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: nfq-augmented
    delay: 3
    target: in_flight
    seeds: 10
    mean_r2: 0.17
    std_r2: 0.11
  - memory: delay-line
    behaviour: nfq-augmented
    delay: 3
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.01
  - memory: delay-line
    behaviour: nfq-augmented
    delay: 5
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: nfq-augmented
    delay: 5
    target: in_flight
    seeds: 10
    mean_r2: 0.10
    std_r2: 0.07
  - memory: delay-line
    behaviour: nfq-augmented
    delay: 5
    target: past
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: nfq-augmented
    delay: 10
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: nfq-augmented
    delay: 10
    target: in_flight
    seeds: 10
    mean_r2: 0.10
    std_r2: 0.09
  - memory: delay-line
    behaviour: nfq-augmented
    delay: 10
    target: past
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: random
    delay: 1
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: random
    delay: 1
    target: in_flight
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: random
    delay: 1
    target: past
    seeds: 10
    mean_r2: 0.85
    std_r2: 0.00
  - memory: augmented-state
    behaviour: random
    delay: 2
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: random
    delay: 2
    target: in_flight
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: random
    delay: 2
    target: past
    seeds: 10
    mean_r2: 0.85
    std_r2: 0.00
  - memory: augmented-state
    behaviour: random
    delay: 3
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: random
    delay: 3
    target: in_flight
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: random
    delay: 3
    target: past
    seeds: 10
    mean_r2: 0.86
    std_r2: 0.00
  - memory: augmented-state
    behaviour: random
    delay: 5
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: random
    delay: 5
    target: in_flight
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: random
    delay: 5
    target: past
    seeds: 10
    mean_r2: 0.87
    std_r2: 0.01
  - memory: augmented-state
    behaviour: random
    delay: 10
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: random
    delay: 10
    target: in_flight
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: random
    delay: 10
    target: past
    seeds: 10
    mean_r2: 0.88
    std_r2: 0.01
  - memory: augmented-state
    behaviour: nfq-augmented
    delay: 1
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: nfq-augmented
    delay: 1
    target: in_flight
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: nfq-augmented
    delay: 1
    target: past
    seeds: 10
    mean_r2: 0.85
    std_r2: 0.02
  - memory: augmented-state
    behaviour: nfq-augmented
    delay: 2
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: nfq-augmented
    delay: 2
    target: in_flight
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: nfq-augmented
    delay: 2
    target: past
    seeds: 10
    mean_r2: 0.85
    std_r2: 0.05
  - memory: augmented-state
    behaviour: nfq-augmented
    delay: 3
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: nfq-augmented
    delay: 3
    target: in_flight
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: nfq-augmented
    delay: 3
    target: past
    seeds: 10
    mean_r2: 0.88
    std_r2: 0.03
  - memory: augmented-state
    behaviour: nfq-augmented
    delay: 5
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: nfq-augmented
    delay: 5
    target: in_flight
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: nfq-augmented
    delay: 5
    target: past
    seeds: 10
    mean_r2: 0.88
    std_r2: 0.02
  - memory: augmented-state
    behaviour: nfq-augmented
    delay: 10
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: nfq-augmented
    delay: 10
    target: in_flight
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: nfq-augmented
    delay: 10
    target: past
    seeds: 10
    mean_r2: 0.90
    std_r2: 0.03
