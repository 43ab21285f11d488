name: orifice_bubble_3d_2mm_coarse
description: >
  Coarse, short orifice_bubble_3d_2mm for the test suite and the report: 30 mm chambers
  (12,000 particles), plate top at 32 mm, to 0.75 ms. Target: the hemisphere-equivalent
  radius grows between 0.5 and 0.75 ms within 20 % of the Rayleigh-Plesset speed at the same
  radius (intusph-post orifice RUNDIR --dp 151693).
dimension: 3
spacing: 0.002
lattice: sc
kernel: wendland
h_coefficient: 1.3
domain: {min: [0, 0, 0], max: [0.030, 0.030, 0.062]}
gravity: [0, 0, -9.81]
phases:
  - {name: water, eos: tait, rho0: 1000, sound_speed: 80, gamma: 7, background_pressure: 101325,
     viscosity: {model: artificial, alpha: 0.1}}
  - {name: air, eos: tait, rho0: 1.225, sound_speed: 80, gamma: 1.4, background_pressure: 253312.5, reservoir_pressure: 253312.5,
     viscosity: {model: artificial, alpha: 1.0}}
surface_tension:
  - {phases: [water, air], sigma: 0.0728}
# Das & Das (2009) no-penetration force 5.86 (xi empirical, N m): 1e-5 is the smallest
# value tried that keeps the reservoir's air from squeezing through the two-layer plate
# (1e-6 lets it through far from the orifice; 1e-4 and 1e-3 narrow the orifice further).
no_penetration: {xi: 1.0e-5}
boundary: {phase: water, density_update_interval: 1}
continuity: multiphase
track_bubble: {phase: air}
time: {scheme: predictor_corrector, end: 0.00075, output_interval: 0.00025, dt_initial: 1.0e-7, cfl: 0.2}
fluid:
  - {phase: air, box: {min: [0, 0, 0], max: [0.030, 0.030, 0.032]}}
  - {phase: water, box: {min: [0, 0, 0.032], max: [0.030, 0.030, 0.062]},
     hydrostatic_surface: 0.062}
walls:
  container: [x-, x+, y-, y+, z-]
  plates:
    - {normal: z, from: 0.030, to: 0.032, hole: {centre: [0.015, 0.015, 0], radius: 0.003}}
