# tab5.1 (full profile): the numbers its figure shows; floats to 2 decimals
target: tab5.1
profile: full
search_space:
  - parameter: spectral radius
    values: [0, 1]
    optimized: true
    only_with_readout: 
    config_key: memory.spectral_radius
  - parameter: leaking rate
    values: (0, 1]
    optimized: true
    only_with_readout: 
    config_key: memory.leaking_rate
  - parameter: reservoir size
    values: {10, 20, 30, 40, 50, 100, 200}
    optimized: true
    only_with_readout: 
    config_key: memory.size
  - parameter: transition steps
    values: {5 % of the cycles, 10 % of the cycles}
    optimized: false
    only_with_readout: 
    config_key: memory.washout
  - parameter: regularization coefficient
    values: [1e-3, 1e3], log scale
    optimized: true
    only_with_readout: ridge
    config_key: readout.regularization
  - parameter: activation function
    values: {logistic, tanh, relu}
    optimized: true
    only_with_readout: 
    config_key: memory.activation
  - parameter: input weight sparsity
    values: [0.2, 1)
    optimized: true
    only_with_readout: 
    config_key: memory.input_sparsity
  - parameter: reservoir weight sparsity
    values: [0.2, 1)
    optimized: true
    only_with_readout: 
    config_key: memory.reservoir_sparsity
