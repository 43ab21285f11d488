// The case file (cases/NAME/case.yaml): geometry, materials and run options, the input that
// SPHysicsGen took as answers on standard input, written as a strict YAML schema.
#pragma once

#include "sph/io/params.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace intusph::gen {

struct FluidRegion {
  enum class Shape { Box, Sphere } shape = Shape::Box;
  std::array<double, 3> min{0, 0, 0}, max{0, 0, 0}; // box
  std::array<double, 3> centre{0, 0, 0};            // sphere (circle in 2-D), ellipse
  double radius = 0.0;
  std::array<double, 3> semi_axes{0, 0, 0}; // per axis: the radius of a sphere, or an ellipse's
  int phase = 0;
  std::optional<double> hydrostatic_surface; // free-surface height for hydrostatic density
  std::string where;                         // "case.yaml:12: 'fluid[1]'" for messages
};

struct Plate {
  int normal_axis = 2; // physical axis index 0 x, 1 y, 2 z
  double from = 0.0, to = 0.0;
  bool has_hole = false;
  std::array<double, 3> hole_centre{0, 0, 0}; // tangential coordinates used
  double hole_radius = 0.0;
  std::string where;
};

struct InitialVelocity {
  enum class Type { None, TaylorGreen } type = Type::None;
  double amplitude = 0.0;
};

// A coating (the bubble-gas cases): a melt layer of thickness dft on the z- wall (the
// substrate), with nuclei (voids of radius R0) at a density per m^D, on a lattice or at random.
struct CoatingSpec {
  bool present = false;
  double dft = 0.0;
  int phase = 0;
  double density = 0.0, radius = 0.0; // sites per m^D; R0 (m)
  bool random = false;
  std::uint64_t seed = 1;
  std::string where;                        // "case.yaml:12: 'coating'"
  std::vector<std::array<double, 3>> sites; // placed by build_particles
  double placed_density = 0.0;              // sites / layer volume, as placed
};

struct CaseSpec {
  std::string source;
  YAML::Node document; // the case as read, --set overrides included
  std::string description;
  Params params; // filled except counts and masses
  std::vector<FluidRegion> fluid;
  // container[axis][0] = wall on the min face, [1] = on the max face
  std::array<std::array<bool, 2>, 3> container{};
  // Container walls' depth in spacings, each a pair of staggered layers (walls.depth; 1 by
  // default, SPHysics's two layers; a thermal run's walls held at a temperature default to
  // the depth that fills the kernel support, so that they conduct as a half-space would).
  int wall_depth = 1;
  // The staggered sites on a container wall's face are wall particles too (depth > 1: the face
  // is then where the wall's temperature or no-slip holds; without them, ~1.3 dx further out).
  bool wall_face_layer = false;
  std::vector<Plate> plates;
  InitialVelocity initial_velocity;
  CoatingSpec coating;
};

// `overrides` are --set KEY=VALUE texts, applied to the file's YAML before it is read and
// checked like the rest of it (messages name the --set).
CaseSpec read_case(const std::string& file, const std::vector<std::string>& overrides = {});

} // namespace intusph::gen
