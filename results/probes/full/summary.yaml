# probes (full profile): the numbers its figure shows; floats to 2 decimals
target: probes
profile: full
probe_summary:
  - memory: reservoir
    delay: 1
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir
    delay: 1
    target: in_flight
    seeds: 10
    mean_r2: -0.02
    std_r2: 0.01
  - memory: reservoir
    delay: 1
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir
    delay: 2
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir
    delay: 2
    target: in_flight
    seeds: 10
    mean_r2: -0.01
    std_r2: 0.00
  - memory: reservoir
    delay: 2
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir
    delay: 3
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir
    delay: 3
    target: in_flight
    seeds: 10
    mean_r2: -0.02
    std_r2: 0.00
  - memory: reservoir
    delay: 3
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir
    delay: 5
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir
    delay: 5
    target: in_flight
    seeds: 10
    mean_r2: -0.02
    std_r2: 0.01
  - memory: reservoir
    delay: 5
    target: past
    seeds: 10
    mean_r2: 0.94
    std_r2: 0.01
  - memory: reservoir
    delay: 10
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir
    delay: 10
    target: in_flight
    seeds: 10
    mean_r2: -0.02
    std_r2: 0.01
  - memory: reservoir
    delay: 10
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir-searched
    delay: 1
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-searched
    delay: 1
    target: in_flight
    seeds: 10
    mean_r2: -0.03
    std_r2: 0.01
  - memory: reservoir-searched
    delay: 1
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir-searched
    delay: 2
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-searched
    delay: 2
    target: in_flight
    seeds: 10
    mean_r2: -0.03
    std_r2: 0.00
  - memory: reservoir-searched
    delay: 2
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir-searched
    delay: 3
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-searched
    delay: 3
    target: in_flight
    seeds: 10
    mean_r2: -0.02
    std_r2: 0.01
  - memory: reservoir-searched
    delay: 3
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir-searched
    delay: 5
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-searched
    delay: 5
    target: in_flight
    seeds: 10
    mean_r2: -0.04
    std_r2: 0.02
  - memory: reservoir-searched
    delay: 5
    target: past
    seeds: 10
    mean_r2: 0.94
    std_r2: 0.00
  - memory: reservoir-searched
    delay: 10
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-searched
    delay: 10
    target: in_flight
    seeds: 10
    mean_r2: -0.52
    std_r2: 0.33
  - memory: reservoir-searched
    delay: 10
    target: past
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    delay: 1
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    delay: 1
    target: in_flight
    seeds: 10
    mean_r2: 0.97
    std_r2: 0.01
  - memory: reservoir-action-feedback
    delay: 1
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir-action-feedback
    delay: 2
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    delay: 2
    target: in_flight
    seeds: 10
    mean_r2: 0.97
    std_r2: 0.01
  - memory: reservoir-action-feedback
    delay: 2
    target: past
    seeds: 10
    mean_r2: 0.94
    std_r2: 0.00
  - memory: reservoir-action-feedback
    delay: 3
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    delay: 3
    target: in_flight
    seeds: 10
    mean_r2: 0.70
    std_r2: 0.03
  - memory: reservoir-action-feedback
    delay: 3
    target: past
    seeds: 10
    mean_r2: 0.94
    std_r2: 0.00
  - memory: reservoir-action-feedback
    delay: 5
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    delay: 5
    target: in_flight
    seeds: 10
    mean_r2: 0.46
    std_r2: 0.05
  - memory: reservoir-action-feedback
    delay: 5
    target: past
    seeds: 10
    mean_r2: 0.93
    std_r2: 0.00
  - memory: reservoir-action-feedback
    delay: 10
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    delay: 10
    target: in_flight
    seeds: 10
    mean_r2: 0.24
    std_r2: 0.03
  - memory: reservoir-action-feedback
    delay: 10
    target: past
    seeds: 10
    mean_r2: 0.94
    std_r2: 0.01
  - memory: reservoir-extended
    delay: 1
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended
    delay: 1
    target: in_flight
    seeds: 10
    mean_r2: -0.02
    std_r2: 0.01
  - memory: reservoir-extended
    delay: 1
    target: past
    seeds: 10
    mean_r2: 0.96
    std_r2: 0.00
  - memory: reservoir-extended
    delay: 2
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended
    delay: 2
    target: in_flight
    seeds: 10
    mean_r2: -0.02
    std_r2: 0.00
  - memory: reservoir-extended
    delay: 2
    target: past
    seeds: 10
    mean_r2: 0.96
    std_r2: 0.00
  - memory: reservoir-extended
    delay: 3
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended
    delay: 3
    target: in_flight
    seeds: 10
    mean_r2: -0.02
    std_r2: 0.00
  - memory: reservoir-extended
    delay: 3
    target: past
    seeds: 10
    mean_r2: 0.96
    std_r2: 0.00
  - memory: reservoir-extended
    delay: 5
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended
    delay: 5
    target: in_flight
    seeds: 10
    mean_r2: -0.02
    std_r2: 0.01
  - memory: reservoir-extended
    delay: 5
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.00
  - memory: reservoir-extended
    delay: 10
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended
    delay: 10
    target: in_flight
    seeds: 10
    mean_r2: -0.03
    std_r2: 0.02
  - memory: reservoir-extended
    delay: 10
    target: past
    seeds: 10
    mean_r2: 0.96
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    delay: 1
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    delay: 1
    target: in_flight
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    delay: 1
    target: past
    seeds: 10
    mean_r2: 0.96
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    delay: 2
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    delay: 2
    target: in_flight
    seeds: 10
    mean_r2: 0.99
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    delay: 2
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    delay: 3
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    delay: 3
    target: in_flight
    seeds: 10
    mean_r2: 0.73
    std_r2: 0.04
  - memory: reservoir-extended-action-feedback
    delay: 3
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    delay: 5
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    delay: 5
    target: in_flight
    seeds: 10
    mean_r2: 0.48
    std_r2: 0.05
  - memory: reservoir-extended-action-feedback
    delay: 5
    target: past
    seeds: 10
    mean_r2: 0.95
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    delay: 10
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    delay: 10
    target: in_flight
    seeds: 10
    mean_r2: 0.24
    std_r2: 0.04
  - memory: reservoir-extended-action-feedback
    delay: 10
    target: past
    seeds: 10
    mean_r2: 0.96
    std_r2: 0.01
  - memory: delay-line
    delay: 1
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    delay: 1
    target: in_flight
    seeds: 10
    mean_r2: 0.00
    std_r2: 0.00
  - memory: delay-line
    delay: 1
    target: past
    seeds: 10
    mean_r2: 0.87
    std_r2: 0.00
  - memory: delay-line
    delay: 2
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    delay: 2
    target: in_flight
    seeds: 10
    mean_r2: 0.00
    std_r2: 0.00
  - memory: delay-line
    delay: 2
    target: past
    seeds: 10
    mean_r2: 0.90
    std_r2: 0.00
  - memory: delay-line
    delay: 3
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    delay: 3
    target: in_flight
    seeds: 10
    mean_r2: 0.00
    std_r2: 0.00
  - memory: delay-line
    delay: 3
    target: past
    seeds: 10
    mean_r2: 0.93
    std_r2: 0.00
  - memory: delay-line
    delay: 5
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    delay: 5
    target: in_flight
    seeds: 10
    mean_r2: 0.00
    std_r2: 0.00
  - memory: delay-line
    delay: 5
    target: past
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    delay: 10
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    delay: 10
    target: in_flight
    seeds: 10
    mean_r2: -0.01
    std_r2: 0.00
  - memory: delay-line
    delay: 10
    target: past
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    delay: 1
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    delay: 1
    target: in_flight
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    delay: 1
    target: past
    seeds: 10
    mean_r2: 0.85
    std_r2: 0.00
  - memory: augmented-state
    delay: 2
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    delay: 2
    target: in_flight
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    delay: 2
    target: past
    seeds: 10
    mean_r2: 0.85
    std_r2: 0.00
  - memory: augmented-state
    delay: 3
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    delay: 3
    target: in_flight
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    delay: 3
    target: past
    seeds: 10
    mean_r2: 0.86
    std_r2: 0.00
  - memory: augmented-state
    delay: 5
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    delay: 5
    target: in_flight
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    delay: 5
    target: past
    seeds: 10
    mean_r2: 0.87
    std_r2: 0.01
  - memory: augmented-state
    delay: 10
    target: state
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    delay: 10
    target: in_flight
    seeds: 10
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    delay: 10
    target: past
    seeds: 10
    mean_r2: 0.88
    std_r2: 0.01
