# intusph run parameters (the SPHysics INDAT analogue), written by intusph-gen; every value is explicit
format: intusph-params-1
case: bubble_growth_2d_dxR020
dimension: 2
kernel: wendland
smoothing_length: 0.0026000000000000003
h_coefficient: 1.3
spacing: 0.002
lattice: sc
cell_size: 0.0052000000000000006
domain:
  min: [0, 0]
  max: [0.050000000000000003, 0.050000000000000003]
periodic: []
gravity: [0, 0]
phases:
  - name: melt
    id: 0
    eos: morris
    rho0: 1000
    sound_speed: 5
    gamma: 1
    B: 25000
    background_pressure: 0
    viscosity: {model: laminar, nu: 0.01}
    particle_mass: 0.0040000000000000001
    fluid_particles: 544
  - name: gas
    id: 1
    eos: morris
    rho0: 1.8999999999999999
    sound_speed: 30
    gamma: 1
    B: 1710
    background_pressure: 0
    viscosity: {model: laminar, nu: 0.01}
    particle_mass: 7.5999999999999992e-06
    fluid_particles: 81
surface_tension:
  - {phases: [melt, gas], sigma: 0.5}
no_penetration_xi: 0
free_surface_threshold: 0
breakdown_checks: {density_min: 0.5, density_max: 2, speed: 5}
track_bubble: gas
surface_tension_model: hu_adams
boundary:
  type: dynamic
  phase: melt
  density_update_interval: 1
time:
  scheme: predictor_corrector
  dt_initial: 1.0000000000000001e-05
  variable_dt: true
  cfl: 0.20000000000000001
  end: 0.050000000000000003
  output_interval: 0.001
  first_output: 0
density_filter: {type: none, interval: 0}
continuity: multiphase
kernel_correction: none
shifting: {enabled: true, coefficient: 2, low_velocity_floor: 0.01, taylor_correction: true, concentration_gradient: difference, surface_alpha: 0.10000000000000001}
insertion:
  - {phase: gas, mass_rate: 0.0041999999999999997, start: 0, end: 0.050000000000000003, interval: 0.001, mode: centre, min_distance: 0.5, spread: 0.5}
xsph_epsilon: 0
seed: 2015
particles:
  file: particles.vtu
  total: 625
  fluid: 625
  fixed_boundary: 0
  moving_boundary: 0
