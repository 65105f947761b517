# fig5.4 (default profile): the numbers its figure shows; floats to 2 decimals
target: fig5.4
profile: default
selection: "0 of 288 configurations reached 80 % (best 31 %): the best 72 by mean goal reach instead"
pearson:
  spectral rad. ρ: [1.00, 0.16, -0.04, -0.22, 0.18, -0.12, -0.17]
  leaking rate a: [0.16, 1.00, 0.15, -0.03, 0.23, 0.15, -0.05]
  size N: [-0.04, 0.15, 1.00, 0.19, -0.23, 0.27, -0.19]
  W sparsity: [-0.22, -0.03, 0.19, 1.00, -0.08, 0.06, 0.03]
  W_in sparsity: [0.18, 0.23, -0.23, -0.08, 1.00, 0.19, -0.09]
  delay d: [-0.12, 0.15, 0.27, 0.06, 0.19, 1.00, -0.41]
  goal reach: [-0.17, -0.05, -0.19, 0.03, -0.09, -0.41, 1.00]
