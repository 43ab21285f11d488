name: coating_expansion_3d
description: >
  The coating of cases/coating_expansion_2d in 3-D: a 1 mm melt layer on a steel substrate,
  periodic along x and y (0.9 mm x 0.9 mm), with 27 nuclei (R0 = 75 um, 3.3e10 per m^3 on a
  lattice: the 2-D case's S0 of 188 um as spheres) at ambient pressure, heated uniformly at
  10 C/min from 150 C to 235 C. The same melt, gas, film rupture and breakdown check as the
  2-D case, at dx = R0 / 2, and no shifting: at this resolution the sum form moved the melt
  into the nuclei, which shrank from t = 0 (the bottom row to 1/8 of its volume by 210 s),
  where without it they keep their size. Measured on 2 threads (1 rank): 1,194 steps to
  504 s (234 C) in 600 s, 0.50 s a step; 0.9 s of wall time per simulated second at 150-200 C
  (dt 0.55 s), 2.2 at 230 C (dt 0.22 s). E 1.10 at 234 C against 1.87 for the analytic
  spheres (printed): -41 %, a miss. It does not yet run on ranks: the implicit viscous
  step, the thermal solve and the census are refused under mpirun (one line); the scaling
  estimate is in docs/cluster.md. Compare with the spherical cells: intusph-post expansion
  RUNDIR.
dimension: 3
spacing: 3.75e-5
lattice: sc
kernel: wendland
h_coefficient: 1.3
domain: {min: [0, 0, 0], max: [0.0009, 0.0009, 0.009]}
periodic: [x, y]
gravity: [0, 0, -9.81]
phases:
  - {name: melt, eos: tait, rho0: 1300, sound_speed: 300,
     viscosity: {model: laminar, eta_table: "data:viscosity.csv"},
     conductivity: 0.2, heat_capacity: 1500}
implicit_viscosity: {}
density_filter: {type: shepard, interval: 10}
bubble_gas: {tga_table: "data:tga_conversion.csv", molar_mass: 0.030, sigma: 0.02,
             background_factor: 1.5, film_rupture: 2}
coating:
  dft: 0.001
  phase: melt
  nucleation: {density: 3.6e10, radius: 7.5e-5, placement: lattice}
thermal:
  initial_temperature: 150
  solver: quasi_steady
  walls: {type: rate, start: 150, rate: 10}
  quasi_steady:
    profile: linear
    top: {type: rate, start: 150, rate: 10}
time: {scheme: symplectic, end: 510, output_interval: 30, dt_initial: 1.0e-3, cfl: 0.2}
walls:
  container: [z-]
breakdown_checks: {speed: 0.001}
