// Case texts built in code for the benchmark: a dam break like SPHysics Case 1 scaled to a
// 1 m box (column 0.4 x 0.6 m, in 3-D 0.4 x 0.4 x 0.6 m in a 1 x 0.4 x 0.8 m tank).
#pragma once

#include <cstdio>
#include <string>

namespace intusph {

inline std::string benchmark_dambreak_yaml(int dim, double dx) {
  char text[2048];
  if (dim == 2)
    std::snprintf(
        text, sizeof text,
        "name: bench_dambreak_2d\ndimension: 2\nspacing: %g\nkernel: wendland\nh_coefficient: 1.3\n"
        "domain: {min: [0, 0], max: [1, 0.8]}\ngravity: [0, -9.81]\n"
        "phases:\n  - {name: water, rho0: 1000, sound_speed: {coefficient: 10, depth: 0.6},\n"
        "     viscosity: {model: artificial, alpha: 0.1}}\n"
        "time: {end: 10, output_interval: 1, dt_initial: 1.0e-5, cfl: 0.2}\n"
        "fluid:\n  - {phase: water, box: {min: [0, 0], max: [0.4, 0.6]}, hydrostatic_surface: "
        "0.6}\n"
        "walls:\n  container: [x-, x+, z-]\n",
        dx);
  else
    std::snprintf(
        text, sizeof text,
        "name: bench_dambreak_3d\ndimension: 3\nspacing: %g\nkernel: wendland\nh_coefficient: 1.3\n"
        "domain: {min: [0, 0, 0], max: [1, 0.4, 0.8]}\ngravity: [0, 0, -9.81]\n"
        "phases:\n  - {name: water, rho0: 1000, sound_speed: {coefficient: 10, depth: 0.6},\n"
        "     viscosity: {model: artificial, alpha: 0.1}}\n"
        "time: {end: 10, output_interval: 1, dt_initial: 1.0e-5, cfl: 0.2}\n"
        "fluid:\n  - {phase: water, box: {min: [0, 0, 0], max: [0.4, 0.4, 0.6]}, "
        "hydrostatic_surface: 0.6}\n"
        "walls:\n  container: [x-, x+, y-, y+, z-]\n",
        dx);
  return text;
}

} // namespace intusph

namespace intusph {

// The two-phase benchmark: thesis Table 6.1's 3-D water-air bubble (box 0.1 m, R = 0.02 m,
// sound speeds 50 / 200 m/s) at spacing dx. `bubble` false fills the sphere with water too
// (the single-phase reference at the same particle count); sigma 0 switches surface
// tension off.
inline std::string benchmark_bubble_yaml(double dx, bool bubble, double sigma) {
  char text[2048];
  std::snprintf(
      text, sizeof text,
      "name: bench_bubble_3d\ndimension: 3\nspacing: %g\nkernel: wendland\nh_coefficient: 1.3\n"
      "domain: {min: [0, 0, 0], max: [0.1, 0.1, 0.1]}\ngravity: [0, 0, 0]\n"
      "phases:\n"
      "  - {name: water, eos: tait, rho0: 1000, sound_speed: 50, gamma: 7,\n"
      "     viscosity: {model: artificial, alpha: 0.1}}\n"
      "  - {name: air, eos: tait, rho0: 1.25, sound_speed: 200, gamma: 1.4,\n"
      "     viscosity: {model: artificial, alpha: 1.0}}\n"
      "%s"
      "boundary: {phase: water, density_update_interval: 1}\ncontinuity: multiphase\n"
      "time: {end: 10, output_interval: 1, dt_initial: 1.0e-5, cfl: 0.2}\n"
      "fluid:\n  - {phase: water, box: {min: [0, 0, 0], max: [0.1, 0.1, 0.1]}}\n"
      "%s"
      "walls:\n  container: [x-, x+, y-, y+, z-, z+]\n",
      dx,
      sigma > 0
          ? ("surface_tension:\n  - {phases: [water, air], sigma: " + std::to_string(sigma) + "}\n")
                .c_str()
          : "",
      bubble ? "  - {phase: air, sphere: {centre: [0.05, 0.05, 0.05], radius: 0.02}}\n" : "");
  return text;
}

} // namespace intusph
