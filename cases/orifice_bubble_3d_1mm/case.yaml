name: orifice_bubble_3d_1mm
description: >
  Bubble formed at a submerged orifice, thesis Section 6.3 (after Das and Das 2009), dx = 1 mm.
  Lower chamber of air held at 2.5 atm (a reservoir phase: its pressure stays fixed while
  its particles move), upper chamber of water at 1 atm with a free surface,
  separated by a plate one spacing thick with a 6 mm orifice. Chambers are 45 mm cubes
  (the thesis's 45 mm rounded to a whole number of spacings).
  Water c0 = 80 m/s: the thesis's 50 m/s is refused (1.5 atm drives the water at 17.4 m/s,
  Mach 0.35). With a water that obeys the bound the bubble grows at the Rayleigh-Plesset
  speed (about 10 m/s) and fills the chamber within about 3 ms, so the case runs 10 ms, not
  the thesis's 0.4 s. Target: growth speed against Rayleigh-Plesset at equal radius
  (intusph-post orifice RUNDIR --dp 151546).
dimension: 3
spacing: 0.001
lattice: sc
kernel: wendland
h_coefficient: 1.3
domain: {min: [0, 0, 0], max: [0.045, 0.045, 0.091]}
gravity: [0, 0, -9.81]
phases:
  - {name: water, eos: tait, rho0: 1000, sound_speed: 80, gamma: 7, background_pressure: 101325,
     viscosity: {model: artificial, alpha: 0.1}}
  - {name: air, eos: tait, rho0: 1.225, sound_speed: 80, gamma: 1.4, background_pressure: 253312.5, reservoir_pressure: 253312.5,
     viscosity: {model: artificial, alpha: 1.0}}
surface_tension:
  - {phases: [water, air], sigma: 0.0728}
# Das & Das (2009) no-penetration force 5.86 (xi empirical, N m): the 2 mm case's 1e-5
# scaled with the particle mass (dx^3), so that the repulsion's acceleration xi / (m r)
# keeps its ratio to the pressure force's at every resolution.
no_penetration: {xi: 1.25e-6}
boundary: {phase: water, density_update_interval: 1}
continuity: multiphase
track_bubble: {phase: air}
time: {scheme: predictor_corrector, end: 0.01, output_interval: 0.0005, dt_initial: 1.0e-7, cfl: 0.2}
fluid:
  - {phase: air, box: {min: [0, 0, 0], max: [0.045, 0.045, 0.046]}}
  - {phase: water, box: {min: [0, 0, 0.046], max: [0.045, 0.045, 0.091]},
     hydrostatic_surface: 0.091}
walls:
  container: [x-, x+, y-, y+, z-]
  plates:
    - {normal: z, from: 0.045, to: 0.046, hole: {centre: [0.0225, 0.0225, 0], radius: 0.003}}
