# fig5.6 (default profile): the numbers its figure shows; floats to 2 decimals
target: fig5.6
profile: default
selection: "0 of 144 configurations reached 80 % (best 31 %): the best 36 by mean goal reach instead"
mean_goal_reach_by_tenth:
  - parameter: spectral radius ρ
    - { bin_centre: 0.05, mean: 3.77, std: 0.54, n: 4 }
    - { bin_centre: 0.15, mean: 3.67, std: 0.38, n: 3 }
    - { bin_centre: 0.25, mean: 3.56, std: 0.68, n: 4 }
    - { bin_centre: 0.35, mean: 3.96, std: 0.54, n: 3 }
    - { bin_centre: 0.45, mean: 3.87, std: 0.73, n: 3 }
    - { bin_centre: 0.55, mean: 3.53, std: 0.60, n: 3 }
    - { bin_centre: 0.65, mean: 3.90, std: 0.00, n: 1 }
    - { bin_centre: 0.75, mean: 3.90, std: 0.64, n: 4 }
    - { bin_centre: 0.85, mean: 3.41, std: 0.68, n: 6 }
    - { bin_centre: 0.95, mean: 3.44, std: 0.49, n: 5 }
  - parameter: leaking rate a
    - { bin_centre: 0.05, mean: 3.88, std: 0.03, n: 2 }
    - { bin_centre: 0.15, mean: 3.92, std: 0.70, n: 3 }
    - { bin_centre: 0.25, mean: 3.81, std: 0.56, n: 10 }
    - { bin_centre: 0.35, mean: 3.39, std: 0.56, n: 4 }
    - { bin_centre: 0.45, mean: 3.22, std: 0.31, n: 2 }
    - { bin_centre: 0.65, mean: 3.41, std: 0.47, n: 2 }
    - { bin_centre: 0.75, mean: 3.83, std: 0.71, n: 4 }
    - { bin_centre: 0.85, mean: 3.99, std: 0.17, n: 2 }
    - { bin_centre: 0.95, mean: 3.42, std: 0.60, n: 7 }
  - parameter: reservoir sparsity
    - { bin_centre: 0.25, mean: 3.94, std: 0.49, n: 4 }
    - { bin_centre: 0.35, mean: 3.90, std: 0.68, n: 4 }
    - { bin_centre: 0.45, mean: 3.42, std: 0.43, n: 7 }
    - { bin_centre: 0.55, mean: 3.75, std: 0.64, n: 2 }
    - { bin_centre: 0.65, mean: 3.27, std: 0.48, n: 6 }
    - { bin_centre: 0.75, mean: 3.75, std: 0.61, n: 5 }
    - { bin_centre: 0.85, mean: 3.96, std: 0.60, n: 4 }
    - { bin_centre: 0.95, mean: 3.65, std: 0.65, n: 4 }
  - parameter: input sparsity
    - { bin_centre: 0.25, mean: 3.64, std: 0.59, n: 4 }
    - { bin_centre: 0.35, mean: 4.15, std: 0.44, n: 3 }
    - { bin_centre: 0.45, mean: 3.63, std: 0.59, n: 5 }
    - { bin_centre: 0.55, mean: 3.85, std: 0.52, n: 5 }
    - { bin_centre: 0.65, mean: 3.84, std: 0.54, n: 5 }
    - { bin_centre: 0.75, mean: 3.69, std: 0.64, n: 5 }
    - { bin_centre: 0.85, mean: 3.17, std: 0.24, n: 3 }
    - { bin_centre: 0.95, mean: 3.33, std: 0.55, n: 6 }
