// Domain decomposition of a distributed run (issue 17; no SPHysics counterpart: the original
// runs in one process). Each rank owns the particles of one slab along the domain's longest
// axis, cut between cell layers so that the slabs hold equal work: particles weighted by one
// plus their interacting neighbours (equal counts before the first pass).
//
// Halo: before a neighbour pass, every rank receives as ghosts all particles of the cell
// layers within the kernel support (two layers of cells of h) of the layers its own
// particles occupy. Ghosts are whole cells, so each owned particle sees exactly the
// candidates it would see in a single-process run, in the same order (cells in global
// order, particles in id order within a cell: cell_list.hpp): every neighbour sum is then
// bit-for-bit the single-process one. Fields a pass computes and the next one reads
// (summed densities, the correction matrix, the surface stress, the shifting
// concentration) are refreshed on the ghosts between passes; the ghosts are dropped after
// the pass, so integration, checks and outputs see owned particles only.
// Migration: after each step a particle moves to the owner of its slab. Rebalancing: when
// the largest rank holds more than (1 + threshold) times the mean work, the cuts are
// recomputed from the histogram of work along the axis (so the first step rebalances a
// case whose fluid and walls are unevenly spread).
// Messages are non-blocking point-to-point between the ranks that share a halo
// (MpiWorld::exchange).
#pragma once

#include "sph/io/error.hpp"
#include "sph/parallel/mpi_world.hpp"
#include "sph/physics/cell_list.hpp"
#include "sph/physics/particle_state.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace intusph {

struct ExchangeCounters {
  std::uint64_t ghost_particles = 0; // summed over passes
  std::uint64_t passes = 0;
  std::uint64_t bytes_sent = 0; // halos, refreshes and migration
  std::uint64_t migrated = 0;
  std::uint64_t rebalances = 0;
};

