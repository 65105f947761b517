# fig5.5 (default profile): the numbers its figure shows; floats to 2 decimals
target: fig5.5
profile: default
selection: "0 of 144 configurations reached 80 % (best 31 %): the best 36 by mean goal reach instead"
tenths_of_the_range:
  - parameter: spectral radius ρ
    all: [9, 15, 10, 13, 10, 15, 18, 17, 21, 16]
    selected: [4, 3, 4, 3, 3, 3, 1, 4, 6, 5]
  - parameter: leaking rate a
    all: [9, 9, 21, 14, 14, 10, 13, 15, 8, 31]
    selected: [2, 3, 10, 4, 2, 0, 2, 4, 2, 7]
  - parameter: reservoir sparsity
    all: [0, 0, 21, 15, 22, 18, 23, 17, 15, 13]
    selected: [0, 0, 4, 4, 7, 2, 6, 5, 4, 4]
  - parameter: input sparsity
    all: [0, 0, 21, 12, 16, 19, 19, 11, 22, 24]
    selected: [0, 0, 4, 3, 5, 5, 5, 5, 3, 6]
