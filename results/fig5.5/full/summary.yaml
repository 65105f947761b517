# fig5.5 (full profile): the numbers its figure shows; floats to 2 decimals
target: fig5.5
profile: full
selection: "0 of 4200 configurations reached 80 % (best 20 %): the best 1050 by mean goal reach instead"
tenths_of_the_range:
  - parameter: spectral radius ρ
    all: [390, 440, 387, 443, 429, 420, 452, 408, 408, 423]
    selected: [80, 121, 126, 137, 110, 104, 124, 80, 81, 87]
  - parameter: leaking rate a
    all: [465, 412, 408, 392, 430, 423, 409, 405, 382, 474]
    selected: [103, 104, 117, 86, 96, 145, 105, 100, 99, 95]
  - parameter: reservoir sparsity
    all: [0, 0, 533, 507, 549, 520, 524, 463, 545, 559]
    selected: [0, 0, 118, 138, 145, 127, 126, 105, 122, 169]
  - parameter: input sparsity
    all: [0, 0, 538, 517, 497, 482, 490, 509, 556, 611]
    selected: [0, 0, 124, 103, 128, 137, 108, 141, 178, 131]
