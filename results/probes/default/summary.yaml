# probes (default profile): the numbers its figure shows; floats to 2 decimals
target: probes
profile: default
probe_summary:
  - memory: reservoir
    delay: 1
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir
    delay: 1
    target: in_flight
    seeds: 2
    mean_r2: -0.02
    std_r2: 0.00
  - memory: reservoir
    delay: 1
    target: past
    seeds: 2
    mean_r2: 0.94
    std_r2: 0.01
  - memory: reservoir
    delay: 5
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir
    delay: 5
    target: in_flight
    seeds: 2
    mean_r2: -0.02
    std_r2: 0.00
  - memory: reservoir
    delay: 5
    target: past
    seeds: 2
    mean_r2: 0.95
    std_r2: 0.01
  - memory: reservoir-searched
    delay: 1
    target: state
    seeds: 2
    mean_r2: 0.98
    std_r2: 0.00
  - memory: reservoir-searched
    delay: 1
    target: in_flight
    seeds: 2
    mean_r2: -0.04
    std_r2: 0.00
  - memory: reservoir-searched
    delay: 1
    target: past
    seeds: 2
    mean_r2: 0.93
    std_r2: 0.01
  - memory: reservoir-searched
    delay: 5
    target: state
    seeds: 2
    mean_r2: 0.00
    std_r2: 0.00
  - memory: reservoir-searched
    delay: 5
    target: in_flight
    seeds: 2
    mean_r2: 0.00
    std_r2: 0.00
  - memory: reservoir-searched
    delay: 5
    target: past
    seeds: 2
    mean_r2: -0.01
    std_r2: 0.00
  - memory: reservoir-action-feedback
    delay: 1
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    delay: 1
    target: in_flight
    seeds: 2
    mean_r2: 0.97
    std_r2: 0.00
  - memory: reservoir-action-feedback
    delay: 1
    target: past
    seeds: 2
    mean_r2: 0.94
    std_r2: 0.00
  - memory: reservoir-action-feedback
    delay: 5
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-action-feedback
    delay: 5
    target: in_flight
    seeds: 2
    mean_r2: 0.45
    std_r2: 0.03
  - memory: reservoir-action-feedback
    delay: 5
    target: past
    seeds: 2
    mean_r2: 0.93
    std_r2: 0.01
  - memory: reservoir-extended
    delay: 1
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended
    delay: 1
    target: in_flight
    seeds: 2
    mean_r2: -0.02
    std_r2: 0.00
  - memory: reservoir-extended
    delay: 1
    target: past
    seeds: 2
    mean_r2: 0.96
    std_r2: 0.00
  - memory: reservoir-extended
    delay: 5
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended
    delay: 5
    target: in_flight
    seeds: 2
    mean_r2: -0.02
    std_r2: 0.00
  - memory: reservoir-extended
    delay: 5
    target: past
    seeds: 2
    mean_r2: 0.96
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    delay: 1
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    delay: 1
    target: in_flight
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    delay: 1
    target: past
    seeds: 2
    mean_r2: 0.96
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    delay: 5
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: reservoir-extended-action-feedback
    delay: 5
    target: in_flight
    seeds: 2
    mean_r2: 0.48
    std_r2: 0.04
  - memory: reservoir-extended-action-feedback
    delay: 5
    target: past
    seeds: 2
    mean_r2: 0.95
    std_r2: 0.01
  - memory: delay-line
    delay: 1
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    delay: 1
    target: in_flight
    seeds: 2
    mean_r2: 0.00
    std_r2: 0.00
  - memory: delay-line
    delay: 1
    target: past
    seeds: 2
    mean_r2: 0.87
    std_r2: 0.00
  - memory: delay-line
    delay: 5
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: delay-line
    delay: 5
    target: in_flight
    seeds: 2
    mean_r2: 0.00
    std_r2: 0.00
  - memory: delay-line
    delay: 5
    target: past
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    delay: 1
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    delay: 1
    target: in_flight
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    delay: 1
    target: past
    seeds: 2
    mean_r2: 0.85
    std_r2: 0.00
  - memory: augmented-state
    delay: 5
    target: state
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    delay: 5
    target: in_flight
    seeds: 2
    mean_r2: 1.00
    std_r2: 0.00
  - memory: augmented-state
    delay: 5
    target: past
    seeds: 2
    mean_r2: 0.87
    std_r2: 0.01
