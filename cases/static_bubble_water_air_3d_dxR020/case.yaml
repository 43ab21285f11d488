name: static_bubble_water_air_3d_dxR020
description: >
  Static air bubble in water, thesis Table 6.1 (Section 6.2), 3-D, dx/R = 0.2. Box 0.1 m, radius 0.02 m, sigma 0.07 N/m, no gravity.
  Target pressure jump 2 sigma/R = 7 Pa (Young-Laplace for 3-D; the thesis printed sigma/R).
dimension: 3
spacing: 0.004
lattice: sc
kernel: wendland
h_coefficient: 1.3
domain: {min: [0, 0, 0], max: [0.1, 0.1, 0.1]}
gravity: [0, 0, 0]
phases:
  - {name: water, eos: tait, rho0: 1000, sound_speed: 50, gamma: 7,
     viscosity: {model: artificial, alpha: 0.1}}
  - {name: air, eos: tait, rho0: 1.25, sound_speed: 200, gamma: 1.4,
     viscosity: {model: artificial, alpha: 1.0}}
surface_tension:
  - {phases: [water, air], sigma: 0.07}
boundary: {phase: water, density_update_interval: 1}
continuity: multiphase
track_bubble: {phase: air}
time: {scheme: predictor_corrector, end: 0.2, output_interval: 0.005, dt_initial: 1.0e-5, cfl: 0.2}
fluid:
  - {phase: water, box: {min: [0, 0, 0], max: [0.1, 0.1, 0.1]}}
  - {phase: air, sphere: {centre: [0.05, 0.05, 0.05], radius: 0.02}}
walls:
  container: [x-, x+, y-, y+, z-, z+]
