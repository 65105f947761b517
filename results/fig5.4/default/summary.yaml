# fig5.4 (default profile): the numbers its figure shows; floats to 2 decimals
target: fig5.4
profile: default
selection: "0 of 288 configurations reached 80 % (best: 31 %); shown instead: each delay's best quarter by mean goal reach (60)"
pearson:
  spectral rad. ρ: [1.00, 0.16, -0.18, -0.11, -0.06, 0.19, -0.32]
  leaking rate a: [0.16, 1.00, 0.29, 0.21, 0.11, -0.20, 0.08]
  size N: [-0.18, 0.29, 1.00, 0.16, -0.28, -0.13, -0.02]
  W sparsity: [-0.11, 0.21, 0.16, 1.00, -0.04, -0.38, 0.29]
  W_in sparsity: [-0.06, 0.11, -0.28, -0.04, 1.00, -0.01, 0.13]
  delay d: [0.19, -0.20, -0.13, -0.38, -0.01, 1.00, -0.88]
  goal reach: [-0.32, 0.08, -0.02, 0.29, 0.13, -0.88, 1.00]
