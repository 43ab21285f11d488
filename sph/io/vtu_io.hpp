// Particle files in VTK's XML unstructured-grid format (.vtu), the SPHysics PART2VTU
// analogue: double-precision points with one vertex cell each, so ParaView shows them with
// any representation, and point arrays velocity, density, pressure, mass, phase, kind, id
// plus any extra scalar fields the caller names. Appended raw binary, zlib-compressed.
#pragma once

#include "sph/io/particles.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace intusph {

struct ExtraField {
  std::string name;
  const std::vector<double>* values;
  bool flag = false; // 0/1 values: written as an integer array (Int32), not Float64
};

// What a snapshot says about itself as VTK field data, for ParaView: its time (the
// "TimeValue" array ParaView reads as the data set's time, so one VTU opened alone still
// carries it) and the phase names, index by `phase` id ("phase_names", a string array).
struct SnapshotInfo {
  std::optional<double> time;
  std::vector<std::string> phase_names;
};

// Writes to a temporary name beside `file` and renames it into place, so a reader never
// sees a half-written file under the final name.
void write_particles_vtu(const ParticleSet& particles, const std::string& file,
                         const std::vector<ExtraField>& extra = {}, const SnapshotInfo& info = {});

// Reads a file written by write_particles_vtu. Missing arrays, a truncated file or a
// count mismatch throw InputError naming the file.
ParticleSet read_particles_vtu(const std::string& file, int dimension);

// One scalar point array of such a file (an extra field: "temperature", "dynamic_viscosity",
// "divergence_of_position"), in the file's row order; InputError if it is missing.
std::vector<double> read_vtu_scalar(const std::string& file, const std::string& name);

// A parallel VTU (.pvtu) over pieces written by write_particles_vtu with the extra fields
// named (piece names relative to the .pvtu): one snapshot of a distributed run, which
// ParaView opens as one data set.
void write_pvtu(const std::string& file, const std::vector<std::string>& pieces,
                const std::vector<ExtraField>& extra);

// A ParaView time-series index: (time, file name relative to the .pvd) pairs.
void write_pvd(const std::string& file, const std::vector<std::pair<double, std::string>>& entries);

} // namespace intusph
