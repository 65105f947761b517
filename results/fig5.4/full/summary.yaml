# fig5.4 (full profile): the numbers its figure shows; floats to 2 decimals
target: fig5.4
profile: full
selection: "0 of 4200 configurations reached 80 % (best 20 %): the best 1050 by mean goal reach instead"
pearson:
  spectral rad. ρ: [1.00, -0.01, -0.04, -0.05, 0.02, -0.02, -0.01]
  leaking rate a: [-0.01, 1.00, -0.05, -0.04, 0.06, 0.01, -0.01]
  size N: [-0.04, -0.05, 1.00, 0.07, -0.06, -0.04, 0.09]
  W sparsity: [-0.05, -0.04, 0.07, 1.00, 0.02, -0.13, 0.19]
  W_in sparsity: [0.02, 0.06, -0.06, 0.02, 1.00, 0.16, -0.13]
  delay d: [-0.02, 0.01, -0.04, -0.13, 0.16, 1.00, -0.79]
  goal reach: [-0.01, -0.01, 0.09, 0.19, -0.13, -0.79, 1.00]
