name: taylor_green_2d
description: >
  Taylor-Green vortex, 2-D, periodic in x and z, Re = U L / nu = 100 (U = 1 m/s, L = 1 m,
  nu = 0.01 m^2/s). Target: kinetic energy decays as exp(-16 pi^2 t / Re), i.e. the velocity
  as exp(-8 pi^2 t / Re), within 5 %.
dimension: 2
spacing: 0.02
lattice: sc
kernel: wendland
h_coefficient: 1.3
domain: {min: [0, 0], max: [1, 1]}
periodic: [x, z]
gravity: [0, 0]
phases:
  - {name: water, eos: tait, rho0: 1000, sound_speed: 10, background_pressure: 1000,
     viscosity: {model: laminar, nu: 0.01}}
time: {scheme: predictor_corrector, end: 1.0, output_interval: 0.05, dt_initial: 1.0e-5, cfl: 0.2}
fluid:
  - {phase: water, box: {min: [0, 0], max: [1, 1]}}
initial_velocity: {type: taylor_green, amplitude: 1.0}
