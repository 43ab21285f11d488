name: heated_melt_layer_2d
description: >
  A 1 mm layer of intumescent melt on a steel substrate, exposed on top to the ISO 834 fire
  (convection 25 W/(m^2 K) and radiation, emissivity 0.7: EN 1991-1-2, the thesis's 4.10-4.11)
  while the steel below heats at 10 C/min; periodic along x, 10 minutes. The melt's
  viscosity follows its temperature (data:viscosity_physical.csv, the physical reconstruction
  of the thesis's Fig. 3.5: 1e6 Pa s up to 150 C, 500 Pa s at 300 C, hardening again above
  400 C as it chars); conductivity 0.2 W/(m K), 1300 kg/m^3, 1500 J/(kg K) (coating.yaml).
  A bump on the surface (a half-disc 0.3 mm high) levels under gravity once the melt
  softens. Conduction is implicit, and so is the viscous step: at 1e6 Pa s the explicit
  viscous limit would be 1e-12 s. Compare with the thesis's quasi-steady profile by
  --set thermal.solver=quasi_steady (see docs/thermal-melt-guide.md).
dimension: 2
spacing: 2.5e-5
lattice: sc
kernel: wendland
h_coefficient: 1.3
domain: {min: [0, 0], max: [0.004, 0.0015]}
periodic: [x]
gravity: [0, -9.81]
phases:
  - {name: melt, eos: tait, rho0: 1300, sound_speed: {coefficient: 10, depth: 0.001},
     viscosity: {model: laminar, eta_table: "data:viscosity_physical.csv"},
     conductivity: 0.2, heat_capacity: 1500}
implicit_viscosity: {}
thermal:
  initial_temperature: 20
  solver: implicit
  walls: {type: rate, start: 20, rate: 10}
  surface: {h_c: 25, emissivity: 0.7, gas: {type: fire, curve: iso834}}
  quasi_steady:
    profile: linear
    top: {type: fire, curve: iso834}
time: {scheme: symplectic, end: 600, output_interval: 20, dt_initial: 1.0e-3, cfl: 0.2}
fluid:
  - {phase: melt, box: {min: [0, 0], max: [0.004, 0.001]}, hydrostatic_surface: 0.001}
  - {phase: melt, circle: {centre: [0.002, 0.001], radius: 0.0003}}
walls:
  container: [z-]
