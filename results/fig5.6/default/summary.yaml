# fig5.6 (default profile): the numbers its figure shows; floats to 2 decimals
target: fig5.6
profile: default
selection: "0 of 288 configurations reached 80 % (best 31 %): the best 72 by mean goal reach instead"
mean_goal_reach_by_tenth:
  - parameter: spectral radius ρ
    - { bin_centre: 0.05, mean: 3.67, std: 0.43, n: 9 }
    - { bin_centre: 0.15, mean: 3.52, std: 0.43, n: 8 }
    - { bin_centre: 0.25, mean: 3.65, std: 0.41, n: 16 }
    - { bin_centre: 0.35, mean: 3.55, std: 0.60, n: 6 }
    - { bin_centre: 0.45, mean: 3.87, std: 0.73, n: 3 }
    - { bin_centre: 0.55, mean: 3.35, std: 0.43, n: 6 }
    - { bin_centre: 0.65, mean: 3.61, std: 0.52, n: 3 }
    - { bin_centre: 0.75, mean: 3.80, std: 0.55, n: 6 }
    - { bin_centre: 0.85, mean: 3.34, std: 0.65, n: 7 }
    - { bin_centre: 0.95, mean: 3.29, std: 0.44, n: 8 }
  - parameter: leaking rate a
    - { bin_centre: 0.05, mean: 3.41, std: 0.38, n: 7 }
    - { bin_centre: 0.15, mean: 3.78, std: 0.47, n: 9 }
    - { bin_centre: 0.25, mean: 3.69, std: 0.56, n: 13 }
    - { bin_centre: 0.35, mean: 3.38, std: 0.45, n: 6 }
    - { bin_centre: 0.45, mean: 3.36, std: 0.41, n: 8 }
    - { bin_centre: 0.55, mean: 3.56, std: 0.54, n: 3 }
    - { bin_centre: 0.65, mean: 3.44, std: 0.33, n: 3 }
    - { bin_centre: 0.75, mean: 3.48, std: 0.63, n: 8 }
    - { bin_centre: 0.85, mean: 3.91, std: 0.11, n: 6 }
    - { bin_centre: 0.95, mean: 3.41, std: 0.56, n: 9 }
  - parameter: reservoir sparsity
    - { bin_centre: 0.25, mean: 3.62, std: 0.49, n: 9 }
    - { bin_centre: 0.35, mean: 3.83, std: 0.61, n: 5 }
    - { bin_centre: 0.45, mean: 3.29, std: 0.41, n: 10 }
    - { bin_centre: 0.55, mean: 3.77, std: 0.37, n: 4 }
    - { bin_centre: 0.65, mean: 3.26, std: 0.43, n: 10 }
    - { bin_centre: 0.75, mean: 3.72, std: 0.42, n: 12 }
    - { bin_centre: 0.85, mean: 3.65, std: 0.53, n: 13 }
    - { bin_centre: 0.95, mean: 3.51, std: 0.52, n: 9 }
  - parameter: input sparsity
    - { bin_centre: 0.25, mean: 3.63, std: 0.50, n: 8 }
    - { bin_centre: 0.35, mean: 3.61, std: 0.61, n: 8 }
    - { bin_centre: 0.45, mean: 3.50, std: 0.54, n: 7 }
    - { bin_centre: 0.55, mean: 3.53, std: 0.59, n: 8 }
    - { bin_centre: 0.65, mean: 3.57, std: 0.46, n: 12 }
    - { bin_centre: 0.75, mean: 3.67, std: 0.52, n: 10 }
    - { bin_centre: 0.85, mean: 3.49, std: 0.38, n: 12 }
    - { bin_centre: 0.95, mean: 3.40, std: 0.54, n: 7 }
