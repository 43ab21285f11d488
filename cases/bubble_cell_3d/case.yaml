name: bubble_cell_3d
description: >
  One Amon & Denson cell in 3-D: a void of radius R0 = 0.2 mm (the bubble) at the centre of a
  melt sphere of radius S0 = 0.5 mm, free outside, no gravity; the bubble's gas starts at 3 atm
  and stays at 20 C (a closed bubble). The melt is a Newtonian 1000 Pa s (implicit viscous
  step), Shepard-filtered every 10 steps. Target: R(t) within 10 % of the spherical cell,
  intusph-analytic cell --R0 2e-4 --S0 5e-4 --Pg0 3 --eta 1000 --sigma 0 --shell-factor
  reciprocal (docs/coating-expansion.md).
dimension: 3
spacing: 4.0e-5
lattice: sc
kernel: wendland
h_coefficient: 1.3
domain: {min: [0, 0, 0], max: [0.0016, 0.0016, 0.0016]}
gravity: [0, 0, 0]
phases:
  - {name: melt, eos: tait, rho0: 1000, sound_speed: 150, viscosity: {model: laminar, eta: 1000}}
implicit_viscosity: {}
density_filter: {type: shepard, interval: 10}
bubble_gas: {initial_pressure: 303975, molar_mass: 0.029}
time: {scheme: symplectic, end: 0.03, output_interval: 0.0025, dt_initial: 1.0e-6, cfl: 0.2}
fluid:
  - {phase: melt, sphere: {centre: [0.0008, 0.0008, 0.0008], radius: 0.0005}}
  - {phase: void, sphere: {centre: [0.0008, 0.0008, 0.0008], radius: 0.0002}}
