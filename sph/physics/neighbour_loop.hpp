// The one neighbour loop every pass shares (the cell sweep of SPHysics ac / celij / self).
//
// for_each_particle(cells, state, support2, body) calls body(i, neighbours) for every
// particle in cell order, in parallel over cells; neighbours.for_each(f) then calls
// f(j, dx, r2) for every other particle j with 0 < r2 < support2, where dx = x_i - x_j
// (periodic images included) and r2 = |dx|^2; for_each_if(wanted, f) filters j first.
// dx and r2 are taken in double from the double positions, then given to f in the state's
// precision Real (float on the fast path: the difference of two nearby positions is exact).
// neighbours.gather(list, wanted) lists the interacting neighbours instead (compacted, in the
// same order), for a pass that vectorises its physics over them (interactions.hpp).
// Neighbours are visited in a fixed order, so every per-particle sum is the same for any
// number of threads. for_each_particle_forward is the pair-once sweep (SPHysics celij/self):
// each particle's neighbours are only the pairs its cell owns, and the cells run in tiles.
#pragma once

#include "sph/physics/cell_list.hpp"
#include "sph/physics/particle_state.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <thread>
#include <type_traits>
#include <vector>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace intusph {

// The interacting neighbours of one particle, compacted (structure of arrays): j, dx = x_i - x_j
// and r2 in the state's precision, in the neighbours' fixed order. One per thread, reused: it
// grows to the largest candidate count and then never allocates.
template <int Dim, class Real> struct PairList {
  std::size_t n = 0;
  std::vector<std::uint32_t> j;
  std::vector<Real> dx[Dim], r2;
  std::vector<std::uint32_t> keep, range; // scratch: the distance test, each pair's range
  void reserve(std::size_t candidates) {
    if (j.size() >= candidates) return;
    const std::size_t grown = std::max(candidates, 2 * j.size());
    j.resize(grown);
    keep.resize(grown);
    range.resize(grown);
    r2.resize(grown);
    for (int d = 0; d < Dim; ++d)
      dx[d].resize(grown);
  }
};

