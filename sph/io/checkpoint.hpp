// intusph-sph's checkpoint, RUNDIR/checkpoint/state.bin (no SPHysics counterpart: the
// original restarts only from a PART file, which loses the clock and the integrator's
// start-of-step copies; a continuation from here is bit-identical to an uninterrupted run).
//
// Layout: the magic (format version), dimension, particle count, clock and counters, the
// sizes the text outputs had, the PVD list, the insertion states, the bubble gas's census
// (empty without one), every particle array in use, then a CRC-32 of all of it
// (checkpoint_stream.hpp). The reader checks every field and every index the outputs use before it
// returns, so a corrupt or foreign checkpoint is one InputError naming the file, never a crash or a
// silently wrong continuation.
#pragma once

#include "sph/io/checkpoint_stream.hpp"
#include "sph/physics/particle_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace intusph {

inline constexpr std::uint64_t kCheckpointMagic = 0x35504b4348505349ULL; // "ISPHCKP5"

// The driver's state besides the particles. The member types are the file's field types.
struct CheckpointClock {
  double time = 0, dt = 0;
  long step = 0;
  int nstep_dbc = 0, ngrab = 0;
  double grab_energy = 0, next_dt = 0;
  std::int32_t next_limit = 0;
};

// Sizes of the run's text outputs when the checkpoint was written: a restart truncates them
// back to these, so rows of an interrupted continuation are not repeated.
struct CheckpointOutputSizes {
  std::uint64_t diagnostics = 0, dt = 0, energy = 0, log = 0, bubble = 0;
  std::uint64_t bubbles = 0, bubble_events = 0; // a bubble-gas run's bubbles.csv, events
};

struct Checkpoint {
  CheckpointClock clock;
  CheckpointOutputSizes sizes;
  std::vector<std::pair<double, std::string>> pvd; // snapshot time, file name
  std::int64_t next_id = 0;
  std::vector<std::string> insertion_states; // one per gas insertion, serialised
  std::string bubble_gas;                    // BubbleGas::serialised(), empty without bubble gas
};

// What the run being restarted says the checkpoint must hold.
struct CheckpointExpectation {
  std::size_t particles = 0;      // particles the run starts with
  bool may_grow = false;          // gas insertion only ever adds particles
  std::size_t insertions = 0;     // gas insertions of the run
  bool bubble_gas = false;        // the run has bubble gas (its census must be there)
  std::size_t phases = 0;         // phases of the run
  std::int32_t largest_limit = 0; // largest DtLimit value
  // One rank's piece of a distributed run's checkpoint: any particle count, ids unique and
  // below the next id (the driver checks that the pieces together hold 0..n-1).
  bool piece = false;
};

// Writes FILE through FILE.part and a rename, so an interrupted write never replaces a good
// checkpoint. Throws OutputError when the bytes did not all reach the disk.
template <int Dim, class Real>
void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c,
                      const ParticleState<Dim, Real>& s) {
  std::filesystem::path temporary = file;
  temporary += ".part";
  {
    CheckpointWriter out(temporary);
    out.put(kCheckpointMagic);
    out.put(static_cast<std::int32_t>(Dim));
    out.put(static_cast<std::int32_t>(sizeof(Real))); // the precision: 8 double, 4 float
    out.put(static_cast<std::uint64_t>(s.size()));
    const CheckpointClock& k = c.clock;
    out.put(k.time), out.put(k.dt), out.put(k.step), out.put(k.nstep_dbc), out.put(k.ngrab),
        out.put(k.grab_energy), out.put(k.next_dt), out.put(k.next_limit);
    const CheckpointOutputSizes& z = c.sizes;
    out.put(z.diagnostics), out.put(z.dt), out.put(z.energy), out.put(z.log), out.put(z.bubble),
        out.put(z.bubbles), out.put(z.bubble_events);
    out.put(static_cast<std::uint64_t>(c.pvd.size()));
    for (const auto& [t, name] : c.pvd) {
      out.put(t);
      out.put_string(name);
    }
    out.put(c.next_id);
    for (const auto& state : c.insertion_states)
      out.put_string(state);
    out.put_string(c.bubble_gas);
    s.for_each_array([&](const auto& a) { out.bytes(a.data(), a.size() * sizeof(a[0])); });
    if (!out.finish()) {
      std::error_code ec;
      std::filesystem::remove(temporary, ec);
      throw OutputError(temporary.string() + ": checkpoint write failed (disk full?)");
    }
  }
  std::filesystem::rename(temporary, file);
}

