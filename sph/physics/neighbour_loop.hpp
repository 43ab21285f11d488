// The one neighbour loop every pass shares (the cell sweep of SPHysics ac / celij / self).
//
// for_each_particle(cells, state, support2, body) calls body(i, neighbours) for every
// particle in cell order, in parallel over cells; neighbours.for_each(f) then calls
// f(j, dx, r2) for every other particle j with 0 < r2 < support2, where dx = x_i - x_j
// (periodic images included) and r2 = |dx|^2; for_each_if(wanted, f) filters j first.
// dx and r2 are taken in double from the double positions, then given to f in the state's
// precision Real (float on the fast path: the difference of two nearby positions is exact).
// neighbours.gather(list, fluid_only) lists the interacting neighbours instead (compacted, in the
// same order), for a pass that vectorises its physics over them (interactions.hpp); given the
// state's float scan positions it tests its candidates in float first (scan_bounds).
// Neighbours are visited in a fixed order, so every per-particle sum is the same for any
// number of threads. for_each_particle_forward is the pair-once sweep (SPHysics celij/self):
// each particle's neighbours are only the pairs its cell owns, and the cells run in tiles.
#pragma once

#include "sph/physics/cell_list.hpp"
#include "sph/physics/particle_state.hpp"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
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

// The candidate scan in float, twice the lanes of double (DualSPHysics scans in float too,
// on positions relative to its cells). Positions relative to the cell grid's origin, rounded
// to float, are each within u X of exact (u = 2^-24, X the largest |x - origin|), a candidate
// shifted by a periodic image within u (X + P) (P the largest shift), and their difference
// within u |dx| more, so per axis the float separation of a pair near the support is within
// e = u (2 X + P + 2 support) of the exact one; `reach` is 2 X + P. A float distance below
// the support less 2 sqrt(Dim) e is inside it for certain, one above the support plus that is
// outside for certain (each squared with room for the rounding of the float sum), and so for
// the coincidence bound (1e-9); a candidate between is undecided, and the double test decides
// it alone. So the pairs, their order and their separations are those of the
// double scan, bit for bit. scan_bounds gives no bounds (scan in double) where the domain spans
// so many supports that float cannot tell them apart (e would reach a hundredth of the
// support).
template <int Dim> ScanBounds scan_bounds(double support, double reach) {
  const double u = std::ldexp(1.0, -24), room = std::ldexp(1.0, -20);
  const double widening = 2.0 * std::sqrt(double(Dim)) * u * (reach + 2.0 * support);
  if (!(widening < 0.01 * support)) return {};
  const auto up = [&](double r) {
    return std::nextafter(static_cast<float>(r * r * (1.0 + room)), INFINITY);
  };
  const auto down = [&](double r) {
    return r <= 0.0 ? 0.0f : std::nextafter(static_cast<float>(r * r * (1.0 - room)), 0.0f);
  };
  constexpr double kCoincident = 1e-9; // sqrt of the exact test's 1e-18
  return {up(support + widening), down(support - widening), up(kCoincident + widening),
          down(kCoincident - widening)};
}

// Entries past the end that the float scan may read (the scan arrays) and write (a pair list).
inline constexpr std::size_t kListSlack = 8;

// The float scan positions of a state, written by a pass over its particles (the rates pass,
// in its zeroing loop): begin_scan_positions before it, write_scan_position(s, i) for every
// particle (it returns i's largest |x - origin|, 0 for an inactive particle), then
// finish_scan_positions with the largest of those, which sets the bounds.
template <int Dim, class Real>
void begin_scan_positions(ParticleState<Dim, Real>& s, const CellList<Dim>& cells) {
  auto& scan = s.scan;
  scan.fluid.resize(s.size() + kListSlack);
  for (int d = 0; d < Dim; ++d) {
    scan.x[d].resize(s.size() + kListSlack);
    scan.origin[d] = cells.layer_start(0, d);
  }
}
template <int Dim, class Real>
double write_scan_position(ParticleState<Dim, Real>& s, std::size_t i) {
  auto& scan = s.scan;
  double largest = 0.0;
  for (int d = 0; d < Dim; ++d) {
    const double offset = s.x[d][i] - scan.origin[d];
    scan.x[d][i] = static_cast<float>(offset);
    largest = std::max(largest, std::fabs(offset));
  }
  scan.fluid[i] = s.kind[i] == kFluid;
  return s.kind[i] == kInactive ? 0.0 : largest;
}
template <int Dim, class Real>
void finish_scan_positions(ParticleState<Dim, Real>& s, const CellList<Dim>& cells, double support,
                           double largest_offset) {
  // (a periodic image's shift is at most the grid's extent along its axis)
  double grid_extent = 0.0;
  for (int d = 0; d < Dim; ++d)
    grid_extent =
        std::max(grid_extent, cells.layer_start(cells.cells_along(d), d) - s.scan.origin[d]);
  s.scan.bounds = scan_bounds<Dim>(support, 2.0 * largest_offset + grid_extent);
}

