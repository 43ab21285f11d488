name: dambreak_3d_dualsphysics
description: >
  The 3-D dam break matched to DualSPHysics's CaseDambreak for the speed comparison of the
  benchmark (issue 16): a water column 0.4 x 0.658 x 0.3 m at one end of a 1.59 x 0.66 x
  0.4 m tank, dp = 1/120 m (48 x 79 x 36 = 136,512 fluid particles), Wendland kernel with
  h = sqrt(3) dp (DualSPHysics's coefh 1.0 on the diagonal), c0 = 33.83 m/s, Tait gamma 7,
  artificial viscosity alpha 0.1, symplectic, no density filter. A performance case: no
  validation target.
dimension: 3
spacing: 0.008333333333333333
lattice: sc
kernel: wendland
h_coefficient: 1.0
h_reference: diagonal
domain: {min: [0, 0, 0], max: [1.5916666666666667, 0.6583333333333333, 0.4]}  # 191 x 79 x 48 dp
gravity: [0, 0, -9.81]
phases:
  - {name: water, eos: tait, rho0: 1000, sound_speed: 33.83, gamma: 7,
     viscosity: {model: artificial, alpha: 0.1}}
boundary: {phase: water}
time: {scheme: symplectic, end: 1.0, output_interval: 0.05, dt_initial: 1.0e-5, cfl: 0.2}
fluid:
  - {phase: water, box: {min: [0, 0, 0], max: [0.4, 0.6583333333333333, 0.3]}, hydrostatic_surface: 0.3}
walls:
  container: [x-, x+, y-, y+, z-]
