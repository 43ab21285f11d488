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
// cell owns and cells_of_colour the cells that may run in parallel.
//
// Periodic axes wrap: the domain length is split into whole cells (at least 5) and
// neighbour cells across the seam carry a shift of one period.
#pragma once

#include "sph/physics/particle_state.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace intusph {

// Particles thrown so far out of the domain (a blown-up run) that their cell grid would not
// fit in memory: the solver reports it as a breakdown (last_good.vtu and summary.json).
struct CellGridError : std::runtime_error {
  CellGridError() : std::runtime_error("cell grid too large (particles far outside the domain)") {}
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
    // Which phases each cell holds (bit p for phase p; phases beyond 63 share bit 63), so a
    // pass that only matters where phases meet can skip whole cells.
    cell_phases_.assign(static_cast<std::size_t>(total_cells_), 0);
    for (long c = 0; c < total_cells_; ++c)
      for (std::uint32_t i = cell_begin(c); i < cell_end(c); ++i)
        cell_phases_[static_cast<std::size_t>(c)] |= phase_bit(state.phase[i]);
  }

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

  long total_cells() const { return total_cells_; }
  std::size_t active_count() const { return active_; }
  std::uint32_t cell_begin(long c) const { return cell_start_[static_cast<std::size_t>(c)]; }
  std::uint32_t cell_end(long c) const { return cell_start_[static_cast<std::size_t>(c) + 1]; }

  // The neighbour ranges of cell c (at most kMaxRanges), in a fixed order. Cells next to
  // each other along x are next to each other in memory, so a row of them is one range.
  // Rows are never merged with each other, even where the cells between them are empty:
  // the ranges then depend on the neighbour cells alone, so a distributed run's rank, which
  // holds no particles beyond its halo, sees the same ranges as one process (the force
  // loop's lanes follow the ranges).
  int neighbours(long c, NeighbourRange* out) const { return ranges_from(c, 0, out); }

  // The forward half of c's neighbourhood, for passes that visit each pair once: the
  // neighbour cells after c in the stencil's order (z, then y, then x most significant;
  // offset o is in it exactly when -o is not), c itself first. For an occupied c, range 0
  // starts at c's first particle: a particle i of c takes its pairs in c from i + 1 on.
  int forward_neighbours(long c, NeighbourRange* out) const { return ranges_from(c, kCentre, out); }

  // Colours for the pair-once passes: two cells of one colour have disjoint forward
  // neighbourhoods (they are at least 5 cells apart along an axis where the forward
  // half reaches +-2, or 3 along the most significant one, where it reaches 0..2), so the
  // cells of one colour can run in parallel with no two writing the same particle, and
  // each particle receives its colours' contributions in colour order: the sums are the
  // same for any thread count and any rank count (the colour follows the global cell
  // coordinates). A periodic axis whose cell count is no multiple of the period gives its
  // last, left-over layers a colour each, so that colours stay apart across the seam.
  static constexpr int colour_period(int d) { return d == Dim - 1 ? kReach + 1 : kSpan; }
  long colour_classes(int d) const {
    const long period = colour_period(d);
    if (!periodic_[d] || count_[d] % period == 0) return std::min(period, count_[d]);
    return period + count_[d] % period;
  }
  long colour_count() const {
    long n = 1;
    for (int d = 0; d < Dim; ++d)
      n *= colour_classes(d);
    return n;
  }
  // The cells of colour `colour` (0 <= colour < colour_count()), in index order (x fastest).
  std::vector<long>& cells_of_colour(long colour, std::vector<long>& out) const {
    out.clear();
    std::array<long, Dim> first{}, step{}, last{};
    for (int d = 0; d < Dim; ++d) {
      const long classes = colour_classes(d), a = colour % classes;
      colour /= classes;
      const long period = colour_period(d);
      const long base = periodic_[d] ? count_[d] - count_[d] % period : count_[d];
      if (a < period)
        first[d] = a, step[d] = period, last[d] = base;
      else
        first[d] = base + (a - period), step[d] = 1, last[d] = first[d] + 1;
    }
    for (int d = 0; d < Dim; ++d)
      if (first[d] >= last[d]) return out;
    // An odometer over the colour's coordinates, the first axis turning fastest.
    for (std::array<long, Dim> k = first;;) {
      long index = 0;
      for (int d = 0; d < Dim; ++d)
        index += k[d] * stride_[d];
      out.push_back(index);
      int d = 0;
      for (; d < Dim && (k[d] += step[d]) >= last[d]; ++d)
        k[d] = first[d];
      if (d == Dim) return out;
    }
  }

private:
  static constexpr int kCentre = Dim == 2 ? kSpan * kSpan / 2 : kSpan * kSpan * kSpan / 2;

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
};

} // namespace intusph
