# fig5.5 (full profile): the numbers its figure shows; floats to 2 decimals
target: fig5.5
profile: full
selection: "0 of 4200 configurations reached 80 % (best: 20 %); shown instead: each delay's best quarter by mean goal reach (710)"
tenths_of_the_range:
  - parameter: spectral radius ρ
    all: [390, 440, 387, 443, 429, 420, 452, 408, 408, 423]
    selected: [57, 77, 66, 84, 80, 49, 74, 69, 73, 81]
  - parameter: leaking rate a
    all: [465, 412, 408, 392, 430, 423, 409, 405, 382, 474]
    selected: [79, 78, 77, 59, 57, 87, 66, 71, 50, 86]
  - parameter: reservoir sparsity
    all: [0, 0, 533, 507, 549, 520, 524, 463, 545, 559]
    selected: [0, 0, 92, 77, 97, 81, 90, 65, 97, 111]
  - parameter: input sparsity
    all: [0, 0, 538, 517, 497, 482, 490, 509, 556, 611]
    selected: [0, 0, 73, 77, 86, 84, 74, 98, 102, 116]