// Listing the kept candidates of a range: js[n++] = begin + c for every c with keep[c] != 0, in
// order; returns the new n. With AVX2, eight candidates at a time (their flags a bit mask, the
// kept indices moved to the front by a permutation looked up by that mask; the stores may
// write up to 8 entries past the end, which PairList reserves); elsewhere one at a time,
// without a branch.
#if defined(__AVX2__)
struct LeftPackTable {
  alignas(32) std::uint32_t lanes[256][8];
  constexpr LeftPackTable() : lanes{} {
    for (int mask = 0; mask < 256; ++mask) {
      int k = 0;
      for (int lane = 0; lane < 8; ++lane)
        if (mask & (1 << lane)) lanes[mask][k++] = static_cast<std::uint32_t>(lane);
    }
  }
};
inline constexpr LeftPackTable kLeftPack{};
#endif
inline std::size_t list_kept(const std::uint32_t* keep, std::size_t length, std::uint32_t begin,
                             std::uint32_t* js, std::size_t n) {
  std::size_t c = 0;
#if defined(__AVX2__)
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (; c + 8 <= length; c += 8) {
    const __m256i flags = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(keep + c));
    const int mask = _mm256_movemask_ps(_mm256_castsi256_ps(_mm256_slli_epi32(flags, 31)));
    const __m256i index = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(begin + c)), lane);
    const __m256i order =
        _mm256_load_si256(reinterpret_cast<const __m256i*>(kLeftPack.lanes[mask]));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(js + n),
                        _mm256_permutevar8x32_epi32(index, order));
    n += static_cast<std::size_t>(std::popcount(static_cast<unsigned>(mask)));
  }
#endif
  for (; c < length; ++c) {
    js[n] = begin + static_cast<std::uint32_t>(c);
    n += keep[c];
  }
  return n;
}

