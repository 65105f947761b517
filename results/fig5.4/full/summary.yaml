# fig5.4 (full profile): the numbers its figure shows; floats to 2 decimals
target: fig5.4
profile: full
selection: "0 of 4200 configurations reached 80 % (best: 20 %); shown instead: each delay's best quarter by mean goal reach (710)"
pearson:
  spectral rad. ρ: [1.00, 0.10, 0.00, -0.04, -0.10, 0.17, -0.15]
  leaking rate a: [0.10, 1.00, 0.04, 0.03, 0.07, 0.02, -0.02]
  size N: [0.00, 0.04, 1.00, 0.08, 0.06, -0.07, 0.09]
  W sparsity: [-0.04, 0.03, 0.08, 1.00, 0.09, -0.19, 0.23]
  W_in sparsity: [-0.10, 0.07, 0.06, 0.09, 1.00, -0.03, -0.07]
  delay d: [0.17, 0.02, -0.07, -0.19, -0.03, 1.00, -0.86]
  goal reach: [-0.15, -0.02, 0.09, 0.23, -0.07, -0.86, 1.00]
