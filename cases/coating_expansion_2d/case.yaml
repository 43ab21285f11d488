name: coating_expansion_2d
description: >
  An intumescent coating swelling: a 1 mm melt layer on a steel substrate, periodic along x
  (2 mm), with 18 nuclei (R0 = 75 um, 9e6 per m^2 on a lattice) at ambient pressure, heated
  uniformly at 10 C/min from 150 C to 255 C (the quasi-steady profile with equal ends: the
  heating of Fig. 4.1). The melt is intusph-analytic's coating: its reconstructed viscosity
  (data:viscosity.csv, about 1e8 Pa s), its TGA conversion (data:tga_conversion.csv), 1300
  kg/m^3, 0.030 kg/mol; sigma 0.02 N/m. The gas is the bubble-pressure model (bubble_gas):
  each bubble at p = m R T / (M V), fed by the melt nearest it. The melt's sound speed
  (300 m/s) keeps its compression near 1 %; its background pressure follows 1.5 times the
  largest bubble's gauge pressure, keeping the melt out of the tensile instability as it
  stretches round the bubbles. Shifting (the sum form, nothing across a void's interface)
  keeps the stretched films resolved, and a film thinner than 2 spacings ruptures
  (film_rupture): its bubbles coalesce, or burst through a thin cap. E at 255 C is 2.75,
  within 21 % of the analytic cells (printed) throughout. A creeping melt moves at 1e-6 to
  5e-3 m/s, so a speed of 0.3 m/s (breakdown_checks.speed, 0.001 c) means it has torn: heated
  on (time.end=2700) that happens at 648 s (258 C, E 3.25), short of full expansion
  (docs/coating-expansion.md). Compare with intusph-analytic's cells on the same inputs:
  intusph-post expansion RUNDIR.
dimension: 2
spacing: 2.5e-5
lattice: sc
kernel: wendland
h_coefficient: 1.3
domain: {min: [0, 0], max: [0.002, 0.02]}
periodic: [x]
gravity: [0, -9.81]
phases:
  - {name: melt, eos: tait, rho0: 1300, sound_speed: 300,
     viscosity: {model: laminar, eta_table: "data:viscosity.csv"},
     conductivity: 0.2, heat_capacity: 1500}
implicit_viscosity: {}
density_filter: {type: shepard, interval: 10}
bubble_gas: {tga_table: "data:tga_conversion.csv", molar_mass: 0.030, sigma: 0.02,
             background_factor: 1.5, film_rupture: 2}
shifting: {concentration_gradient: sum, surface_alpha: 0}
coating:
  dft: 0.001
  phase: melt
  nucleation: {density: 1.0e7, radius: 7.5e-5, placement: lattice}
thermal:
  initial_temperature: 150
  solver: quasi_steady
  walls: {type: rate, start: 150, rate: 10}
  quasi_steady:
    profile: linear
    top: {type: rate, start: 150, rate: 10}
time: {scheme: symplectic, end: 630, output_interval: 30, dt_initial: 1.0e-3, cfl: 0.2}
walls:
  container: [z-]
breakdown_checks: {speed: 0.001}
