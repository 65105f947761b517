# fig5.6 (default profile): the numbers its figure shows; floats to 2 decimals
target: fig5.6
profile: default
selection: "0 of 288 configurations reached 80 % (best: 31 %); shown instead: each delay's best quarter by mean goal reach (60)"
mean_goal_reach_by_tenth:
  - parameter: spectral radius ρ
    - { bin_centre: 0.05, mean: 2.06, std: 2.18, n: 6 }
    - { bin_centre: 0.15, mean: 3.42, std: 0.58, n: 6 }
    - { bin_centre: 0.25, mean: 3.83, std: 0.42, n: 8 }
    - { bin_centre: 0.35, mean: 2.31, std: 2.12, n: 5 }
    - { bin_centre: 0.45, mean: 1.89, std: 2.23, n: 4 }
    - { bin_centre: 0.55, mean: 2.36, std: 2.10, n: 3 }
    - { bin_centre: 0.65, mean: 1.16, std: 1.72, n: 6 }
    - { bin_centre: 0.75, mean: 1.98, std: 2.04, n: 10 }
    - { bin_centre: 0.85, mean: 1.95, std: 1.86, n: 7 }
    - { bin_centre: 0.95, mean: 0.92, std: 1.83, n: 5 }
  - parameter: leaking rate a
    - { bin_centre: 0.05, mean: 0.86, std: 1.35, n: 7 }
    - { bin_centre: 0.15, mean: 3.39, std: 1.42, n: 8 }
    - { bin_centre: 0.25, mean: 3.16, std: 1.92, n: 8 }
    - { bin_centre: 0.35, mean: 0.91, std: 1.84, n: 5 }
    - { bin_centre: 0.45, mean: 2.17, std: 1.91, n: 5 }
    - { bin_centre: 0.55, mean: 1.20, std: 1.76, n: 6 }
    - { bin_centre: 0.65, mean: 0.07, std: 0.01, n: 2 }
    - { bin_centre: 0.75, mean: 2.96, std: 2.05, n: 4 }
    - { bin_centre: 0.85, mean: 3.91, std: 0.12, n: 5 }
    - { bin_centre: 0.95, mean: 2.23, std: 1.58, n: 10 }
  - parameter: reservoir sparsity
    - { bin_centre: 0.25, mean: 1.58, std: 1.98, n: 10 }
    - { bin_centre: 0.35, mean: 1.71, std: 2.11, n: 7 }
    - { bin_centre: 0.45, mean: 1.68, std: 1.80, n: 6 }
    - { bin_centre: 0.55, mean: 1.84, std: 1.99, n: 6 }
    - { bin_centre: 0.65, mean: 2.55, std: 1.47, n: 9 }
    - { bin_centre: 0.75, mean: 3.01, std: 1.82, n: 8 }
    - { bin_centre: 0.85, mean: 2.77, std: 1.80, n: 11 }
    - { bin_centre: 0.95, mean: 2.80, std: 2.39, n: 3 }
  - parameter: input sparsity
    - { bin_centre: 0.25, mean: 1.95, std: 2.04, n: 8 }
    - { bin_centre: 0.35, mean: 3.11, std: 1.81, n: 5 }
    - { bin_centre: 0.45, mean: 0.71, std: 1.63, n: 7 }
    - { bin_centre: 0.55, mean: 2.25, std: 2.09, n: 7 }
    - { bin_centre: 0.65, mean: 3.18, std: 1.51, n: 7 }
    - { bin_centre: 0.75, mean: 2.15, std: 2.02, n: 9 }
    - { bin_centre: 0.85, mean: 2.04, std: 1.78, n: 12 }
    - { bin_centre: 0.95, mean: 3.39, std: 0.58, n: 5 }
