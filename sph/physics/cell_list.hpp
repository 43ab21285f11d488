// Cell-linked list with cells of at least h, half the support (replaces SPHysics
// ini_divide, divide and keep_list, whose cells are 2h). A particle's candidates are the
// 5^Dim cells around its own, each row of 5 along x one contiguous range: 125 h^3 of
// candidates in 3-D instead of 27 (2h)^3 = 216 h^3, so 42 % fewer distance tests for the
// same neighbours. Particles are reordered by cell after every rebuild, so a cell's particles
// are contiguous and the interaction loop streams memory (the ordered cells of
// DualSPHysics). The sort is a counting sort by cell, then by id within a cell: O(N),
// deterministic.
//
// For passes that meet each pair once, forward_neighbours gives the half of the stencil a
// cell owns and pair_once_schedule the tiles of cells that may run in parallel.
//
// Periodic axes wrap: the domain length is split into whole cells (at least 5) and
// neighbour cells across the seam carry a shift of one period.
#pragma once

#include "sph/physics/particle_state.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace intusph {

// Particles thrown so far out of the domain (a blown-up run) that their cell grid would not
// fit in memory: the solver reports it as a breakdown (last_good.vtu and summary.json).
// every_rank: the grid was framed on bounds combined over the ranks, so every rank of a
// distributed run meets the same error at the same call and all can end the run together.
struct CellGridError : std::runtime_error {
  explicit CellGridError(bool met_on_every_rank = false)
      : std::runtime_error("cell grid too large (particles far outside the domain)"),
        every_rank(met_on_every_rank) {}
  bool every_rank;
};

