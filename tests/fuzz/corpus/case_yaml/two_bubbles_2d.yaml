name: two_bubbles_2d
description: >
  Two gas bubbles growing side by side in a viscous melt until they touch (the thesis's
  future-work case, Section 7.3). 2-D, the melt and gases of bubble_growth_2d: Morris EoS,
  nu 0.01 m^2/s, sigma 0.5 N/m against the melt; two bubbles of radius 0.01 m whose surfaces
  start 4 mm apart, each fed 6e-4 kg/m of gas over 0.05 s (its own mass again). The gases
  are two phases with no tension between them, so once the melt film between the bubbles
  drains they can merge. `intusph-post film RUNDIR` reports the film thickness on the line
  of centres, the time of contact and whether the bubbles merge.
dimension: 2
spacing: 0.001
lattice: sc
kernel: wendland
h_coefficient: 1.3
domain: {min: [0, 0], max: [0.08, 0.05]}
gravity: [0, 0]
phases:
  - {name: melt, eos: morris, rho0: 1000, sound_speed: 5, viscosity: {model: laminar, nu: 0.01}}
  - {name: gas_a, eos: morris, rho0: 1.9, sound_speed: 30, viscosity: {model: laminar, nu: 0.01}}
  - {name: gas_b, eos: morris, rho0: 1.9, sound_speed: 30, viscosity: {model: laminar, nu: 0.01}}
surface_tension:
  - {phases: [melt, gas_a], sigma: 0.5}
  - {phases: [melt, gas_b], sigma: 0.5}
boundary: {phase: melt, density_update_interval: 1}
continuity: multiphase
track_bubble: {phase: gas_a}
shifting: {coefficient: 2, low_velocity_floor: 0.01}
insertion:
  - {phase: gas_a, total_mass: 6.0e-4, start: 0, end: 0.05, interval: 0.001, mode: centre}
  - {phase: gas_b, total_mass: 6.0e-4, start: 0, end: 0.05, interval: 0.001, mode: centre}
time: {scheme: predictor_corrector, end: 0.08, output_interval: 0.002, dt_initial: 1.0e-5, cfl: 0.2}
seed: 2015
fluid:
  - {phase: melt, box: {min: [0, 0], max: [0.08, 0.05]}}
  - {phase: gas_a, circle: {centre: [0.028, 0.025], radius: 0.01}}
  - {phase: gas_b, circle: {centre: [0.052, 0.025], radius: 0.01}}
