# memory-capacity (default profile): the numbers its figure shows; floats to 2 decimals
target: memory-capacity
profile: default
memory_capacity:
  - reservoir: default
    parameter: -
    value: null
    size: 20
    inputs: 1
    draws: 3
    mean_mc: 2.62
    std_mc: 0.17
    bound: 20.00
  - reservoir: default-4-inputs
    parameter: -
    value: null
    size: 20
    inputs: 4
    draws: 3
    mean_mc: 5.01
    std_mc: 0.10
    bound: 20.00
  - reservoir: searched
    parameter: delay
    value: 1.00
    size: 40
    inputs: 4
    draws: 3
    mean_mc: 6.41
    std_mc: 0.46
    bound: 40.00
  - reservoir: searched
    parameter: delay
    value: 3.00
    size: 100
    inputs: 4
    draws: 3
    mean_mc: 7.33
    std_mc: 0.13
    bound: 100.00
  - reservoir: searched
    parameter: delay
    value: 5.00
    size: 40
    inputs: 4
    draws: 3
    mean_mc: 0.00
    std_mc: 0.00
    bound: 40.00
  - reservoir: searched
    parameter: delay
    value: 10.00
    size: 40
    inputs: 4
    draws: 3
    mean_mc: 5.13
    std_mc: 1.36
    bound: 40.00
  - reservoir: searched
    parameter: delay
    value: 20.00
    size: 50
    inputs: 4
    draws: 3
    mean_mc: 6.08
    std_mc: 0.55
    bound: 50.00
  - reservoir: searched
    parameter: delay
    value: 27.00
    size: 30
    inputs: 4
    draws: 3
    mean_mc: 2.79
    std_mc: 0.17
    bound: 30.00
  - reservoir: size
    parameter: size
    value: 10.00
    size: 10
    inputs: 1
    draws: 3
    mean_mc: 2.27
    std_mc: 0.22
    bound: 10.00
  - reservoir: size
    parameter: size
    value: 20.00
    size: 20
    inputs: 1
    draws: 3
    mean_mc: 2.67
    std_mc: 0.16
    bound: 20.00
  - reservoir: size
    parameter: size
    value: 50.00
    size: 50
    inputs: 1
    draws: 3
    mean_mc: 2.98
    std_mc: 0.15
    bound: 50.00
  - reservoir: size
    parameter: size
    value: 100.00
    size: 100
    inputs: 1
    draws: 3
    mean_mc: 3.17
    std_mc: 0.20
    bound: 100.00
  - reservoir: size
    parameter: size
    value: 200.00
    size: 200
    inputs: 1
    draws: 3
    mean_mc: 3.13
    std_mc: 0.18
    bound: 200.00
  - reservoir: size
    parameter: size
    value: 1000.00
    size: 1000
    inputs: 1
    draws: 3
    mean_mc: 3.51
    std_mc: 0.19
    bound: 1000.00
  - reservoir: size-4-inputs
    parameter: size
    value: 10.00
    size: 10
    inputs: 4
    draws: 3
    mean_mc: 3.70
    std_mc: 0.49
    bound: 10.00
  - reservoir: size-4-inputs
    parameter: size
    value: 20.00
    size: 20
    inputs: 4
    draws: 3
    mean_mc: 5.29
    std_mc: 0.70
    bound: 20.00
  - reservoir: size-4-inputs
    parameter: size
    value: 50.00
    size: 50
    inputs: 4
    draws: 3
    mean_mc: 7.20
    std_mc: 0.16
    bound: 50.00
  - reservoir: size-4-inputs
    parameter: size
    value: 100.00
    size: 100
    inputs: 4
    draws: 3
    mean_mc: 7.73
    std_mc: 0.22
    bound: 100.00
  - reservoir: size-4-inputs
    parameter: size
    value: 200.00
    size: 200
    inputs: 4
    draws: 3
    mean_mc: 9.54
    std_mc: 0.18
    bound: 200.00
  - reservoir: size-4-inputs
    parameter: size
    value: 1000.00
    size: 1000
    inputs: 4
    draws: 3
    mean_mc: 9.22
    std_mc: 0.16
    bound: 1000.00
  - reservoir: spectral-radius
    parameter: spectral_radius
    value: 0.10
    size: 20
    inputs: 1
    draws: 3
    mean_mc: 1.98
    std_mc: 0.12
    bound: 20.00
  - reservoir: spectral-radius
    parameter: spectral_radius
    value: 0.20
    size: 20
    inputs: 1
    draws: 3
    mean_mc: 2.00
    std_mc: 0.16
    bound: 20.00
  - reservoir: spectral-radius
    parameter: spectral_radius
    value: 0.40
    size: 20
    inputs: 1
    draws: 3
    mean_mc: 2.58
    std_mc: 0.21
    bound: 20.00
  - reservoir: spectral-radius
    parameter: spectral_radius
    value: 0.60
    size: 20
    inputs: 1
    draws: 3
    mean_mc: 2.81
    std_mc: 0.25
    bound: 20.00
  - reservoir: spectral-radius
    parameter: spectral_radius
    value: 0.80
    size: 20
    inputs: 1
    draws: 3
    mean_mc: 3.54
    std_mc: 0.49
    bound: 20.00
  - reservoir: spectral-radius
    parameter: spectral_radius
    value: 0.90
    size: 20
    inputs: 1
    draws: 3
    mean_mc: 3.63
    std_mc: 0.25
    bound: 20.00
  - reservoir: spectral-radius
    parameter: spectral_radius
    value: 0.95
    size: 20
    inputs: 1
    draws: 3
    mean_mc: 3.67
    std_mc: 0.27
    bound: 20.00
  - reservoir: spectral-radius
    parameter: spectral_radius
    value: 0.99
    size: 20
    inputs: 1
    draws: 3
    mean_mc: 3.82
    std_mc: 0.25
    bound: 20.00
  - reservoir: leaking-rate
    parameter: leaking_rate
    value: 0.05
    size: 20
    inputs: 1
    draws: 3
    mean_mc: 1.76
    std_mc: 0.08
    bound: 20.00
  - reservoir: leaking-rate
    parameter: leaking_rate
    value: 0.10
    size: 20
    inputs: 1
    draws: 3
    mean_mc: 2.40
    std_mc: 0.24
    bound: 20.00
  - reservoir: leaking-rate
    parameter: leaking_rate
    value: 0.20
    size: 20
    inputs: 1
    draws: 3
    mean_mc: 2.18
    std_mc: 0.27
    bound: 20.00
  - reservoir: leaking-rate
    parameter: leaking_rate
    value: 0.50
    size: 20
    inputs: 1
    draws: 3
    mean_mc: 2.71
    std_mc: 0.07
    bound: 20.00
  - reservoir: leaking-rate
    parameter: leaking_rate
    value: 0.80
    size: 20
    inputs: 1
    draws: 3
    mean_mc: 3.04
    std_mc: 0.07
    bound: 20.00
  - reservoir: leaking-rate
    parameter: leaking_rate
    value: 1.00
    size: 20
    inputs: 1
    draws: 3
    mean_mc: 3.36
    std_mc: 0.41
    bound: 20.00
  - reservoir: orthogonal
    parameter: -
    value: null
    size: 20
    inputs: 1
    draws: 3
    mean_mc: 2.82
    std_mc: 0.15
    bound: 20.00
  - reservoir: tanh-100
    parameter: -
    value: null
    size: 100
    inputs: 1
    draws: 3
    mean_mc: 14.33
    std_mc: 0.60
    bound: 100.00