template <int Dim, class Real> class DomainExchange {
public:
  using State = ParticleState<Dim, Real>;

  // `state` is the whole run's particle set (every rank reads the input); `axis` the axis
  // cut into slabs. Keeps this rank's slab of `state`.
  DomainExchange(const MpiWorld& world, State& state, CellList<Dim>& cells, int axis,
                 bool periodic_axis, double rebalance_threshold)
      : world_(world), axis_(axis), periodic_axis_(periodic_axis), threshold_(rebalance_threshold) {
    state.for_each_array([&](const auto& a) {
      in_use_.push_back(!a.empty() || state.size() == 0);
      ghost_field_.push_back(!a.empty() && read_by_neighbours(state, &a));
      if (!a.empty()) record_bytes_ += sizeof(a[0]);
      if (ghost_field_.back()) ghost_bytes_ += sizeof(a[0]);
    });
    balance(state, cells, /*whole_set_everywhere=*/true);
  }

  bool active() const { return world_.distributed(); }
  const ExchangeCounters& counters() const { return counters_; }

  // ---- one neighbour pass: begin (ghosts in), after_rebuild, refresh, end (ghosts out) --
  void begin(State& s, CellList<Dim>& cells) {
    n_owned_ = s.size();
    cells_in_pass_ = &cells;
    frame(s, cells);
    const auto layer_range = occupied_layers(s, cells);
    std::vector<long> first = world_.all_gather(layer_range[0]),
                      length = world_.all_gather(layer_range[1]);
    // The passes compute this rank's layers only (the window outlives a periodic
    // wrap of the run: its length is never below the layers a particle occupies).
    cells.set_window(axis_, layer_range[0], layer_range[1]);
    halo_first_.assign(first.begin(), first.end());
    halo_length_.assign(length.begin(), length.end());
    for (std::size_t q = 0; q < halo_first_.size(); ++q)
      if (halo_length_[q] > 0)
        halo_first_[q] -= CellList<Dim>::kReach, halo_length_[q] += 2 * CellList<Dim>::kReach;
    std::vector<std::vector<char>> out(static_cast<std::size_t>(world_.size()));
    for (std::size_t i = 0; i < n_owned_; ++i) {
      if (s.kind[i] == kInactive) continue;
      const long layer = cells.cell_coordinate(s.x[axis_][i], axis_);
      for (int q = 0; q < world_.size(); ++q)
        if (q != world_.rank() && in_halo(q, layer, cells))
          pack(s, i, out[static_cast<std::size_t>(q)], ghost_field_);
    }
    const auto in = send(out);
    ghost_source_.clear();
    for (std::size_t p = 0; p < in.size(); ++p) {
      const std::size_t k = in[p].size() / ghost_bytes_;
      ghost_source_.insert(ghost_source_.end(), k, static_cast<int>(p));
      append(s, in[p], ghost_field_, ghost_bytes_);
    }
    counters_.ghost_particles += ghost_source_.size();
    counters_.passes++;
  }

  // After the pass's cell-list rebuild (which reorders the state): which slots are ghosts
  // and from whom, and which owned slots each neighbour holds as ghosts, both in the
  // sorted order, which is the same on both sides.
  void after_rebuild(const State& s, const CellList<Dim>& cells) {
    const auto& order = cells.order();
    const std::size_t n = s.size(), ranks = static_cast<std::size_t>(world_.size());
    slot_source_.assign(n, -1);
    receive_.assign(ranks, {});
    send_.assign(ranks, {});
    for (std::size_t a = 0; a < n; ++a) {
      const std::uint32_t was = order[a];
      if (was >= n_owned_) {
        slot_source_[a] = ghost_source_[was - n_owned_];
        receive_[static_cast<std::size_t>(slot_source_[a])].push_back(
            static_cast<std::uint32_t>(a));
      } else if (s.kind[a] != kInactive) {
        const long layer = cells.cell_coordinate(s.x[axis_][a], axis_);
        for (int q = 0; q < world_.size(); ++q)
          if (q != world_.rank() && in_halo(q, layer, cells))
            send_[static_cast<std::size_t>(q)].push_back(static_cast<std::uint32_t>(a));
      }
    }
  }

  // Copies the owners' values of these per-particle arrays onto the ghosts.
  template <class... Arrays> void refresh(Arrays&... arrays) {
    if (!active()) return;
    const std::size_t ranks = static_cast<std::size_t>(world_.size());
    std::vector<std::vector<char>> out(ranks);
    for (std::size_t q = 0; q < ranks; ++q)
      for (std::uint32_t i : send_[q])
        (put(out[q], arrays[i]), ...);
    const auto in = send(out);
    for (std::size_t p = 0; p < ranks; ++p) {
      const char* at = in[p].data();
      for (std::uint32_t i : receive_[p])
        ((std::memcpy(&arrays[i], at, sizeof(arrays[i])), at += sizeof(arrays[i])), ...);
    }
  }

  template <class T, std::size_t K> void refresh_each(std::array<std::vector<T>, K>& arrays) {
    [&]<std::size_t... k>(std::index_sequence<k...>) {
      refresh(arrays[k]...);
    }
    (std::make_index_sequence<K>{});
  }

  // Drops the ghosts (the owned particles keep the pass's order), and their entries of the
  // per-slot vectors `extra`.
  template <class... Extra> void end(State& s, Extra&... extra) {
    std::vector<std::uint8_t> ghost(s.size());
    for (std::size_t a = 0; a < s.size(); ++a)
      ghost[a] = slot_source_[a] >= 0;
    remove(s, ghost);
    (compact(extra, ghost), ...);
    slot_source_.clear();
    cells_in_pass_->clear_window();
  }

  // ---- between steps ---------------------------------------------------------------------
  // Sends each particle that left this rank's slab to its owner, then rebalances the cuts
  // when the imbalance passed the threshold.
  void migrate(State& s, CellList<Dim>& cells) {
    if (!active()) return;
    move_to_owners(s);
    long work = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      work += weight(s, i);
    const std::vector<long> counts = world_.all_gather(work);
    long total = 0, largest = 0;
    for (long c : counts)
      total += c, largest = std::max(largest, c);
    const double mean = double(total) / double(counts.size());
    if (double(largest) > (1.0 + threshold_) * mean) {
      balance(s, cells, false);
      counters_.rebalances++;
    }
  }

  // Every particle on rank 0 (in rank order; the other ranks are left empty), for the
  // rare operations that need them all at once: gas insertion, the bubble's measurement,
  // the SPHysics files. scatter() gives them back to their owners.
  void gather(State& s) {
    if (!active()) return;
    std::vector<std::vector<char>> out(static_cast<std::size_t>(world_.size()));
    if (!world_.root())
      for (std::size_t i = 0; i < s.size(); ++i)
        pack(s, i, out[0]);
    const auto in = send(out);
    if (!world_.root()) s.resize(0);
    for (const auto& part : in)
      append(s, part);
  }
  void scatter(State& s) {
    if (active()) move_to_owners(s);
  }

private:
  int owner_of(double x) const {
    return static_cast<int>(std::upper_bound(cuts_.begin() + 1, cuts_.end() - 1, x) -
                            (cuts_.begin() + 1));
  }

private:
  // The grid of all ranks' particles (the single-process grid), on this rank's cell list.
  void frame(const State& s, CellList<Dim>& cells) const {
    std::array<double, Dim> lo, hi;
    CellList<Dim>::active_bounds(s, lo, hi);
    for (int d = 0; d < Dim; ++d)
      lo[d] = world_.min(lo[d]), hi[d] = world_.max(hi[d]);
    cells.fix_bounds(lo, hi);
    try {
      cells.set_frame(lo, hi);
    } catch (const CellGridError&) {
      throw CellGridError(/*met_on_every_rank=*/true); // the same bounds on every rank
    }
  }

  // The smallest run of layers (first, length) that holds this rank's active particles,
  // wrapping across the seam of a periodic axis; length 0 when it has none.
  std::array<long, 2> occupied_layers(const State& s, const CellList<Dim>& cells) const {
    const long count = cells.cells_along(axis_);
    std::vector<std::uint8_t> occupied(static_cast<std::size_t>(count), 0);
    bool any = false;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.kind[i] != kInactive)
        occupied[static_cast<std::size_t>(cells.cell_coordinate(s.x[axis_][i], axis_))] = 1,
                                                                               any = true;
    if (!any) return {0, 0};
    long first = 0, last = count - 1;
    while (!occupied[static_cast<std::size_t>(first)])
      ++first;
    while (!occupied[static_cast<std::size_t>(last)])
      --last;
    if (!periodic_axis_) return {first, last - first + 1};
    // The largest circular gap of empty layers; the run is its complement.
    long best_gap = 0, best_end = 0, gap = 0;
    for (long k = 0; k < 2 * count; ++k) {
      if (occupied[static_cast<std::size_t>(k % count)])
        gap = 0;
      else if (++gap > best_gap && gap <= count)
        best_gap = gap, best_end = k;
    }
    return {(best_end + 1) % count, count - best_gap};
  }

  bool in_halo(int q, long layer, const CellList<Dim>& cells) const {
    const long length = halo_length_[static_cast<std::size_t>(q)];
    if (length <= 0) return false;
    const long first = halo_first_[static_cast<std::size_t>(q)];
    if (!periodic_axis_) return layer >= first && layer < first + length;
    const long count = cells.cells_along(axis_);
    if (length >= count) return true;
    return ((layer - first) % count + count) % count < length;
  }

  // A particle's share of the work: its interacting neighbours in the last pass, plus one
  // (a wall far from the fluid interacts with nothing; a fluid particle in 3-D with about
  // a hundred). Before the first pass every weight is 1: equal particle counts.
  static long weight(const State& s, std::size_t i) {
    return s.kind[i] == kInactive ? 0 : 1 + static_cast<long>(s.neighbour_count[i]);
  }

  // Equal work per slab from the histogram of weights along the axis, cut between layers.
  void balance(State& s, CellList<Dim>& cells, bool whole_set_everywhere) {
    const int ranks = world_.size();
    if (ranks == 1) {
      cuts_ = {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
      return;
    }
    if (whole_set_everywhere) {
      std::array<double, Dim> lo, hi;
      CellList<Dim>::active_bounds(s, lo, hi);
      cells.set_frame(lo, hi);
    } else {
      frame(s, cells);
    }
    const long count = cells.cells_along(axis_);
    std::vector<std::uint64_t> histogram(static_cast<std::size_t>(count), 0);
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.kind[i] != kInactive)
        histogram[static_cast<std::size_t>(cells.cell_coordinate(s.x[axis_][i], axis_))] +=
            static_cast<std::uint64_t>(weight(s, i));
    if (!whole_set_everywhere) world_.sum_in_place(histogram);
    std::uint64_t total = 0;
    for (auto c : histogram)
      total += c;
    const std::string axis_name = std::string(1, "xyz"[Dim == 2 && axis_ == 1 ? 2 : axis_]);
    if (count < ranks)
      throw InputError("cannot split the domain into " + std::to_string(ranks) + " slabs: only " +
                       std::to_string(count) + " cells of h along " + axis_name + " (use at most " +
                       std::to_string(count) + " ranks)");
    cuts_.assign(static_cast<std::size_t>(ranks) + 1, 0.0);
    cuts_.front() = -std::numeric_limits<double>::infinity();
    cuts_.back() = std::numeric_limits<double>::infinity();
    std::uint64_t below = 0;
    long layer = 0;
    std::vector<std::uint64_t> held(static_cast<std::size_t>(ranks), 0);
    for (int k = 1; k < ranks; ++k) {
      const double target = double(total) * k / ranks;
      // Move the cut up a layer while that brings the count below it closer to the target.
      while (layer < count && std::fabs(double(below + histogram[static_cast<std::size_t>(layer)]) -
                                        target) < std::fabs(double(below) - target))
        below += histogram[static_cast<std::size_t>(layer++)];
      cuts_[static_cast<std::size_t>(k)] = cells.layer_start(layer, axis_);
    }
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.kind[i] != kInactive) held[static_cast<std::size_t>(owner_of(s.x[axis_][i]))]++;
    if (!whole_set_everywhere) world_.sum_in_place(held);
    for (int k = 0; k < ranks; ++k)
      if (held[static_cast<std::size_t>(k)] == 0)
        throw InputError(std::to_string(ranks) + " ranks leave rank " + std::to_string(k) +
                         " without particles (" + std::to_string(s.size()) + " particles in " +
                         std::to_string(count) + " cell layers along " + axis_name +
                         "); use fewer ranks");
    if (whole_set_everywhere) {
      // Keep this rank's slab.
      std::vector<std::uint8_t> other(s.size());
      for (std::size_t i = 0; i < s.size(); ++i)
        other[i] = owner_of(s.x[axis_][i]) != world_.rank();
      remove(s, other);
    } else {
      move_to_owners(s);
    }
  }

  void move_to_owners(State& s) {
    std::vector<std::vector<char>> out(static_cast<std::size_t>(world_.size()));
    std::vector<std::uint8_t> leaving(s.size(), 0);
    for (std::size_t i = 0; i < s.size(); ++i) {
      const int owner = owner_of(s.x[axis_][i]);
      if (owner == world_.rank()) continue;
      leaving[i] = 1;
      pack(s, i, out[static_cast<std::size_t>(owner)]);
      counters_.migrated++;
    }
    remove(s, leaving);
    const auto in = send(out);
    for (const auto& part : in)
      append(s, part);
  }

  std::vector<std::vector<char>> send(const std::vector<std::vector<char>>& out) {
    for (const auto& message : out)
      counters_.bytes_sent += message.size();
    return world_.exchange(out);
  }

  template <class T> static void put(std::vector<char>& out, const T& value) {
    const std::size_t at = out.size();
    out.resize(at + sizeof(T));
    std::memcpy(out.data() + at, &value, sizeof(T));
  }

  // What a pass reads of a neighbour: all a ghost carries (the fields one pass computes
  // for the next are refreshed separately; the others stay zero on a ghost).
  static bool read_by_neighbours(const State& s, const void* array) {
    for (int d = 0; d < Dim; ++d)
      if (array == &s.x[d] || array == &s.v[d]) return true;
    return array == &s.rho || array == &s.p || array == &s.cs || array == &s.mass ||
           array == &s.phase || array == &s.kind || array == &s.id;
  }

  // One particle's entries of the arrays in `fields` (default: every array in use).
  void pack(const State& s, std::size_t i, std::vector<char>& out) const {
    pack(s, i, out, in_use_);
  }
  void pack(const State& s, std::size_t i, std::vector<char>& out,
            const std::vector<bool>& fields) const {
    std::size_t k = 0;
    s.for_each_array([&](const auto& a) {
      if (fields[k++]) put(out, a[i]);
    });
  }

  void append(State& s, const std::vector<char>& records) {
    append(s, records, in_use_, record_bytes_);
  }
  // Appends the records (of the arrays in `fields`, `bytes` each); the other arrays in use
  // grow with value-initialised entries.
  void append(State& s, const std::vector<char>& records, const std::vector<bool>& fields,
              std::size_t bytes) {
    const std::size_t add = records.size() / bytes, n = s.size();
    if (add == 0) return;
    std::size_t k = 0, offset = 0;
    s.for_each_array([&](auto& a) {
      const bool used = in_use_[k], carried = fields[k];
      ++k;
      if (!used) return;
      a.resize(n + add);
      if (!carried) return;
      const std::size_t size = sizeof(a[0]);
      for (std::size_t r = 0; r < add; ++r)
        std::memcpy(&a[n + r], records.data() + r * bytes + offset, size);
      offset += size;
    });
  }

  template <class V> static void compact(V& a, const std::vector<std::uint8_t>& drop) {
    std::size_t out = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (!drop[i]) a[out++] = a[i];
    a.resize(out);
  }

  void remove(State& s, const std::vector<std::uint8_t>& drop) const {
    std::size_t k = 0;
    s.for_each_array([&](auto& a) {
      if (!in_use_[k++]) return;
      std::size_t out = 0;
      for (std::size_t i = 0; i < a.size(); ++i)
        if (!drop[i]) a[out++] = a[i];
      a.resize(out);
    });
  }

  const MpiWorld& world_;
  int axis_;
  bool periodic_axis_;
  double threshold_;
  std::vector<bool> in_use_, ghost_field_;
  std::size_t record_bytes_ = 0, ghost_bytes_ = 0;
  std::vector<double> cuts_; // slab k is [cuts_[k], cuts_[k+1])
  std::size_t n_owned_ = 0;
  CellList<Dim>* cells_in_pass_ = nullptr;
  std::vector<long> halo_first_, halo_length_; // per rank, in layers
  std::vector<int> ghost_source_;              // appended ghosts' ranks, in arrival order
  std::vector<int> slot_source_;               // after the rebuild: -1 owned, else the rank
  std::vector<std::vector<std::uint32_t>> send_, receive_;
  ExchangeCounters counters_;
};

} // namespace intusph