template <int Dim, class Real = double> class Neighbours {
public:
  Neighbours(const ParticleState<Dim, Real>& s,
             const typename CellList<Dim>::NeighbourRange* ranges, int count, std::uint32_t i,
             double support2)
      : s_(s), ranges_(ranges), count_(count), i_(i), support2_(support2) {}

  template <class F> void for_each(F&& f) const {
    for_each_if([](std::uint32_t) { return true; }, f);
  }

  // As for_each, visiting only the j for which wanted(j) holds; the test runs before the
  // distance is computed (boundary particles skip their boundary neighbours this way).
  template <class P, class F> void for_each_if(P&& wanted, F&& f) const {
    double xi[Dim];
    for (int d = 0; d < Dim; ++d)
      xi[d] = s_.x[d][i_];
    for (int r = 0; r < count_; ++r) {
      const auto& range = ranges_[r];
      for (std::uint32_t j = range.begin; j < range.end; ++j) {
        if (j == i_ || !wanted(j)) continue;
        double dx[Dim], r2 = 0.0;
        for (int d = 0; d < Dim; ++d) {
          dx[d] = xi[d] - (s_.x[d][j] + range.shift[d]);
          r2 += dx[d] * dx[d];
        }
        if (r2 >= support2_ || r2 < 1e-18) continue;
        if constexpr (std::is_same_v<Real, double>) {
          f(j, static_cast<const double*>(dx), r2);
        } else {
          Real dx_real[Dim];
          for (int d = 0; d < Dim; ++d)
            dx_real[d] = static_cast<Real>(dx[d]);
          f(j, static_cast<const Real*>(dx_real), static_cast<Real>(r2));
        }
      }
    }
  }

  // Fills `out` with the neighbours within the support for which wanted(j) holds, in the
  // order for_each visits them, so a pass can vectorise its physics over interacting pairs
  // only (about a sixth of the candidates in 3-D) rather than mask it over every candidate.
  // Three steps: the distance test vectorised over each range's contiguous candidates, the
  // kept indices listed without a branch, then the separations of the kept pairs.
  template <class P> void gather(PairList<Dim, Real>& out, P&& wanted) const {
    double xi[Dim];
    for (int d = 0; d < Dim; ++d)
      xi[d] = s_.x[d][i_];
    std::size_t candidates = 0;
    for (int r = 0; r < count_; ++r)
      candidates += ranges_[r].end - ranges_[r].begin;
    out.reserve(candidates);
    std::size_t n = 0;
    std::uint32_t* js = out.j.data();
    Real* r2s = out.r2.data();
    Real* dxs[Dim];
    for (int d = 0; d < Dim; ++d)
      dxs[d] = out.dx[d].data();
    std::uint32_t* keep = out.keep.data();
    std::uint32_t* range_of = out.range.data();
    const double* x[Dim];
    for (int d = 0; d < Dim; ++d)
      x[d] = s_.x[d].data();
    bool periodic_image = false;
    for (int r = 0; r < count_; ++r)
      for (int d = 0; d < Dim; ++d)
        periodic_image = periodic_image || ranges_[r].shift[d] != 0.0;
    for (int r = 0; r < count_; ++r) {
      const auto& range = ranges_[r];
      const std::uint32_t begin = range.begin;
      const std::size_t length = range.end - range.begin;
      // (i's place in the range; where i is not in it, a value c never takes)
      const std::size_t self = i_ >= begin ? std::size_t{i_ - begin} : length;
      double shifted[Dim];
      const double* candidate_x[Dim]; // offset pointers: the compiler sees contiguous loads
      for (int d = 0; d < Dim; ++d)
        shifted[d] = xi[d] - range.shift[d], candidate_x[d] = x[d] + begin;
        // The distance test, vectorised over the range (contiguous candidates)...
#pragma omp simd
      for (std::size_t c = 0; c < length; ++c) {
        double r2 = 0.0;
        for (int d = 0; d < Dim; ++d) {
          const double dx = shifted[d] - candidate_x[d][c];
          r2 += dx * dx;
        }
        keep[c] = (r2 < support2_) & (r2 >= 1e-18) & (c != self);
      }
      // ...then the kept ones that are wanted listed one after another (branch-free; the
      // range only where a periodic image shifts it)...
      if (periodic_image)
        for (std::size_t c = 0; c < length; ++c) {
          const std::uint32_t j = begin + static_cast<std::uint32_t>(c);
          js[n] = j;
          range_of[n] = static_cast<std::uint32_t>(r);
          n += keep[c] & static_cast<std::uint32_t>(bool(wanted(j)));
        }
      else
        for (std::size_t c = 0; c < length; ++c) {
          const std::uint32_t j = begin + static_cast<std::uint32_t>(c);
          js[n] = j;
          n += keep[c] & static_cast<std::uint32_t>(bool(wanted(j)));
        }
    }
    // ...and their separations.
    if (periodic_image) {
      double shift[CellList<Dim>::kMaxRanges][Dim];
      for (int r = 0; r < count_; ++r)
        for (int d = 0; d < Dim; ++d)
          shift[r][d] = xi[d] - ranges_[r].shift[d];
      for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t j = js[k], r = range_of[k];
        double r2 = 0.0;
        for (int d = 0; d < Dim; ++d) {
          const double dx = shift[r][d] - x[d][j];
          dxs[d][k] = static_cast<Real>(dx);
          r2 += dx * dx;
        }
        r2s[k] = static_cast<Real>(r2);
      }
    } else {
#pragma omp simd
      for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t j = js[k];
        double r2 = 0.0;
        for (int d = 0; d < Dim; ++d) {
          const double dx = xi[d] - x[d][j];
          dxs[d][k] = static_cast<Real>(dx);
          r2 += dx * dx;
        }
        r2s[k] = static_cast<Real>(r2);
      }
    }
    out.n = n;
  }

  // True when some candidate neighbour (in the neighbour cells, before any distance test)
  // satisfies pred: a cheap way to skip particles that cannot see, say, another phase.
  template <class P> bool any_candidate(P&& pred) const {
    for (int r = 0; r < count_; ++r)
      for (std::uint32_t j = ranges_[r].begin; j < ranges_[r].end; ++j)
        if (j != i_ && pred(j)) return true;
    return false;
  }

private:
  const ParticleState<Dim, Real>& s_;
  const typename CellList<Dim>::NeighbourRange* ranges_;
  int count_;
  std::uint32_t i_;
  double support2_;
};

// As for_each_particle, for the cells where cell_wanted(c) holds; the particles of the
// other cells go to skipped(i) (which must leave their per-particle results defined).
template <int Dim, class Real, class CellWanted, class Body, class Skipped>
void for_each_particle_where(const CellList<Dim>& cells, const ParticleState<Dim, Real>& s,
                             double support2, CellWanted&& cell_wanted, Body&& body,
                             Skipped&& skipped) {
  const long total_cells = cells.total_cells();
#pragma omp parallel for schedule(dynamic, 16)
  for (long c = 0; c < total_cells; ++c) {
    const std::uint32_t begin = cells.cell_begin(c), end = cells.cell_end(c);
    if (begin == end || !cells.computes(c)) continue; // (a halo cell: its results are unused)
    if (!cell_wanted(c)) {
      for (std::uint32_t i = begin; i < end; ++i)
        skipped(i);
      continue;
    }
    typename CellList<Dim>::NeighbourRange ranges[CellList<Dim>::kMaxRanges];
    const int nranges = cells.neighbours(c, ranges);
    for (std::uint32_t i = begin; i < end; ++i)
      body(i, Neighbours<Dim, Real>(s, ranges, nranges, i, support2));
  }
}

