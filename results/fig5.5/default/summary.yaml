# fig5.5 (default profile): the numbers its figure shows; floats to 2 decimals
target: fig5.5
profile: default
selection: "0 of 288 configurations reached 80 % (best: 31 %); shown instead: each delay's best quarter by mean goal reach (60)"
tenths_of_the_range:
  - parameter: spectral radius ρ
    all: [29, 25, 31, 31, 21, 28, 33, 30, 32, 28]
    selected: [6, 6, 8, 5, 4, 3, 6, 10, 7, 5]
  - parameter: leaking rate a
    all: [26, 27, 28, 31, 28, 27, 26, 33, 22, 40]
    selected: [7, 8, 8, 5, 5, 6, 2, 4, 5, 10]
  - parameter: reservoir sparsity
    all: [0, 0, 45, 32, 45, 31, 38, 38, 33, 26]
    selected: [0, 0, 10, 7, 6, 6, 9, 8, 11, 3]
  - parameter: input sparsity
    all: [0, 0, 39, 32, 34, 33, 41, 28, 42, 39]
    selected: [0, 0, 8, 5, 7, 7, 7, 9, 12, 5]