template <int Dim> class CellList {
public:
  struct NeighbourRange {
    std::uint32_t begin, end;
    std::array<double, Dim> shift; // added to x_j
  };
  // Cells per support length along each axis, and the most neighbour ranges of a cell.
  static constexpr int kCellsPerSupport = 2;
  static constexpr int kReach = kCellsPerSupport; // neighbour cells either side
  static constexpr int kSpan = 2 * kReach + 1;    // cells along each axis
  // one range per row along x, two where the row wraps across a periodic seam
  static constexpr int kMaxRanges = 2 * (Dim == 2 ? kSpan : kSpan * kSpan);

  // lower/upper bound the particle positions; periodic axes use exactly [lower, upper).
  void configure(double support, const std::array<bool, Dim>& periodic,
                 const std::array<double, Dim>& period_min,
                 const std::array<double, Dim>& period_max) {
    support_ = support;
    cell_ = support / kCellsPerSupport;
    periodic_ = periodic;
    tile_of_cell_.clear(); // (the tiling follows the periodic axes too)
    period_min_ = period_min;
    period_max_ = period_max;
  }

  // A distributed run fixes the grid's bounds to those of all ranks' particles (the
  // single-process grid), so that every rank numbers the cells alike; unset, a rebuild takes
  // the bounds of the particles it holds.
  void fix_bounds(const std::array<double, Dim>& lo, const std::array<double, Dim>& hi) {
    fixed_ = true, fixed_lo_ = lo, fixed_hi_ = hi;
  }

  void release_bounds() { fixed_ = false; }

  // A distributed run's passes compute only the cell layers (along `axis`, from `first`,
  // wrapping on a periodic axis) that hold the rank's own particles; the halo's layers
  // are read, never computed.
  void set_window(int axis, long first, long length) {
    window_axis_ = axis, window_first_ = first, window_length_ = length;
  }
  void clear_window() { window_axis_ = -1; }
  bool computes(long c) const {
    if (window_axis_ < 0) return true;
    const long count = count_[window_axis_];
    const long k = (c / stride_[window_axis_]) % count;
    return ((k - window_first_) % count + count) % count < window_length_;
  }

  // The grid over particles within [lo, hi] (the bounds of the active particles).
  void set_frame(const std::array<double, Dim>& lo, const std::array<double, Dim>& hi) {
    schedule_built_ = false;
    total_cells_ = 1;
    for (int d = 0; d < Dim; ++d) {
      if (periodic_[d]) {
        origin_[d] = period_min_[d];
        const double length = period_max_[d] - period_min_[d];
        count_[d] = static_cast<long>(std::floor(length / cell_));
        if (count_[d] < kSpan)
          throw std::runtime_error("periodic length " + std::to_string(length) +
                                   " is shorter than 2.5 kernel supports (" +
                                   std::to_string(kSpan * cell_) + ")");
        size_[d] = length / static_cast<double>(count_[d]);
      } else {
        origin_[d] = lo[d] - 0.1 * support_;
        size_[d] = cell_;
        // Checked before the cast and the product: particles thrown far out (a blown-up
        // run) would overflow them.
        const double cells = (hi[d] - origin_[d]) / cell_ + 1.0;
        if (!(cells < 4.0e8)) throw CellGridError();
        count_[d] = static_cast<long>(cells);
      }
      if (total_cells_ > 400'000'000L / count_[d]) throw CellGridError();
      stride_[d] = total_cells_;
      total_cells_ *= count_[d];
    }
    if (total_cells_ > 400'000'000L) throw CellGridError();
  }

  // The cell coordinate of position x along axis d, in the current frame.
  long cell_coordinate(double x, int d) const {
    return std::clamp(static_cast<long>((x - origin_[d]) / size_[d]), 0L, count_[d] - 1);
  }
  long cells_along(int d) const { return count_[d]; }
  // Where cell layer k along axis d begins, in the current frame.
  double layer_start(long k, int d) const { return origin_[d] + double(k) * size_[d]; }
  // The last rebuild's permutation: slot a now holds the particle that was at order()[a].
  const std::vector<std::uint32_t>& order() const { return order_; }

  // The bounds of the active particles of `state` (lo > hi when there are none).
  template <class Real>
  static void active_bounds(const ParticleState<Dim, Real>& state, std::array<double, Dim>& lo,
                            std::array<double, Dim>& hi) {
    for (int d = 0; d < Dim; ++d)
      lo[d] = 1e300, hi[d] = -1e300;
    for (std::size_t i = 0; i < state.size(); ++i) {
      if (state.kind[i] == kInactive) continue;
      for (int d = 0; d < Dim; ++d)
        lo[d] = std::min(lo[d], state.x[d][i]), hi[d] = std::max(hi[d], state.x[d][i]);
    }
  }

  // Rebuilds the grid over the active particles and returns the permutation that sorts
  // them by cell (inactive particles go last); applies it to `state`. Within a cell the
  // particles are in id order, so every neighbour sum runs in an order that depends on the
  // particles alone: not on their history, the thread count or the rank count.
  template <class Real> void rebuild(ParticleState<Dim, Real>& state) {
    const std::size_t n = state.size();
    std::array<double, Dim> lo, hi;
    if (fixed_)
      lo = fixed_lo_, hi = fixed_hi_;
    else
      active_bounds(state, lo, hi);
    set_frame(lo, hi);

    cell_of_.resize(n);
    cell_start_.assign(static_cast<std::size_t>(total_cells_) + 2, 0);
    const auto inactive_cell = static_cast<std::uint32_t>(total_cells_);
    for (std::size_t i = 0; i < n; ++i) {
      std::uint32_t c = inactive_cell;
      if (state.kind[i] != kInactive) {
        long index = 0;
        for (int d = 0; d < Dim; ++d) {
          long k = static_cast<long>((state.x[d][i] - origin_[d]) / size_[d]);
          k = std::clamp(k, 0L, count_[d] - 1);
          index += k * stride_[d];
        }
        c = static_cast<std::uint32_t>(index);
      }
      cell_of_[i] = c;
      cell_start_[c + 1]++;
    }
    for (std::size_t c = 1; c < cell_start_.size(); ++c)
      cell_start_[c] += cell_start_[c - 1];
    order_.resize(n);
    std::vector<std::uint32_t> cursor(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      order_[cursor[cell_of_[i]]++] = static_cast<std::uint32_t>(i);
    // Id order within each cell (insertion sort: a cell holds a few particles, and they are
    // mostly in order already from the last rebuild).
    for (std::size_t c = 0; c + 1 < cell_start_.size(); ++c)
      for (std::uint32_t a = cell_start_[c] + 1; a < cell_start_[c + 1]; ++a) {
        const std::uint32_t moving = order_[a];
        std::uint32_t b = a;
        for (; b > cell_start_[c] && state.id[order_[b - 1]] > state.id[moving]; --b)
          order_[b] = order_[b - 1];
        order_[b] = moving;
      }
    state.for_each_array([&](auto& a) { permute(a); });
    active_ = cell_start_[static_cast<std::size_t>(total_cells_)];
    schedule_built_ = false;
    // Which phases each cell holds (bit p for phase p; phases beyond 63 share bit 63), so a
    // pass that only matters where phases meet can skip whole cells.
    cell_phases_.assign(static_cast<std::size_t>(total_cells_), 0);
    for (long c = 0; c < total_cells_; ++c)
      for (std::uint32_t i = cell_begin(c); i < cell_end(c); ++i)
        cell_phases_[static_cast<std::size_t>(c)] |= phase_bit(state.phase[i]);
  }

  // The phases of cell c's own particles (bit p for phase p).
  std::uint64_t phases_in(long c) const { return cell_phases_[static_cast<std::size_t>(c)]; }

  static std::uint64_t phase_bit(int phase) { return std::uint64_t{1} << std::clamp(phase, 0, 63); }

  // The phases present in cell c and its neighbour cells: every phase a particle of c can
  // see within 2h.
  std::uint64_t neighbourhood_phases(long c) const {
    std::uint64_t mask = 0;
    visit_neighbour_cells(c, [&](long index, const std::array<double, Dim>&, int) {
      mask |= cell_phases_[static_cast<std::size_t>(index)];
    });
    return mask;
  }

  // out[c] = neighbourhood_phases(c) for every cell, by the separable dilation below (Dim x
  // kSpan visits a cell, not kSpan^Dim).
  void neighbourhood_phases_of_every_cell(std::vector<std::uint64_t>& out) const {
    out.resize(static_cast<std::size_t>(total_cells_));
#pragma omp parallel for schedule(static)
    for (long c = 0; c < total_cells_; ++c)
      out[static_cast<std::size_t>(c)] = cell_phases_[static_cast<std::size_t>(c)];
    dilate_over_neighbours(out);
  }

  // values[c] replaced, for every cell c, by the OR of values over c's neighbour cells (the
  // cells visit_neighbour_cells visits: kReach either side along each axis, wrapping across
  // a periodic axis). Separable: kSpan cells along one axis at a time, so a pass pays
  // Dim * kSpan per cell where visiting the neighbourhood of each cell pays kSpan^Dim.
  template <class T> void dilate_over_neighbours(std::vector<T>& values) const {
    // (The calling thread's buffer, named by a reference: inside the parallel loop below a
    // thread_local name would be each thread's own, empty one.)
    static thread_local std::vector<T> buffer;
    std::vector<T>& along = buffer;
    along.resize(values.size());
    for (int d = 0; d < Dim; ++d) {
      const long count = count_[d], stride = stride_[d];
#pragma omp parallel for schedule(static)
      for (long c = 0; c < total_cells_; ++c) {
        const long k = (c / stride) % count;
        T v = 0;
        for (long o = -kReach; o <= kReach; ++o) {
          long kk = k + o;
          if (kk < 0 || kk >= count) {
            if (!periodic_[d]) continue;
            kk = kk < 0 ? kk + count : kk - count;
          }
          v |= values[static_cast<std::size_t>(c + (kk - k) * stride)];
        }
        along[static_cast<std::size_t>(c)] = v;
      }
      values.swap(along);
    }
  }

  long total_cells() const {
    return total_cells_;
  }
  std::size_t active_count() const {
    return active_;
  }
  std::uint32_t cell_begin(long c) const {
    return cell_start_[static_cast<std::size_t>(c)];
  }
  std::uint32_t cell_end(long c) const {
    return cell_start_[static_cast<std::size_t>(c) + 1];
  }

  // The neighbour ranges of cell c (at most kMaxRanges), in a fixed order. Cells next to
  // each other along x are next to each other in memory, so a row of them is one range.
  // Rows are never merged with each other, even where the cells between them are empty:
  // the ranges then depend on the neighbour cells alone, so a distributed run's rank, which
  // holds no particles beyond its halo, sees the same ranges as one process (the force
  // loop's lanes follow the ranges).
  int neighbours(long c, NeighbourRange* out) const {
    return ranges_from(c, 0, out);
  }

  // The forward half of c's neighbourhood, for passes that visit each pair once: the
  // neighbour cells after c in the stencil's order (z, then y, then x most significant;
  // offset o is in it exactly when -o is not), c itself first. For an occupied c, range 0
  // starts at c's first particle: a particle i of c takes its pairs in c from i + 1 on.
  int forward_neighbours(long c, NeighbourRange* out) const {
    return ranges_from(c, kCentre, out);
  }

  // The schedule of the pair-once passes (for_each_particle_forward). The cells are grouped
  // in tiles of kTileCells^Dim cells, each run start to end by one thread, and a tile's
  // writes reach its own cells and up to kReach cells beyond; kTileCells >= 2 kReach, so
  // only tiles next to each other (including diagonally, and across a periodic seam) can
  // write the same particle. Such neighbours run in the schedule's order: a tile waits for
  // its neighbours that come earlier (its predecessors), and nothing else waits. The order is
  // by checkerboard colour (2^Dim colours, the parity of the tile's coordinates), then by
  // tile index, so a tile's predecessors are never its own colour (except across a periodic
  // seam with an odd tile count) and the tiles of one colour run in parallel. Each particle
  // then receives its terms in the schedule's order, which follows the global cell
  // coordinates: the same sums for any thread count and any rank count (a rank's tiles are
  // the global ones cut to its cells, in the same order), and across a restart.
  // The size: a tile's writes beyond its own cells move cache lines to the core that runs
  // the neighbour, so large tiles pay (2-D dam break, 2 threads: the pass 1.5x faster at 16
  // cells than at 4); the tiles must still outnumber the threads. 16^2 cells in 2-D, 8^3 in
  // 3-D: a few hundred tiles on the matched dam breaks.
  static constexpr int kTileCells = Dim == 2 ? 16 : 8;
  static_assert(kTileCells >= 2 * kReach);
  struct PairOnceSchedule {
    // The occupied cells, tile by tile in schedule order: tile t holds cells
    // cells[tile_begin[t] .. tile_begin[t + 1]), in index order.
    std::vector<long> cells;
    std::vector<std::uint32_t> tile_begin;
    // Tile t waits for the tiles predecessors[pred_begin[t] .. pred_begin[t + 1]), given by
    // their schedule positions (all below t).
    std::vector<std::uint32_t> pred_begin, predecessors;
    std::size_t tiles() const { return tile_begin.empty() ? 0 : tile_begin.size() - 1; }
    // Which tiles the running pass has finished: tile t is done when done(t) equals the
    // pass's number, so no flag is cleared between passes.
    struct Progress {
      std::unique_ptr<std::atomic<std::uint32_t>[]> flags;
      std::size_t size = 0;
      std::uint32_t pass = 0;
      Progress() = default;
      Progress(const Progress&) {} // a copy starts afresh
      Progress& operator=(const Progress&) { return *this; }
      // Starts a pass over `tiles` tiles and returns its number.
      std::uint32_t begin_pass(std::size_t tiles) {
        if (tiles > size || ++pass == 0) {
          size = std::max(tiles, size);
          flags = std::make_unique<std::atomic<std::uint32_t>[]>(size);
          for (std::size_t t = 0; t < size; ++t)
            flags[t].store(0, std::memory_order_relaxed);
          pass = 1;
        }
        return pass;
      }
    } progress;
    bool ready(std::size_t t, std::uint32_t pass) const {
      for (std::uint32_t k = pred_begin[t]; k < pred_begin[t + 1]; ++k)
        if (progress.flags[predecessors[k]].load(std::memory_order_acquire) != pass) return false;
      return true;
    }
    void finish(std::size_t t, std::uint32_t pass) const {
      progress.flags[t].store(pass, std::memory_order_release);
    }
  };

  // The tile coordinate of cell layer k along axis d: whole tiles from the origin; a
  // periodic axis gives its left-over layers to its last tile, so that tiles across the seam
  // are whole too.
  long tiles_along(int d) const {
    const long n = count_[d] / kTileCells;
    if (periodic_[d]) return std::max(n, 1L);
    return n + (count_[d] % kTileCells != 0 ? 1 : 0);
  }
  long tile_of_layer(long k, int d) const {
    return std::min(k / kTileCells, tiles_along(d) - 1);
  }

  // The schedule for the current grid, built on first use after a rebuild (from serial code:
  // the pair-once sweep asks for it before its threads start).
  PairOnceSchedule& pair_once_schedule() const {
    if (!schedule_built_) build_schedule();
    return schedule_;
  }

private:
  static constexpr int kCentre = Dim == 2 ? kSpan * kSpan / 2 : kSpan * kSpan * kSpan / 2;

  // The tiling of the current frame, kept while the frame's cell counts stay the same (most
  // rebuilds): each cell's tile, every tile in schedule order (by colour, then by index), and
  // each tile's neighbours (3^Dim - 1 offsets, wrapping on a periodic axis, each once).
  void build_tiling() const {
    if (tiling_count_ == count_ && !tile_of_cell_.empty()) return;
    tiling_count_ = count_;
    std::array<long, Dim> tiles{}, tile_stride{};
    long total_tiles = 1;
    for (int d = 0; d < Dim; ++d) {
      tiles[d] = tiles_along(d);
      tile_stride[d] = total_tiles;
      total_tiles *= tiles[d];
    }
    tile_of_cell_.resize(static_cast<std::size_t>(total_cells_));
    for (long c = 0; c < total_cells_; ++c) {
      long tile = 0, rest = c;
      for (int d = Dim - 1; d >= 0; --d) {
        const long k = rest / stride_[d];
        rest -= k * stride_[d];
        tile += tile_of_layer(k, d) * tile_stride[d];
      }
      tile_of_cell_[static_cast<std::size_t>(c)] = static_cast<std::uint32_t>(tile);
    }
    const auto colour_of = [&](long tile) {
      long colour = 0;
      for (int d = Dim - 1; d >= 0; --d)
        colour = 2 * colour + ((tile / tile_stride[d]) % tiles[d]) % 2;
      return colour;
    };
    tile_order_.clear();
    for (long colour = 0; colour < (1L << Dim); ++colour)
      for (long t = 0; t < total_tiles; ++t)
        if (colour_of(t) == colour) tile_order_.push_back(static_cast<std::uint32_t>(t));
    tile_neighbour_begin_.assign(static_cast<std::size_t>(total_tiles) + 1, 0);
    tile_neighbours_.clear();
    constexpr int offsets = Dim == 2 ? 9 : 27;
    for (long t = 0; t < total_tiles; ++t) {
      const std::size_t first = tile_neighbours_.size();
      for (int m = 0; m < offsets; ++m) {
        const int offset[3] = {m % 3 - 1, (m / 3) % 3 - 1, m / 9 - 1};
        long neighbour = 0;
        bool valid = true;
        for (int d = 0; d < Dim && valid; ++d) {
          long kk = (t / tile_stride[d]) % tiles[d] + offset[d];
          if (kk < 0 || kk >= tiles[d]) {
            if (periodic_[d])
              kk = (kk + tiles[d]) % tiles[d];
            else
              valid = false;
          }
          neighbour += kk * tile_stride[d];
        }
        const auto q = static_cast<std::uint32_t>(neighbour);
        // (a periodic axis of one or two tiles reaches the same neighbour twice, or itself)
        if (valid && neighbour != t &&
            std::find(tile_neighbours_.begin() + static_cast<std::ptrdiff_t>(first),
                      tile_neighbours_.end(), q) == tile_neighbours_.end())
          tile_neighbours_.push_back(q);
      }
      tile_neighbour_begin_[static_cast<std::size_t>(t) + 1] =
          static_cast<std::uint32_t>(tile_neighbours_.size());
    }
  }

  // The schedule over the occupied cells: the occupied tiles in the tiling's order, their
  // cells, and as predecessors their occupied neighbours that come earlier.
  void build_schedule() const {
    build_tiling();
    const std::size_t total_tiles = tile_neighbour_begin_.size() - 1;
    tile_cell_count_.assign(total_tiles, 0);
    for (long c = 0; c < total_cells_; ++c)
      if (cell_begin(c) != cell_end(c))
        tile_cell_count_[tile_of_cell_[static_cast<std::size_t>(c)]]++;
    tile_position_.assign(total_tiles, kNoTile);
    schedule_tile_.clear();
    for (const std::uint32_t t : tile_order_)
      if (tile_cell_count_[t] > 0) {
        tile_position_[t] = static_cast<std::uint32_t>(schedule_tile_.size());
        schedule_tile_.push_back(t);
      }
    const std::size_t occupied = schedule_tile_.size();
    auto& plan = schedule_;
    plan.tile_begin.assign(occupied + 1, 0);
    for (std::size_t p = 0; p < occupied; ++p)
      plan.tile_begin[p + 1] = plan.tile_begin[p] + tile_cell_count_[schedule_tile_[p]];
    plan.cells.resize(plan.tile_begin[occupied]);
    std::vector<std::uint32_t>& cursor = tile_cell_count_; // reused as each tile's next slot
    for (std::size_t p = 0; p < occupied; ++p)
      cursor[schedule_tile_[p]] = plan.tile_begin[p];
    for (long c = 0; c < total_cells_; ++c)
      if (cell_begin(c) != cell_end(c))
        plan.cells[cursor[tile_of_cell_[static_cast<std::size_t>(c)]]++] = c;
    plan.pred_begin.assign(occupied + 1, 0);
    plan.predecessors.clear();
    for (std::size_t p = 0; p < occupied; ++p) {
      const std::uint32_t t = schedule_tile_[p];
      for (std::uint32_t m = tile_neighbour_begin_[t]; m < tile_neighbour_begin_[t + 1]; ++m) {
        const std::uint32_t q = tile_position_[tile_neighbours_[m]];
        if (q < p) plan.predecessors.push_back(q); // (kNoTile, an empty tile, is never below)
      }
      plan.pred_begin[p + 1] = static_cast<std::uint32_t>(plan.predecessors.size());
    }
    schedule_built_ = true;
  }

  // The occupied neighbour cells of c from stencil offset `first_offset` on, as ranges: cells
  // next to each other along x are next to each other in memory, so a row of them is one
  // range (see neighbours()).
  int ranges_from(long c, int first_offset, NeighbourRange* out) const {
    int count = 0, last_row = -1;
    visit_neighbour_cells(
        c,
        [&](long index, const std::array<double, Dim>& shift, int row) {
          const std::uint32_t b = cell_start_[static_cast<std::size_t>(index)];
          const std::uint32_t e = cell_start_[static_cast<std::size_t>(index) + 1];
          if (b == e) return;
          if (count > 0 && row == last_row && out[count - 1].end == b &&
              out[count - 1].shift == shift)
            out[count - 1].end = e;
          else
            out[count++] = NeighbourRange{b, e, shift};
          last_row = row;
        },
        first_offset);
    return count;
  }

  // Calls f(index, shift, row) for each existing neighbour cell of c (itself included), in a
  // fixed order; shift is the periodic image offset added to the neighbour's positions, row
  // numbers the rows along x of the neighbourhood.
  template <class F> void visit_neighbour_cells(long c, F&& f, int first_offset = 0) const {
    std::array<long, Dim> k;
    long rest = c;
    for (int d = Dim - 1; d >= 0; --d)
      k[d] = rest / stride_[d], rest -= k[d] * stride_[d];
    constexpr int total = Dim == 2 ? kSpan * kSpan : kSpan * kSpan * kSpan;
    for (int m = first_offset; m < total; ++m) {
      const int offset[3] = {m % kSpan - kReach, (m / kSpan) % kSpan - kReach,
                             (m / (kSpan * kSpan)) % kSpan - kReach};
      long index = 0;
      std::array<double, Dim> shift{};
      bool valid = true;
      for (int d = 0; d < Dim; ++d) {
        long kk = k[d] + offset[d];
        if (kk < 0 || kk >= count_[d]) {
          if (!periodic_[d]) {
            valid = false;
            break;
          }
          const double period = period_max_[d] - period_min_[d];
          shift[d] = kk < 0 ? -period : period;
          kk = kk < 0 ? kk + count_[d] : kk - count_[d];
        }
        index += kk * stride_[d];
      }
      if (valid) f(index, shift, m / kSpan);
    }
  }

  // The arrays trade buffers with one scratch per type. An empty array (a field of an option
  // not in use) is left alone: swapped, it would keep a scratch buffer's full capacity.
  template <class T> void permute(std::vector<T>& a) {
    if (a.empty()) return;
    scratch<T>().resize(a.size());
    auto& tmp = scratch<T>();
    for (std::size_t i = 0; i < a.size(); ++i)
      tmp[i] = a[order_[i]];
    a.swap(tmp);
  }
  template <class T> std::vector<T>& scratch() {
    static thread_local std::vector<T> buffer;
    return buffer;
  }

  double support_ = 1.0, cell_ = 0.5;
  bool fixed_ = false;
  int window_axis_ = -1;
  long window_first_ = 0, window_length_ = 0;
  std::array<double, Dim> fixed_lo_{}, fixed_hi_{};
  std::array<bool, Dim> periodic_{};
  std::array<double, Dim> period_min_{}, period_max_{};
  std::array<double, Dim> origin_{}, size_{};
  std::array<long, Dim> count_{}, stride_{};
  long total_cells_ = 0;
  std::size_t active_ = 0;
  std::vector<std::uint32_t> cell_of_, cell_start_, order_;
  std::vector<std::uint64_t> cell_phases_;
  // The pair-once schedule and its scratch, rebuilt on first use after each rebuild.
  static constexpr std::uint32_t kNoTile = 0xffffffffu;
  mutable bool schedule_built_ = false;
  mutable PairOnceSchedule schedule_;
  mutable std::vector<std::uint32_t> tile_cell_count_, tile_position_, schedule_tile_;
  mutable std::array<long, Dim> tiling_count_{};
  mutable std::vector<std::uint32_t> tile_of_cell_, tile_order_, tile_neighbour_begin_,
      tile_neighbours_;
};

} // namespace intusph