// Reads FILE into S (whose arrays in use have the run's initial size; the empty ones, of
// options not in use, stay empty) and returns the rest. Every field is checked against
// EXPECT and the file's length, then the CRC, then the ids (a permutation of 0..n-1), kinds
// and phases.
template <int Dim, class Real>
Checkpoint read_checkpoint(const std::filesystem::path& file, const CheckpointExpectation& expect,
                           ParticleState<Dim, Real>& s) {
  CheckpointReader in(file);
  Checkpoint c;
  std::uint64_t magic = 0, n = 0;
  std::int32_t dim = 0, real_bytes = 0;
  in.get(magic);
  if (magic != kCheckpointMagic)
    in.fail("is not one of this intusph version (format ISPHCKP5 expected)");
  in.get(dim), in.get(real_bytes), in.get(n);
  if (real_bytes == 4 || real_bytes == 8)
    if (real_bytes != static_cast<std::int32_t>(sizeof(Real)))
      in.fail(std::string("was written in ") + (real_bytes == 4 ? "float" : "double") +
              " precision; restart with the same precision (the run's is " +
              (sizeof(Real) == 4 ? "float" : "double") + ")");
  if (dim != Dim || real_bytes != static_cast<std::int32_t>(sizeof(Real)) ||
      (!expect.piece && (n < expect.particles || (n != expect.particles && !expect.may_grow))))
    in.fail("does not belong to this run (dimension or particle count differ)");
  CheckpointClock& k = c.clock;
  in.get(k.time), in.get(k.dt), in.get(k.step), in.get(k.nstep_dbc), in.get(k.ngrab),
      in.get(k.grab_energy), in.get(k.next_dt), in.get(k.next_limit);
  if (k.next_limit < 0 || k.next_limit > expect.largest_limit || k.step < 0 || k.ngrab < 0 ||
      k.nstep_dbc < 0 || !std::isfinite(k.time) || !(k.dt > 0) || !std::isfinite(k.dt) ||
      !std::isfinite(k.next_dt) || !std::isfinite(k.grab_energy))
    in.fail("is corrupt (clock or counters out of range)");
  CheckpointOutputSizes& z = c.sizes;
  std::uint64_t entries = 0;
  in.get(z.diagnostics), in.get(z.dt), in.get(z.energy), in.get(z.log), in.get(z.bubble),
      in.get(z.bubbles), in.get(z.bubble_events);
  in.get(entries);
  if (entries > in.remaining() / (sizeof(double) + sizeof(std::uint32_t)))
    in.fail("is corrupt (its snapshot list is longer than the file)");
  for (std::uint64_t e = 0; e < entries; ++e) {
    double t = 0;
    in.get(t);
    std::string name = in.get_string(256);
    // The PVD is rewritten from this list: a name must stay a file of the output folder.
    if (!std::isfinite(t) || name.empty() || name.find_first_of("/\\<>\"&") != std::string::npos)
      in.fail("is corrupt (a snapshot entry)");
    c.pvd.emplace_back(t, std::move(name));
  }
  in.get(c.next_id);
  if (c.next_id < static_cast<std::int64_t>(n) || c.next_id < 0)
    in.fail("is corrupt (the next particle id is below the particle count)");
  for (std::size_t e = 0; e < expect.insertions; ++e)
    c.insertion_states.push_back(in.get_string(1 << 16));
  c.bubble_gas = in.get_string(in.remaining());
  if (c.bubble_gas.empty() == expect.bubble_gas)
    in.fail(expect.bubble_gas ? "holds no bubble gas (it is not this run's)"
                              : "holds bubble gas, which this run has not (it is not this run's)");
  // The arrays in use, n entries each: their total must be exactly what is left.
  std::uint64_t bytes_per_particle = 0;
  s.for_each_array([&](const auto& a) {
    if (!a.empty()) bytes_per_particle += sizeof(a[0]);
  });
  if (n > in.remaining() / std::max<std::uint64_t>(bytes_per_particle, 1) ||
      n * bytes_per_particle != in.remaining())
    in.fail("is corrupt (its particle arrays do not fill it: " + std::to_string(n) +
            " particles expected)");
  const std::size_t n_initial = s.size();
  s.for_each_array([&](auto& a) {
    if (a.size() == n_initial) a.resize(static_cast<std::size_t>(n)); // unused fields stay empty
  });
  s.for_each_array([&](auto& a) { in.bytes(a.data(), a.size() * sizeof(a[0])); });
  in.finish();
  // Indices the outputs use: ids a permutation of 0..n-1, kinds and phases known.
  if (expect.piece) {
    std::vector<std::int64_t> ids(s.id.begin(), s.id.end());
    std::sort(ids.begin(), ids.end());
    if ((!ids.empty() && (ids.front() < 0 || ids.back() >= c.next_id)) ||
        std::adjacent_find(ids.begin(), ids.end()) != ids.end())
      in.fail("is corrupt (particle ids repeat or pass the next id)");
  }
  std::vector<std::uint8_t> seen(expect.piece ? 0 : static_cast<std::size_t>(n), 0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto id = s.id[i];
    if (!expect.piece &&
        (id < 0 || static_cast<std::uint64_t>(id) >= n || seen[static_cast<std::size_t>(id)]++))
      in.fail("is corrupt (particle ids are not 0.." + std::to_string(n - 1) + ")");
    if (s.kind[i] > kInactive || s.phase[i] < 0 ||
        static_cast<std::size_t>(s.phase[i]) >= expect.phases)
      in.fail("is corrupt (a particle kind or phase out of range)");
  }
  return c;
}

} // namespace intusph
