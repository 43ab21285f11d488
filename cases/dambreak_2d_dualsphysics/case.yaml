name: dambreak_2d_dualsphysics
description: >
  The 2-D dam break matched to DualSPHysics's 2-D dam-break example for the speed comparison
  of the benchmark (issue 16): a water column 1 x 2 m at one end of a 3.99 x 3 m tank,
  dp = 0.01 m (100 x 200 = 20,000 fluid particles), Wendland kernel with h = sqrt(2) dp
  (DualSPHysics's coefh 1.0 on the diagonal), c0 = 88.37 m/s, Tait gamma 7, artificial
  viscosity alpha 0.02, symplectic, no density filter. A performance case: no validation
  target.
dimension: 2
spacing: 0.01
lattice: sc
kernel: wendland
h_coefficient: 1.0
h_reference: diagonal
domain: {min: [0, 0], max: [3.99, 3]}
gravity: [0, -9.81]
phases:
  - {name: water, eos: tait, rho0: 1000, sound_speed: 88.37, gamma: 7,
     viscosity: {model: artificial, alpha: 0.02}}
boundary: {phase: water}
time: {scheme: symplectic, end: 1.0, output_interval: 0.05, dt_initial: 1.0e-5, cfl: 0.2}
fluid:
  - {phase: water, box: {min: [0, 0], max: [1, 2]}, hydrostatic_surface: 2}
walls:
  container: [x-, x+, z-]