// Waiting in the pair-once sweep: a short spin, then the core is handed to whoever needs it
// (on a busy machine the tile waited for may belong to a thread that is not running).
inline void pair_once_back_off(int attempt) {
  if (attempt < 64) {
#if defined(__SSE2__)
    _mm_pause();
#endif
  } else {
    std::this_thread::yield();
  }
}

// The pair-once sweep: body(i, neighbours) for every particle, where neighbours holds only the
// pairs (i, j) that i's cell owns (j in i's cell after i, or in its forward cells;
// CellList::forward_neighbours), so every pair is met once and body updates both particles.
// The cells run tile by tile (CellList::pair_once_schedule): each thread takes the next tile
// in the schedule's order and runs it once the earlier tiles next to it are done; a tile that
// is not ready yet waits in the thread's short list while the thread takes later ones. No
// two tiles running at once reach the same particle, so no writes contend, and each
// particle's updates arrive in the schedule's order for any thread count. The pass has one
// synchronisation point, its end, however many threads run it; a thread that falls behind (a
// busy core) holds back only the tiles next to its own. Every occupied cell runs, the halo's
// too (a distributed rank then completes its own particles' sums with the pairs that halo
// cells own; the halo's own sums are left incomplete, and unused).
// for_each_particle_forward_where: the same over the cells where cell_wanted(c) holds (the
// pairs the other cells own are not met; a pass that adds to existing sums skips them).
template <int Dim, class Real, class CellWanted, class Body>
void for_each_particle_forward_where(const CellList<Dim>& cells, const ParticleState<Dim, Real>& s,
                                     double support2, CellWanted&& cell_wanted, Body&& body) {
  auto& plan = cells.pair_once_schedule();
  const std::size_t tiles = plan.tiles();
  const std::uint32_t pass = plan.progress.begin_pass(tiles);
  const auto run_tile = [&](std::size_t t) {
    for (std::uint32_t k = plan.tile_begin[t]; k < plan.tile_begin[t + 1]; ++k) {
      const long c = plan.cells[k];
      if (!cell_wanted(c)) continue;
      typename CellList<Dim>::NeighbourRange ranges[CellList<Dim>::kMaxRanges];
      const int nranges = cells.forward_neighbours(c, ranges);
      for (std::uint32_t i = cells.cell_begin(c); i < cells.cell_end(c); ++i) {
        ranges[0].begin = i + 1; // the pairs within the cell: those after i
        body(i, Neighbours<Dim, Real>(s, ranges, nranges, i, support2));
      }
    }
    plan.finish(t, pass);
  };
  std::atomic<std::size_t> next_tile{0};
#pragma omp parallel
  {
    constexpr int kMaxWaiting = 16;
    std::size_t waiting[kMaxWaiting]; // taken, not ready yet, oldest first
    int n_waiting = 0, idle = 0;
    bool all_taken = false;
    while (!all_taken || n_waiting > 0) {
      bool progressed = false;
      for (int k = 0; k < n_waiting;) {
        if (plan.ready(waiting[k], pass)) {
          run_tile(waiting[k]);
          std::copy(waiting + k + 1, waiting + n_waiting, waiting + k);
          --n_waiting, progressed = true;
        } else {
          ++k;
        }
      }
      if (!all_taken && n_waiting < kMaxWaiting) {
        const std::size_t t = next_tile.fetch_add(1, std::memory_order_relaxed);
        if (t >= tiles)
          all_taken = true;
        else if (plan.ready(t, pass))
          run_tile(t);
        else
          waiting[n_waiting++] = t;
        progressed = true;
      }
      if (progressed)
        idle = 0;
      else
        pair_once_back_off(idle < 64 ? idle++ : idle);
    }
  }
}

template <int Dim, class Real, class Body>
void for_each_particle_forward(const CellList<Dim>& cells, const ParticleState<Dim, Real>& s,
                               double support2, Body&& body) {
  for_each_particle_forward_where<Dim, Real>(
      cells, s, support2, [](long) { return true; }, body);
}

template <int Dim, class Real, class Body>
void for_each_particle(const CellList<Dim>& cells, const ParticleState<Dim, Real>& s,
                       double support2, Body&& body) {
  for_each_particle_where<Dim, Real>(
      cells, s, support2, [](long) { return true; }, body, [](std::uint32_t) {});
}

} // namespace intusph
