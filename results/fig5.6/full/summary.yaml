# fig5.6 (full profile): the numbers its figure shows; floats to 2 decimals
target: fig5.6
profile: full
selection: "0 of 4200 configurations reached 80 % (best: 20 %); shown instead: each delay's best quarter by mean goal reach (710)"
mean_goal_reach_by_tenth:
  - parameter: spectral radius ρ
    - { bin_centre: 0.05, mean: 0.98, std: 1.24, n: 57 }
    - { bin_centre: 0.15, mean: 1.55, std: 1.65, n: 77 }
    - { bin_centre: 0.25, mean: 1.32, std: 1.48, n: 66 }
    - { bin_centre: 0.35, mean: 1.28, std: 1.59, n: 84 }
    - { bin_centre: 0.45, mean: 1.54, std: 1.58, n: 80 }
    - { bin_centre: 0.55, mean: 1.57, std: 1.65, n: 49 }
    - { bin_centre: 0.65, mean: 1.28, std: 1.36, n: 74 }
    - { bin_centre: 0.75, mean: 0.88, std: 1.48, n: 69 }
    - { bin_centre: 0.85, mean: 0.69, std: 1.29, n: 73 }
    - { bin_centre: 0.95, mean: 0.62, std: 1.10, n: 81 }
  - parameter: leaking rate a
    - { bin_centre: 0.05, mean: 0.88, std: 1.25, n: 79 }
    - { bin_centre: 0.15, mean: 1.38, std: 1.57, n: 78 }
    - { bin_centre: 0.25, mean: 1.44, std: 1.57, n: 77 }
    - { bin_centre: 0.35, mean: 0.99, std: 1.41, n: 59 }
    - { bin_centre: 0.45, mean: 1.15, std: 1.60, n: 57 }
    - { bin_centre: 0.55, mean: 1.41, std: 1.53, n: 87 }
    - { bin_centre: 0.65, mean: 1.09, std: 1.39, n: 66 }
    - { bin_centre: 0.75, mean: 0.93, std: 1.31, n: 71 }
    - { bin_centre: 0.85, mean: 1.29, std: 1.52, n: 50 }
    - { bin_centre: 0.95, mean: 1.04, std: 1.56, n: 86 }
  - parameter: reservoir sparsity
    - { bin_centre: 0.25, mean: 0.88, std: 1.25, n: 92 }
    - { bin_centre: 0.35, mean: 0.85, std: 1.34, n: 77 }
    - { bin_centre: 0.45, mean: 0.88, std: 1.18, n: 97 }
    - { bin_centre: 0.55, mean: 1.00, std: 1.22, n: 81 }
    - { bin_centre: 0.65, mean: 1.11, std: 1.41, n: 90 }
    - { bin_centre: 0.75, mean: 0.96, std: 1.49, n: 65 }
    - { bin_centre: 0.85, mean: 1.19, std: 1.48, n: 97 }
    - { bin_centre: 0.95, mean: 2.13, std: 1.81, n: 111 }
  - parameter: input sparsity
    - { bin_centre: 0.25, mean: 1.21, std: 1.62, n: 73 }
    - { bin_centre: 0.35, mean: 1.22, std: 1.64, n: 77 }
    - { bin_centre: 0.45, mean: 1.44, std: 1.79, n: 86 }
    - { bin_centre: 0.55, mean: 1.38, std: 1.49, n: 84 }
    - { bin_centre: 0.65, mean: 0.91, std: 1.34, n: 74 }
    - { bin_centre: 0.75, mean: 1.08, std: 1.30, n: 98 }
    - { bin_centre: 0.85, mean: 1.25, std: 1.48, n: 102 }
    - { bin_centre: 0.95, mean: 0.90, std: 1.19, n: 116 }
