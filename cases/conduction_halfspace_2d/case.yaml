name: conduction_halfspace_2d
description: >
  Transient conduction into a half-space from a wall held at a fixed temperature, the
  standard test of SPH heat conduction (Cleary & Monaghan 1999). A 0.1 m column of melt,
  periodic along x, initially at 0 C on a wall held at 100 C from t = 0; conductivity 1
  W/(m K), rho c = 1e6 J/(m^3 K) (diffusivity 1e-6 m^2/s). Target:
  T = 100 erfc(z / (2 sqrt(alpha t))) at t = 400 s (the diffusion length 2 sqrt(alpha t) is
  0.04 m, the column 2.5 of them), L2 error at most 2 % of the jump, falling at first order
  with dx. The melt is held still by its viscosity (1e6 Pa s, implicit), so conduction is
  what is tested; the wall fills the kernel support (thermal walls, see docs/thermal-melt.md).
dimension: 2
spacing: 0.002
lattice: sc
kernel: wendland
h_coefficient: 1.3
domain: {min: [0, 0], max: [0.04, 0.1]}
periodic: [x]
gravity: [0, 0]
phases:
  - {name: melt, eos: tait, rho0: 1000, sound_speed: 1, viscosity: {model: laminar, eta: 1.0e6},
     conductivity: 1.0, heat_capacity: 1000}
implicit_viscosity: {}
thermal:
  initial_temperature: 0
  solver: implicit
  walls: {type: constant, value: 100}
time: {scheme: symplectic, end: 400, output_interval: 50, dt_initial: 1.0, variable_dt: false}
fluid:
  - {phase: melt, box: {min: [0, 0], max: [0.04, 0.1]}}
walls:
  container: [z-]
