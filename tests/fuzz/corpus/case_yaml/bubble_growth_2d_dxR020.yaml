name: bubble_growth_2d_dxR020
description: >
  Gas bubble growing in a viscous melt, 2-D analogue of thesis Table 6.2 (Section 6.4),
  dx/R = 0.2: a 0.05 m square of melt with a circular bubble of radius 0.01 m, Morris EoS
  in both phases, laminar viscosity 0.01 m^2/s (eta = 10 Pa s), sigma 0.5 N/m, no gravity.
  Gas is inserted at the bubble centre at a constant rate, 2.1e-4 kg/m over 0.05 s: a third
  of the initial gas mass, as the thesis's 2.74e-6 kg is of its 3-D bubble. The melt has
  free faces (no walls), so the far-field pressure is ambient as in Patel's solution;
  walls would let the melt's compressibility (c = 5 m/s) hold the bubble back.
  Compare: intusph-analytic patel --gas mass_supply --gas-eos linear --dimension 2 --Pa 0.
dimension: 2
spacing: 0.002
lattice: sc
kernel: wendland
h_coefficient: 1.3
domain: {min: [0, 0], max: [0.05, 0.05]}
gravity: [0, 0]
phases:
  - {name: melt, eos: morris, rho0: 1000, sound_speed: 5, viscosity: {model: laminar, nu: 0.01}}
  - {name: gas, eos: morris, rho0: 1.9, sound_speed: 30, viscosity: {model: laminar, nu: 0.01}}
surface_tension:
  - {phases: [melt, gas], sigma: 0.5}
boundary: {phase: melt, density_update_interval: 1}
continuity: multiphase
track_bubble: {phase: gas}
shifting: {coefficient: 2, low_velocity_floor: 0.01}
insertion: {phase: gas, total_mass: 2.1e-4, start: 0, end: 0.05, interval: 0.001, mode: centre}
time: {scheme: predictor_corrector, end: 0.05, output_interval: 0.001, dt_initial: 1.0e-5, cfl: 0.2}
seed: 2015
fluid:
  - {phase: melt, box: {min: [0, 0], max: [0.05, 0.05]}}
  - {phase: gas, circle: {centre: [0.025, 0.025], radius: 0.01}}
