name: bubble_cell_resolved_2d
description: >
  cases/bubble_cell_2d with its gas resolved by particles: the same closed bubble (R0 = 0.2 mm,
  3 atm, 20 C) in the same 1000 Pa s disc (S0 = 0.5 mm), the gas an isothermal ideal gas
  p = B rho / rho0 + X with B = 303975 Pa (3 atm at rho0) and X = -101325 Pa (the melt's gauge).
  A real gas's sound speed (about 340 m/s) would step at 2e-8 s; the gas is made heavy
  (rho0 30000 kg/m^3, c0 3.18 m/s) instead: its inertia, rho0 v^2 of 20 Pa at the wall's
  0.024 m/s, is 1e-4 of its pressure, and its Mach number 0.008. Target: the bubble's radius
  within 5 % of the bubble-pressure model's on the same cell (docs/coating-expansion.md). Met:
  at 10 ms its volume radius is 2.7 % above the model's at the same spacing (the validation
  report's row). No density filter: Shepard's across a 30x density jump blows it up.
dimension: 2
spacing: 2.0e-5
lattice: sc
kernel: wendland
h_coefficient: 1.3
domain: {min: [0, 0], max: [0.0016, 0.0016]}
gravity: [0, 0]
phases:
  - {name: melt, eos: tait, rho0: 1000, sound_speed: 150, viscosity: {model: laminar, eta: 1000}}
  - {name: gas, eos: ideal_gas, rho0: 30000, sound_speed: 3.1832, gamma: 1,
     background_pressure: -101325, viscosity: {model: laminar, eta: 1}}
continuity: multiphase
implicit_viscosity: {}
track_bubble: {phase: gas}
time: {scheme: symplectic, end: 0.01, output_interval: 0.001, dt_initial: 1.0e-6, cfl: 0.2}
fluid:
  - {phase: melt, circle: {centre: [0.0008, 0.0008], radius: 0.0005}}
  - {phase: gas, circle: {centre: [0.0008, 0.0008], radius: 0.0002}}
