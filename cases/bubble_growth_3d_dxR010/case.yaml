name: bubble_growth_3d_dxR010
description: >
  Gas bubble growing in a viscous melt, thesis Table 6.2 (Section 6.4), dx/R = 0.1.
  Box 0.05 m, initial radius 0.01 m, Morris EoS in both phases, laminar viscosity 0.01 m^2/s,
  sigma 0.5 N/m, no gravity. The thesis inserts 2.74e-6 kg of gas over 0.05 s (gas insertion
  is added to this case by the bubble-growth issue).
dimension: 3
spacing: 0.001
lattice: sc
kernel: wendland
h_coefficient: 1.3
domain: {min: [0, 0, 0], max: [0.05, 0.05, 0.05]}
gravity: [0, 0, 0]
phases:
  - {name: melt, eos: morris, rho0: 1000, sound_speed: 5, viscosity: {model: laminar, nu: 0.01}}
  - {name: gas, eos: morris, rho0: 1.9, sound_speed: 30, viscosity: {model: laminar, nu: 0.01}}
surface_tension:
  - {phases: [melt, gas], sigma: 0.5}
boundary: {phase: melt, density_update_interval: 1}
continuity: multiphase
track_bubble: {phase: gas}
time: {scheme: predictor_corrector, end: 0.05, output_interval: 0.001, dt_initial: 1.0e-5, cfl: 0.2}
seed: 2015
fluid:
  - {phase: melt, box: {min: [0, 0, 0], max: [0.05, 0.05, 0.05]}}
  - {phase: gas, sphere: {centre: [0.025, 0.025, 0.025], radius: 0.01}}
walls:
  container: [x-, x+, y-, y+, z-, z+]
