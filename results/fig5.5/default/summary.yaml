# fig5.5 (default profile): the numbers its figure shows; floats to 2 decimals
target: fig5.5
profile: default
selection: "0 of 288 configurations reached 80 % (best 31 %): the best 72 by mean goal reach instead"
tenths_of_the_range:
  - parameter: spectral radius ρ
    all: [29, 25, 31, 31, 21, 28, 33, 30, 32, 28]
    selected: [9, 8, 16, 6, 3, 6, 3, 6, 7, 8]
  - parameter: leaking rate a
    all: [26, 27, 28, 31, 28, 27, 26, 33, 22, 40]
    selected: [7, 9, 13, 6, 8, 3, 3, 8, 6, 9]
  - parameter: reservoir sparsity
    all: [0, 0, 45, 32, 45, 31, 38, 38, 33, 26]
    selected: [0, 0, 9, 5, 10, 4, 10, 12, 13, 9]
  - parameter: input sparsity
    all: [0, 0, 39, 32, 34, 33, 41, 28, 42, 39]
    selected: [0, 0, 8, 8, 7, 8, 12, 10, 12, 7]