// One range's candidates tested in float, 8 at a time (the scan arrays hold 8 entries past
// their particles, so the last block reads past the range, its extra lanes masked off), the
// kept ones listed at js + n as they are found (list_kept's permutation). A candidate float
// cannot decide (scan_bounds: within a few millionths of the support or of coincidence) is
// decided by exact(c), the double test. self: i's place in the range (length where it is not
// in it). AVX2 only: elsewhere kFloatScan is false and every range runs in double.
#if defined(__AVX2__)
inline constexpr bool kFloatScan = true;
// (inlined: it runs once per range, a dozen times or more per particle; compilers that do not
// know the attribute ignore it)
template <int Dim, class Exact>
[[gnu::always_inline]] inline void
scan_range_in_float(const float* const* candidate_x, const float* shifted,
                    const std::uint8_t* fluid, std::uint32_t length, std::uint32_t self,
                    bool fluid_partners_only, const ScanBounds& bounds, Exact&& exact,
                    std::uint32_t begin, std::uint32_t* js, std::size_t& n) {
  const __m256 outer2 = _mm256_set1_ps(bounds.outer2), inner2 = _mm256_set1_ps(bounds.inner2),
               apart2 = _mm256_set1_ps(bounds.apart2), together2 = _mm256_set1_ps(bounds.together2);
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7), none = _mm256_setzero_si256();
  const __m256i all = _mm256_set1_epi32(-1);
  const __m256i any_partner = fluid_partners_only ? none : all;
  const __m256i range_length = _mm256_set1_epi32(static_cast<int>(length));
  const __m256i self_place = _mm256_set1_epi32(static_cast<int>(self));
  for (std::uint32_t block = 0; block < length; block += 8) {
    __m256 r2 = _mm256_setzero_ps();
    for (int d = 0; d < Dim; ++d) {
      const __m256 dx =
          _mm256_sub_ps(_mm256_set1_ps(shifted[d]), _mm256_loadu_ps(candidate_x[d] + block));
      r2 = _mm256_fmadd_ps(dx, dx, r2);
    }
    const __m256i place = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(block)), lane);
    const __m128i fluid_bytes = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(fluid + block));
    const __m256i partner =
        _mm256_or_si256(_mm256_cmpgt_epi32(_mm256_cvtepu8_epi32(fluid_bytes), none), any_partner);
    const __m256i in_range = _mm256_andnot_si256(_mm256_cmpeq_epi32(place, self_place),
                                                 _mm256_cmpgt_epi32(range_length, place));
    const __m256 counted = _mm256_castsi256_ps(_mm256_and_si256(in_range, partner));
    // (maybe: not outside the support, nor coincident, for certain; surely: inside and apart)
    const __m256 maybe = _mm256_and_ps(_mm256_cmp_ps(r2, outer2, _CMP_LT_OQ),
                                       _mm256_cmp_ps(r2, together2, _CMP_GE_OQ));
    const __m256 surely =
        _mm256_and_ps(_mm256_cmp_ps(r2, inner2, _CMP_LT_OQ), _mm256_cmp_ps(r2, apart2, _CMP_GE_OQ));
    auto mask = static_cast<unsigned>(_mm256_movemask_ps(_mm256_and_ps(maybe, counted)));
    auto undecided = static_cast<unsigned>(
        _mm256_movemask_ps(_mm256_and_ps(_mm256_xor_ps(maybe, surely), counted)));
    while (undecided != 0) { // (rare: pairs at the support's distance, to a few millionths)
      const unsigned bit = undecided & (0u - undecided);
      undecided ^= bit;
      const auto c = block + static_cast<std::uint32_t>(std::countr_zero(bit));
      mask = exact(c) ? mask | bit : mask & ~bit;
    }
    const __m256i index = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(begin)), place);
    const __m256i order =
        _mm256_load_si256(reinterpret_cast<const __m256i*>(kLeftPack.lanes[mask]));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(js + n),
                        _mm256_permutevar8x32_epi32(index, order));
    n += static_cast<std::size_t>(std::popcount(mask));
  }
}
#else
inline constexpr bool kFloatScan = false;
#endif

// Where the passes scan in float: an AVX2 build, in 3-D (a 2-D range holds about 10
// candidates, too few for vectors of 8 to gain; measured level with the double scan).
template <int Dim> inline constexpr bool kScanInFloat = kFloatScan&& Dim == 3;

