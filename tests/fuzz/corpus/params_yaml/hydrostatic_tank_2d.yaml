# intusph run parameters (the SPHysics INDAT analogue), written by intusph-gen; every value is explicit
format: intusph-params-1
case: hydrostatic_tank_2d
dimension: 2
kernel: wendland
smoothing_length: 0.013000000000000001
h_coefficient: 1.3
spacing: 0.01
lattice: sc
cell_size: 0.026000000000000002
domain:
  min: [0, 0]
  max: [0.5, 0.59999999999999998]
periodic: []
gravity: [0, -9.8100000000000005]
phases:
  - name: water
    id: 0
    eos: tait
    rho0: 1000
    sound_speed: 22.147234590350102
    gamma: 7
    B: 70071.42857142858
    background_pressure: 0
    viscosity: {model: artificial, alpha: 0.29999999999999999}
    particle_mass: 0.10000000000000001
    fluid_particles: 2500
surface_tension:
  []
no_penetration_xi: 0
free_surface_threshold: 0
breakdown_checks: {density_min: 0.5, density_max: 2, speed: 5}
track_bubble: none
surface_tension_model: hu_adams
boundary:
  type: dynamic
  phase: water
  density_update_interval: 1
time:
  scheme: predictor_corrector
  dt_initial: 1.0000000000000001e-05
  variable_dt: true
  cfl: 0.20000000000000001
  end: 2
  output_interval: 0.050000000000000003
  first_output: 0
density_filter: {type: none, interval: 0}
continuity: standard
kernel_correction: none
shifting: {enabled: false, coefficient: 2, low_velocity_floor: 0.01, taylor_correction: true, concentration_gradient: difference, surface_alpha: 0.10000000000000001}
xsph_epsilon: 0
seed: 1
particles:
  file: particles.vtu
  total: 2847
  fluid: 2500
  fixed_boundary: 347
  moving_boundary: 0
