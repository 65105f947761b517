# probes (default profile): the numbers its figure shows; floats to 2 decimals
target: probes
profile: default
probe_summary:
  - memory: reservoir
    behaviour: random
    delay: 1
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir
    behaviour: random
    delay: 1
    target: in_flight
    seeds: 2
    mean_r2: -0.02
    std_r2: 0.00
  - memory: reservoir
    behaviour: random
    delay: 1
    target: past
    seeds: 2
    mean_r2: 0.94
    std_r2: 0.01
  - memory: reservoir
    behaviour: random
    delay: 5
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir
    behaviour: random
    delay: 5
    target: in_flight
    seeds: 2
    mean_r2: -0.02
    std_r2: 0.00
  - memory: reservoir
    behaviour: random
    delay: 5
    target: past
    seeds: 2
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir
    behaviour: nfq-augmented
    delay: 1
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir
    behaviour: nfq-augmented
    delay: 1
    target: in_flight
    seeds: 2
    mean_r2: 0.30
    std_r2: 0.19
  - memory: reservoir
    behaviour: nfq-augmented
    delay: 1
    target: past
    seeds: 2
    mean_r2: 0.93
    std_r2: 0.00
  - memory: reservoir
    behaviour: nfq-augmented
    delay: 5
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir
    behaviour: nfq-augmented
    delay: 5
    target: in_flight
    seeds: 2
    mean_r2: 0.19
    std_r2: 0.16
  - memory: reservoir
    behaviour: nfq-augmented
    delay: 5
    target: past
    seeds: 2
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir-searched
    behaviour: random
    delay: 1
    target: state
    seeds: 2
    mean_r2: 0.98
    std_r2: 0.00
  - memory: reservoir-searched
    behaviour: random
    delay: 1
    target: in_flight
    seeds: 2
    mean_r2: -0.04
    std_r2: 0.00
  - memory: reservoir-searched
    behaviour: random
    delay: 1
    target: past
    seeds: 2
    mean_r2: 0.93
    std_r2: 0.01
  - memory: reservoir-searched
    behaviour: random
    delay: 5
    target: state
    seeds: 2
    mean_r2: 0.00
    std_r2: 0.00
  - memory: reservoir-searched
    behaviour: random
    delay: 5
    target: in_flight
    seeds: 2
    mean_r2: 0.00
    std_r2: 0.00
  - memory: reservoir-searched
    behaviour: random
    delay: 5
    target: past
    seeds: 2
    mean_r2: -0.01
    std_r2: 0.00
  - memory: reservoir-searched
    behaviour: nfq-augmented
    delay: 1
    target: state
    seeds: 2
    mean_r2: 0.95
    std_r2: 0.02
  - memory: reservoir-searched
    behaviour: nfq-augmented
    delay: 1
    target: in_flight
    seeds: 2
    mean_r2: 0.31
    std_r2: 0.14
  - memory: reservoir-searched
    behaviour: nfq-augmented
    delay: 1
    target: past
    seeds: 2
    mean_r2: 0.90
    std_r2: 0.00
  - memory: reservoir-searched
    behaviour: nfq-augmented
    delay: 5
    target: state
    seeds: 2
    mean_r2: 0.00
    std_r2: 0.00
  - memory: reservoir-searched
    behaviour: nfq-augmented
    delay: 5
    target: in_flight
    seeds: 2
    mean_r2: 0.00
    std_r2: 0.00
  - memory: reservoir-searched
    behaviour: nfq-augmented
    delay: 5
    target: past
    seeds: 2
    mean_r2: 0.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    behaviour: random
    delay: 1
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    behaviour: random
    delay: 1
    target: in_flight
    seeds: 2
    mean_r2: 0.97
    std_r2: 0.00
  - memory: reservoir-action-feedback
    behaviour: random
    delay: 1
    target: past
    seeds: 2
    mean_r2: 0.94
    std_r2: 0.00
  - memory: reservoir-action-feedback
    behaviour: random
    delay: 5
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    behaviour: random
    delay: 5
    target: in_flight
    seeds: 2
    mean_r2: 0.45
    std_r2: 0.03
  - memory: reservoir-action-feedback
    behaviour: random
    delay: 5
    target: past
    seeds: 2
    mean_r2: 0.93
    std_r2: 0.01
  - memory: reservoir-action-feedback
    behaviour: nfq-augmented
    delay: 1
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    behaviour: nfq-augmented
    delay: 1
    target: in_flight
    seeds: 2
    mean_r2: 0.97
    std_r2: 0.00
  - memory: reservoir-action-feedback
    behaviour: nfq-augmented
    delay: 1
    target: past
    seeds: 2
    mean_r2: 0.92
    std_r2: 0.01
  - memory: reservoir-action-feedback
    behaviour: nfq-augmented
    delay: 5
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    behaviour: nfq-augmented
    delay: 5
    target: in_flight
    seeds: 2
    mean_r2: 0.54
    std_r2: 0.04
  - memory: reservoir-action-feedback
    behaviour: nfq-augmented
    delay: 5
    target: past
    seeds: 2
    mean_r2: 0.94
    std_r2: 0.01
  - memory: reservoir-extended
    behaviour: random
    delay: 1
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: random
    delay: 1
    target: in_flight
    seeds: 2
    mean_r2: -0.02
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: random
    delay: 1
    target: past
    seeds: 2
    mean_r2: 0.96
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: random
    delay: 5
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: random
    delay: 5
    target: in_flight
    seeds: 2
    mean_r2: -0.02
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: random
    delay: 5
    target: past
    seeds: 2
    mean_r2: 0.96
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: nfq-augmented
    delay: 1
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: nfq-augmented
    delay: 1
    target: in_flight
    seeds: 2
    mean_r2: 0.32
    std_r2: 0.18
  - memory: reservoir-extended
    behaviour: nfq-augmented
    delay: 1
    target: past
    seeds: 2
    mean_r2: 0.94
    std_r2: 0.01
  - memory: reservoir-extended
    behaviour: nfq-augmented
    delay: 5
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended
    behaviour: nfq-augmented
    delay: 5
    target: in_flight
    seeds: 2
    mean_r2: 0.19
    std_r2: 0.17
  - memory: reservoir-extended
    behaviour: nfq-augmented
    delay: 5
    target: past
    seeds: 2
    mean_r2: 0.96
    std_r2: 0.01
  - memory: reservoir-extended-action-feedback
    behaviour: random
    delay: 1
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: random
    delay: 1
    target: in_flight
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: random
    delay: 1
    target: past
    seeds: 2
    mean_r2: 0.96
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: random
    delay: 5
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: random
    delay: 5
    target: in_flight
    seeds: 2
    mean_r2: 0.48
    std_r2: 0.04
  - memory: reservoir-extended-action-feedback
    behaviour: random
    delay: 5
    target: past
    seeds: 2
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir-extended-action-feedback
    behaviour: nfq-augmented
    delay: 1
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: nfq-augmented
    delay: 1
    target: in_flight
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: nfq-augmented
    delay: 1
    target: past
    seeds: 2
    mean_r2: 0.94
    std_r2: 0.01
  - memory: reservoir-extended-action-feedback
    behaviour: nfq-augmented
    delay: 5
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    behaviour: nfq-augmented
    delay: 5
    target: in_flight
    seeds: 2
    mean_r2: 0.57
    std_r2: 0.05
  - memory: reservoir-extended-action-feedback
    behaviour: nfq-augmented
    delay: 5
    target: past
    seeds: 2
    mean_r2: 0.95
    std_r2: 0.01
  - memory: delay-line
    behaviour: random
    delay: 1
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: random
    delay: 1
    target: in_flight
    seeds: 2
    mean_r2: 0.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: random
    delay: 1
    target: past
    seeds: 2
    mean_r2: 0.87
    std_r2: 0.00
  - memory: delay-line
    behaviour: random
    delay: 5
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: random
    delay: 5
    target: in_flight
    seeds: 2
    mean_r2: 0.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: random
    delay: 5
    target: past
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: nfq-augmented
    delay: 1
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: nfq-augmented
    delay: 1
    target: in_flight
    seeds: 2
    mean_r2: 0.27
    std_r2: 0.16
  - memory: delay-line
    behaviour: nfq-augmented
    delay: 1
    target: past
    seeds: 2
    mean_r2: 0.86
    std_r2: 0.01
  - memory: delay-line
    behaviour: nfq-augmented
    delay: 5
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    behaviour: nfq-augmented
    delay: 5
    target: in_flight
    seeds: 2
    mean_r2: 0.19
    std_r2: 0.14
  - memory: delay-line
    behaviour: nfq-augmented
    delay: 5
    target: past
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: random
    delay: 1
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: random
    delay: 1
    target: in_flight
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: random
    delay: 1
    target: past
    seeds: 2
    mean_r2: 0.85
    std_r2: 0.00
  - memory: augmented-state
    behaviour: random
    delay: 5
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: random
    delay: 5
    target: in_flight
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: random
    delay: 5
    target: past
    seeds: 2
    mean_r2: 0.87
    std_r2: 0.01
  - memory: augmented-state
    behaviour: nfq-augmented
    delay: 1
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: nfq-augmented
    delay: 1
    target: in_flight
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: nfq-augmented
    delay: 1
    target: past
    seeds: 2
    mean_r2: 0.82
    std_r2: 0.00
  - memory: augmented-state
    behaviour: nfq-augmented
    delay: 5
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: nfq-augmented
    delay: 5
    target: in_flight
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    behaviour: nfq-augmented
    delay: 5
    target: past
    seeds: 2
    mean_r2: 0.88
    std_r2: 0.01
