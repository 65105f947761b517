# fig5.3 (full profile): the numbers its figure shows; floats to 2 decimals
target: fig5.3
profile: full
matrices:
  - panel: normal
    size: 20
    spectral_radius: 0.54
    zero_fraction: 0.00
    frobenius_norm: 2.30
  - panel: orthogonal
    size: 20
    spectral_radius: 0.54
    zero_fraction: 0.40
    frobenius_norm: 2.37