// The float scan positions written by a loop of their own, for a pass that runs before the
// rates pass (which writes them with its zeroing): returns the positions, or null where the
// scan does not run in float (kScanInFloat), for Neighbours::gather.
template <int Dim, class Real>
const typename ParticleState<Dim, Real>::ScanPositions*
write_scan_positions(ParticleState<Dim, Real>& s, const CellList<Dim>& cells, double support) {
  if constexpr (!kScanInFloat<Dim>) {
    return nullptr;
  } else {
    begin_scan_positions(s, cells);
    double largest_offset = 0.0;
    const std::size_t n = s.size();
#pragma omp parallel for schedule(static) reduction(max : largest_offset)
    for (std::size_t i = 0; i < n; ++i)
      largest_offset = std::max(largest_offset, write_scan_position(s, i));
    finish_scan_positions(s, cells, support, largest_offset);
    return &s.scan;
  }
}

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

  // Fills `out` with the neighbours within the support (only the fluid ones where
  // fluid_partners_only: boundary particles skip their boundary neighbours so), in the
  // order for_each visits them, so a pass can vectorise its physics over interacting pairs
  // only (about a sixth of the candidates in 3-D) rather than mask it over every candidate.
  // Three steps: the distance test vectorised over each range's contiguous candidates, the
  // kept indices listed without a branch, then the separations of the kept pairs. With `scan`
  // (the state's float positions, current: the rates pass writes them) the first test runs in
  // float, and in double only where float cannot decide (scan_bounds).
  void gather(PairList<Dim, Real>& out, bool fluid_partners_only,
              const typename ParticleState<Dim, Real>::ScanPositions* scan = nullptr) const {
    const bool float_scan = kFloatScan && scan != nullptr && scan->bounds.usable();
    double xi[Dim];
    for (int d = 0; d < Dim; ++d)
      xi[d] = s_.x[d][i_];
    std::size_t candidates = 0;
    for (int r = 0; r < count_; ++r)
      candidates += ranges_[r].end - ranges_[r].begin;
    out.reserve(candidates + kListSlack);
    const std::uint32_t any_partner = fluid_partners_only ? 0u : 1u; // (no branch per candidate)
    const std::uint8_t* kind = s_.kind.data();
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
    const bool in_float = float_scan && !periodic_image; // (a periodic image: in double)
    for (int r = 0; r < count_; ++r) {
      const auto& range = ranges_[r];
      const std::uint32_t begin = range.begin;
      const std::size_t length = range.end - range.begin;
      // (i's place in the range; where i is not in it, a value c never takes)
      const std::size_t self = i_ >= begin ? std::size_t{i_ - begin} : length;
      // The distance test and the partner's kind, vectorised over the range (contiguous
      // candidates), in float listing the kept ones as it goes (AVX2)...
      if constexpr (kFloatScan) {
        if (in_float) {
          float shifted[Dim];
          const float* candidate_x[Dim];
          double exact_shifted[Dim];
          const double* exact_x[Dim];
          for (int d = 0; d < Dim; ++d) {
            shifted[d] = static_cast<float>(xi[d] - range.shift[d] - scan->origin[d]);
            candidate_x[d] = scan->x[d].data() + begin;
            exact_shifted[d] = xi[d] - range.shift[d], exact_x[d] = x[d] + begin;
          }
          // (the double test below, for one candidate)
          const auto exact = [&](std::uint32_t c) {
            double r2 = 0.0;
            for (int d = 0; d < Dim; ++d) {
              const double dx = exact_shifted[d] - exact_x[d][c];
              r2 += dx * dx;
            }
            return r2 < support2_ && r2 >= 1e-18;
          };
          scan_range_in_float<Dim>(candidate_x, shifted, scan->fluid.data() + begin,
                                   static_cast<std::uint32_t>(length),
                                   static_cast<std::uint32_t>(std::min(self, length)),
                                   fluid_partners_only, scan->bounds, exact, begin, js, n);
          continue;
        }
      }
      // ...or in double (the partner's kind is tested as the range is listed: inside this
      // loop, widened to 64-bit lanes, it cost more than it saved)...
      double shifted[Dim];
      const double* candidate_x[Dim]; // offset pointers: the compiler sees contiguous loads
      for (int d = 0; d < Dim; ++d)
        shifted[d] = xi[d] - range.shift[d], candidate_x[d] = x[d] + begin;
#pragma omp simd
      for (std::size_t c = 0; c < length; ++c) {
        double r2 = 0.0;
        for (int d = 0; d < Dim; ++d) {
          const double dx = shifted[d] - candidate_x[d][c];
          r2 += dx * dx;
        }
        keep[c] = (r2 < support2_) & (r2 >= 1e-18) & (c != self);
      }
      // ...then the kept ones listed one after another (the range only where a periodic
      // image shifts it)...
      const std::uint8_t* kind_c = kind + begin;
      if (periodic_image)
        for (std::size_t c = 0; c < length; ++c) {
          js[n] = begin + static_cast<std::uint32_t>(c);
          range_of[n] = static_cast<std::uint32_t>(r);
          n += keep[c] & (any_partner | (kind_c[c] == kFluid));
        }
      else if (fluid_partners_only)
        for (std::size_t c = 0; c < length; ++c) {
          js[n] = begin + static_cast<std::uint32_t>(c);
          n += keep[c] & static_cast<std::uint32_t>(kind_c[c] == kFluid);
        }
      else
        n = list_kept(keep, length, begin, js, n);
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
