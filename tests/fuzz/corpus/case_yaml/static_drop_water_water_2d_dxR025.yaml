name: static_drop_water_water_2d_dxR025
description: >
  Static water-water drop, thesis Table 6.1 (Section 6.2), 2-D, dx/R = 0.25. Box 0.1 m, radius 0.02 m, sigma 0.5 N/m, no gravity.
  Target pressure jump sigma/R = 25 Pa (Young-Laplace for 2-D; the thesis printed sigma/R).
dimension: 2
spacing: 0.005
lattice: sc
kernel: wendland
h_coefficient: 1.3
domain: {min: [0, 0], max: [0.1, 0.1]}
gravity: [0, 0]
phases:
  - {name: water, eos: tait, rho0: 1000, sound_speed: 50, gamma: 7,
     viscosity: {model: artificial, alpha: 0.1}}
  - {name: drop, eos: tait, rho0: 1000, sound_speed: 50, gamma: 7,
     viscosity: {model: artificial, alpha: 0.1}}
surface_tension:
  - {phases: [water, drop], sigma: 0.5}
boundary: {phase: water, density_update_interval: 1}
continuity: multiphase
time: {scheme: predictor_corrector, end: 0.1, output_interval: 0.002, dt_initial: 1.0e-5, cfl: 0.2}
fluid:
  - {phase: water, box: {min: [0, 0], max: [0.1, 0.1]}}
  - {phase: drop, circle: {centre: [0.05, 0.05], radius: 0.02}}
walls:
  container: [x-, x+, z-, z+]
