name: hydrostatic_tank_2d
description: >
  Water at rest in an open tank, 2-D. Target: p = rho0 g (H - z) within 2 % after settling
  (time-averaged over the last 0.5 s; alpha 0.3 as SPHysics Case 1 damps the start-up sound waves).
  Tank 0.5 m wide, water depth H = 0.5 m, dx = 0.01 m.
dimension: 2
spacing: 0.01
lattice: sc
kernel: wendland
h_coefficient: 1.3
domain: {min: [0, 0], max: [0.5, 0.6]}
gravity: [0, -9.81]
phases:
  - {name: water, eos: tait, rho0: 1000, sound_speed: {coefficient: 10, depth: 0.5},
     viscosity: {model: artificial, alpha: 0.3}}
boundary: {phase: water, density_update_interval: 1}
time: {scheme: predictor_corrector, end: 2.0, output_interval: 0.05, dt_initial: 1.0e-5, cfl: 0.2}
fluid:
  - {phase: water, box: {min: [0, 0], max: [0.5, 0.5]}, hydrostatic_surface: 0.5}
walls:
  container: [x-, x+, z-]
