# fig5.4 (default profile): the numbers its figure shows; floats to 2 decimals
target: fig5.4
profile: default
selection: "0 of 144 configurations reached 80 % (best 31 %): the best 36 by mean goal reach instead"
pearson:
  spectral rad. ρ: [1.00, 0.27, 0.13, -0.27, 0.49, 0.28, -0.17]
  leaking rate a: [0.27, 1.00, 0.46, 0.04, 0.12, 0.40, -0.17]
  size N: [0.13, 0.46, 1.00, -0.03, -0.08, -0.12, 0.10]
  W sparsity: [-0.27, 0.04, -0.03, 1.00, -0.10, 0.06, -0.02]
  W_in sparsity: [0.49, 0.12, -0.08, -0.10, 1.00, 0.50, -0.33]
  delay d: [0.28, 0.40, -0.12, 0.06, 0.50, 1.00, -0.37]
  goal reach: [-0.17, -0.17, 0.10, -0.02, -0.33, -0.37, 1.00]
