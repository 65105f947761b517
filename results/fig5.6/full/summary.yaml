# fig5.6 (full profile): the numbers its figure shows; floats to 2 decimals
target: fig5.6
profile: full
selection: "0 of 4200 configurations reached 80 % (best 20 %): the best 1050 by mean goal reach instead"
mean_goal_reach_by_tenth:
  - parameter: spectral radius ρ
    - { bin_centre: 0.05, mean: 1.93, std: 1.08, n: 80 }
    - { bin_centre: 0.15, mean: 2.39, std: 1.13, n: 121 }
    - { bin_centre: 0.25, mean: 2.04, std: 1.12, n: 126 }
    - { bin_centre: 0.35, mean: 2.09, std: 1.23, n: 137 }
    - { bin_centre: 0.45, mean: 2.17, std: 1.21, n: 110 }
    - { bin_centre: 0.55, mean: 2.23, std: 1.14, n: 104 }
    - { bin_centre: 0.65, mean: 1.95, std: 0.99, n: 124 }
    - { bin_centre: 0.75, mean: 2.14, std: 1.19, n: 80 }
    - { bin_centre: 0.85, mean: 2.02, std: 1.06, n: 81 }
    - { bin_centre: 0.95, mean: 2.18, std: 1.00, n: 87 }
  - parameter: leaking rate a
    - { bin_centre: 0.05, mean: 2.00, std: 1.19, n: 103 }
    - { bin_centre: 0.15, mean: 2.39, std: 1.15, n: 104 }
    - { bin_centre: 0.25, mean: 2.18, std: 1.11, n: 117 }
    - { bin_centre: 0.35, mean: 2.10, std: 1.11, n: 86 }
    - { bin_centre: 0.45, mean: 2.09, std: 1.14, n: 96 }
    - { bin_centre: 0.55, mean: 2.05, std: 1.15, n: 145 }
    - { bin_centre: 0.65, mean: 2.00, std: 1.07, n: 105 }
    - { bin_centre: 0.75, mean: 1.95, std: 1.05, n: 100 }
    - { bin_centre: 0.85, mean: 2.19, std: 1.07, n: 99 }
    - { bin_centre: 0.95, mean: 2.25, std: 1.19, n: 95 }
  - parameter: reservoir sparsity
    - { bin_centre: 0.25, mean: 2.01, std: 1.09, n: 118 }
    - { bin_centre: 0.35, mean: 1.98, std: 1.06, n: 138 }
    - { bin_centre: 0.45, mean: 1.91, std: 1.05, n: 145 }
    - { bin_centre: 0.55, mean: 1.87, std: 1.01, n: 127 }
    - { bin_centre: 0.65, mean: 1.96, std: 1.12, n: 126 }
    - { bin_centre: 0.75, mean: 2.14, std: 1.09, n: 105 }
    - { bin_centre: 0.85, mean: 2.23, std: 1.09, n: 122 }
    - { bin_centre: 0.95, mean: 2.69, std: 1.22, n: 169 }
  - parameter: input sparsity
    - { bin_centre: 0.25, mean: 2.21, std: 1.18, n: 124 }
    - { bin_centre: 0.35, mean: 2.25, std: 1.18, n: 103 }
    - { bin_centre: 0.45, mean: 2.44, std: 1.28, n: 128 }
    - { bin_centre: 0.55, mean: 2.17, std: 1.01, n: 137 }
    - { bin_centre: 0.65, mean: 2.15, std: 1.03, n: 108 }
    - { bin_centre: 0.75, mean: 1.98, std: 1.05, n: 141 }
    - { bin_centre: 0.85, mean: 1.99, std: 1.06, n: 178 }
    - { bin_centre: 0.95, mean: 1.83, std: 1.14, n: 131 }
