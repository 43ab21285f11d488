name: taylor_green_2d
description: >
  Taylor-Green vortex, 2-D, periodic in x and z, Re = U L / nu = 100 (U = 1 m/s, L = 1 m,
  nu = 0.01 m^2/s). Target: kinetic energy decays as exp(-16 pi^2 t / Re), i.e. the velocity
  as exp(-8 pi^2 t / Re), within 5 %. Plain weakly compressible SPH loses the vortex once the
  hyperbolic points strain the lattice (velocity decay 2.2 s^-1 against 0.79 with h = 1.3 dx
  and no shifting); it needs h = 2 dx and shifting with Lind's sum gradient, which sees the
  strain that the thesis's difference gradient (5.69) cannot.
dimension: 2
spacing: 0.02
lattice: sc
kernel: wendland
h_coefficient: 2.0
domain: {min: [0, 0], max: [1, 1]}
periodic: [x, z]
gravity: [0, 0]
phases:
  - {name: water, eos: tait, rho0: 1000, sound_speed: 10, background_pressure: 0,
     viscosity: {model: laminar, nu: 0.01}}
shifting: {coefficient: 2, low_velocity_floor: 0.2, concentration_gradient: sum}
time: {scheme: predictor_corrector, end: 1.0, output_interval: 0.05, dt_initial: 1.0e-5, cfl: 0.2}
fluid:
  - {phase: water, box: {min: [0, 0], max: [1, 1]}}
initial_velocity: {type: taylor_green, amplitude: 1.0}
