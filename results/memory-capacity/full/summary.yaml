# memory-capacity (full profile): the numbers its figure shows; floats to 2 decimals
target: memory-capacity
profile: full
memory_capacity:
  - reservoir: default
    parameter: -
    value: null
    size: 20
    inputs: 1
    draws: 10
    mean_mc: 2.67
    std_mc: 0.19
    bound: 20.00
  - reservoir: default-4-inputs
    parameter: -
    value: null
    size: 20
    inputs: 4
    draws: 10
    mean_mc: 5.02
    std_mc: 0.39
    bound: 20.00
  - reservoir: searched
    parameter: delay
    value: 1.00
    size: 30
    inputs: 4
    draws: 10
    mean_mc: 4.52
    std_mc: 0.85
    bound: 30.00
  - reservoir: searched
    parameter: delay
    value: 2.00
    size: 100
    inputs: 4
    draws: 10
    mean_mc: 7.66
    std_mc: 0.41
    bound: 100.00
  - reservoir: searched
    parameter: delay
    value: 3.00
    size: 50
    inputs: 4
    draws: 10
    mean_mc: 10.96
    std_mc: 1.02
    bound: 50.00
  - reservoir: searched
    parameter: delay
    value: 4.00
    size: 40
    inputs: 4
    draws: 10
    mean_mc: 0.00
    std_mc: 0.00
    bound: 40.00
  - reservoir: searched
    parameter: delay
    value: 5.00
    size: 50
    inputs: 4
    draws: 10
    mean_mc: 6.55
    std_mc: 0.39
    bound: 50.00
  - reservoir: searched
    parameter: delay
    value: 6.00
    size: 10
    inputs: 4
    draws: 10
    mean_mc: 2.96
    std_mc: 0.43
    bound: 10.00
  - reservoir: searched
    parameter: delay
    value: 7.00
    size: 20
    inputs: 4
    draws: 10
    mean_mc: 8.73
    std_mc: 0.85
    bound: 20.00
  - reservoir: searched
    parameter: delay
    value: 8.00
    size: 50
    inputs: 4
    draws: 10
    mean_mc: 7.09
    std_mc: 0.79
    bound: 50.00
  - reservoir: searched
    parameter: delay
    value: 9.00
    size: 30
    inputs: 4
    draws: 10
    mean_mc: 9.29
    std_mc: 0.90
    bound: 30.00
  - reservoir: searched
    parameter: delay
    value: 10.00
    size: 200
    inputs: 4
    draws: 10
    mean_mc: 16.94
    std_mc: 0.35
    bound: 200.00
  - reservoir: searched
    parameter: delay
    value: 11.00
    size: 10
    inputs: 4
    draws: 10
    mean_mc: 0.00
    std_mc: 0.00
    bound: 10.00
  - reservoir: searched
    parameter: delay
    value: 12.00
    size: 40
    inputs: 4
    draws: 10
    mean_mc: 5.16
    std_mc: 0.60
    bound: 40.00
  - reservoir: searched
    parameter: delay
    value: 13.00
    size: 30
    inputs: 4
    draws: 10
    mean_mc: 4.56
    std_mc: 0.33
    bound: 30.00
  - reservoir: searched
    parameter: delay
    value: 14.00
    size: 20
    inputs: 4
    draws: 10
    mean_mc: 11.14
    std_mc: 1.08
    bound: 20.00
  - reservoir: searched
    parameter: delay
    value: 15.00
    size: 30
    inputs: 4
    draws: 10
    mean_mc: 14.04
    std_mc: 0.64
    bound: 30.00
  - reservoir: searched
    parameter: delay
    value: 16.00
    size: 200
    inputs: 4
    draws: 10
    mean_mc: 13.65
    std_mc: 0.79
    bound: 200.00
  - reservoir: searched
    parameter: delay
    value: 17.00
    size: 40
    inputs: 4
    draws: 10
    mean_mc: 14.51
    std_mc: 0.76
    bound: 40.00
  - reservoir: searched
    parameter: delay
    value: 18.00
    size: 40
    inputs: 4
    draws: 10
    mean_mc: 13.60
    std_mc: 0.37
    bound: 40.00
  - reservoir: searched
    parameter: delay
    value: 19.00
    size: 20
    inputs: 4
    draws: 10
    mean_mc: 5.05
    std_mc: 0.55
    bound: 20.00
  - reservoir: searched
    parameter: delay
    value: 20.00
    size: 200
    inputs: 4
    draws: 10
    mean_mc: 8.63
    std_mc: 0.45
    bound: 200.00
  - reservoir: searched
    parameter: delay
    value: 21.00
    size: 100
    inputs: 4
    draws: 10
    mean_mc: 0.21
    std_mc: 0.09
    bound: 100.00
  - reservoir: searched
    parameter: delay
    value: 22.00
    size: 100
    inputs: 4
    draws: 10
    mean_mc: 6.20
    std_mc: 0.64
    bound: 100.00
  - reservoir: searched
    parameter: delay
    value: 23.00
    size: 40
    inputs: 4
    draws: 10
    mean_mc: 9.59
    std_mc: 0.33
    bound: 40.00
  - reservoir: searched
    parameter: delay
    value: 24.00
    size: 100
    inputs: 4
    draws: 10
    mean_mc: 6.81
    std_mc: 0.21
    bound: 100.00
  - reservoir: searched
    parameter: delay
    value: 25.00
    size: 10
    inputs: 4
    draws: 10
    mean_mc: 6.07
    std_mc: 1.43
    bound: 10.00
  - reservoir: searched
    parameter: delay
    value: 26.00
    size: 100
    inputs: 4
    draws: 10
    mean_mc: 6.67
    std_mc: 0.34
    bound: 100.00
  - reservoir: searched
    parameter: delay
    value: 27.00
    size: 30
    inputs: 4
    draws: 10
    mean_mc: 3.06
    std_mc: 0.30
    bound: 30.00
  - reservoir: searched
    parameter: delay
    value: 28.00
    size: 50
    inputs: 4
    draws: 10
    mean_mc: 5.31
    std_mc: 0.63
    bound: 50.00
  - reservoir: searched
    parameter: delay
    value: 29.00
    size: 100
    inputs: 4
    draws: 10
    mean_mc: 7.67
    std_mc: 0.08
    bound: 100.00
  - reservoir: searched
    parameter: delay
    value: 30.00
    size: 10
    inputs: 4
    draws: 10
    mean_mc: 2.28
    std_mc: 0.83
    bound: 10.00
  - reservoir: size
    parameter: size
    value: 10.00
    size: 10
    inputs: 1
    draws: 10
    mean_mc: 2.24
    std_mc: 0.22
    bound: 10.00
  - reservoir: size
    parameter: size
    value: 20.00
    size: 20
    inputs: 1
    draws: 10
    mean_mc: 2.73
    std_mc: 0.20
    bound: 20.00
  - reservoir: size
    parameter: size
    value: 50.00
    size: 50
    inputs: 1
    draws: 10
    mean_mc: 2.97
    std_mc: 0.23
    bound: 50.00
  - reservoir: size
    parameter: size
    value: 100.00
    size: 100
    inputs: 1
    draws: 10
    mean_mc: 3.10
    std_mc: 0.22
    bound: 100.00
  - reservoir: size
    parameter: size
    value: 200.00
    size: 200
    inputs: 1
    draws: 10
    mean_mc: 3.08
    std_mc: 0.19
    bound: 200.00
  - reservoir: size
    parameter: size
    value: 1000.00
    size: 1000
    inputs: 1
    draws: 10
    mean_mc: 3.65
    std_mc: 0.18
    bound: 1000.00
  - reservoir: size-4-inputs
    parameter: size
    value: 10.00
    size: 10
    inputs: 4
    draws: 10
    mean_mc: 3.70
    std_mc: 0.40
    bound: 10.00
  - reservoir: size-4-inputs
    parameter: size
    value: 20.00
    size: 20
    inputs: 4
    draws: 10
    mean_mc: 5.02
    std_mc: 0.50
    bound: 20.00
  - reservoir: size-4-inputs
    parameter: size
    value: 50.00
    size: 50
    inputs: 4
    draws: 10
    mean_mc: 7.26
    std_mc: 0.24
    bound: 50.00
  - reservoir: size-4-inputs
    parameter: size
    value: 100.00
    size: 100
    inputs: 4
    draws: 10
    mean_mc: 7.87
    std_mc: 0.28
    bound: 100.00
  - reservoir: size-4-inputs
    parameter: size
    value: 200.00
    size: 200
    inputs: 4
    draws: 10
    mean_mc: 9.41
    std_mc: 0.27
    bound: 200.00
  - reservoir: size-4-inputs
    parameter: size
    value: 1000.00
    size: 1000
    inputs: 4
    draws: 10
    mean_mc: 8.97
    std_mc: 0.29
    bound: 1000.00
  - reservoir: spectral-radius
    parameter: spectral_radius
    value: 0.10
    size: 20
    inputs: 1
    draws: 10
    mean_mc: 1.84
    std_mc: 0.20
    bound: 20.00
  - reservoir: spectral-radius
    parameter: spectral_radius
    value: 0.20
    size: 20
    inputs: 1
    draws: 10
    mean_mc: 2.05
    std_mc: 0.10
    bound: 20.00
  - reservoir: spectral-radius
    parameter: spectral_radius
    value: 0.40
    size: 20
    inputs: 1
    draws: 10
    mean_mc: 2.56
    std_mc: 0.17
    bound: 20.00
  - reservoir: spectral-radius
    parameter: spectral_radius
    value: 0.60
    size: 20
    inputs: 1
    draws: 10
    mean_mc: 2.87
    std_mc: 0.13
    bound: 20.00
  - reservoir: spectral-radius
    parameter: spectral_radius
    value: 0.80
    size: 20
    inputs: 1
    draws: 10
    mean_mc: 3.49
    std_mc: 0.27
    bound: 20.00
  - reservoir: spectral-radius
    parameter: spectral_radius
    value: 0.90
    size: 20
    inputs: 1
    draws: 10
    mean_mc: 3.61
    std_mc: 0.20
    bound: 20.00
  - reservoir: spectral-radius
    parameter: spectral_radius
    value: 0.95
    size: 20
    inputs: 1
    draws: 10
    mean_mc: 3.61
    std_mc: 0.37
    bound: 20.00
  - reservoir: spectral-radius
    parameter: spectral_radius
    value: 0.99
    size: 20
    inputs: 1
    draws: 10
    mean_mc: 3.67
    std_mc: 0.30
    bound: 20.00
  - reservoir: leaking-rate
    parameter: leaking_rate
    value: 0.05
    size: 20
    inputs: 1
    draws: 10
    mean_mc: 1.81
    std_mc: 0.23
    bound: 20.00
  - reservoir: leaking-rate
    parameter: leaking_rate
    value: 0.10
    size: 20
    inputs: 1
    draws: 10
    mean_mc: 2.42
    std_mc: 0.37
    bound: 20.00
  - reservoir: leaking-rate
    parameter: leaking_rate
    value: 0.20
    size: 20
    inputs: 1
    draws: 10
    mean_mc: 2.29
    std_mc: 0.26
    bound: 20.00
  - reservoir: leaking-rate
    parameter: leaking_rate
    value: 0.50
    size: 20
    inputs: 1
    draws: 10
    mean_mc: 2.65
    std_mc: 0.26
    bound: 20.00
  - reservoir: leaking-rate
    parameter: leaking_rate
    value: 0.80
    size: 20
    inputs: 1
    draws: 10
    mean_mc: 3.02
    std_mc: 0.12
    bound: 20.00
  - reservoir: leaking-rate
    parameter: leaking_rate
    value: 1.00
    size: 20
    inputs: 1
    draws: 10
    mean_mc: 3.30
    std_mc: 0.25
    bound: 20.00
  - reservoir: orthogonal
    parameter: -
    value: null
    size: 20
    inputs: 1
    draws: 10
    mean_mc: 2.77
    std_mc: 0.28
    bound: 20.00
  - reservoir: tanh-100
    parameter: -
    value: null
    size: 100
    inputs: 1
    draws: 10
    mean_mc: 14.39
    std_mc: 1.14
    bound: 100.00
