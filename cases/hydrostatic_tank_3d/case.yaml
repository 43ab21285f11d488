name: hydrostatic_tank_3d
description: >
  Water at rest in an open tank, 3-D (coarse). Target: p = rho0 g (H - z) within 2 % after
  settling
  (time-averaged over the last 0.5 s; alpha 0.3 as SPHysics Case 1 damps the start-up sound waves). Tank 0.2 m x 0.2 m, water depth H = 0.2 m, dx = 0.01 m.
dimension: 3
spacing: 0.01
lattice: sc
kernel: wendland
h_coefficient: 1.3
domain: {min: [0, 0, 0], max: [0.2, 0.2, 0.25]}
gravity: [0, 0, -9.81]
phases:
  - {name: water, eos: tait, rho0: 1000, sound_speed: {coefficient: 10, depth: 0.2},
     viscosity: {model: artificial, alpha: 0.3}}
boundary: {phase: water, density_update_interval: 1}
time: {scheme: predictor_corrector, end: 1.5, output_interval: 0.05, dt_initial: 1.0e-5, cfl: 0.2}
fluid:
  - {phase: water, box: {min: [0, 0, 0], max: [0.2, 0.2, 0.2]}, hydrostatic_surface: 0.2}
walls:
  container: [x-, x+, y-, y+, z-]
