// Bubble gas: a coating's gas at fire time scales (no SPHysics counterpart; the simulation the
// thesis proposed in its Sections 7.2.2.4 and 7.3.2, with the gas of its Chapter 3).
//
// Resolved gas particles carry an acoustic limit h / c, about 1e-7 s for air at h = 30 um, which
// minutes of fire cannot afford. Here the gas is not resolved: each void in the melt is a bubble
// of uniform pressure p_b = m_b R T_b / (M V_b) (the ideal gas of 3.4-3.5, per bubble), and acts
// on the melt around it as particles of pressure p_b would if they filled it.
//
// The census, at the start of every step (docs/coating-expansion.md):
//   1. the melt's colour C(x) = sum_j V_j W(x - x_j) (every particle, walls included) on a grid
//      of node spacing bubble_gas.grid dx, over the domain's width and from the substrate face
//      to 2h above the highest fluid particle;
//   2. the void nodes, C < 1/2 (the 1/2 level of a flat surface lies at the edge of its
//      particles, dx/2 beyond the last centres), labelled into connected components through
//      their faces (periodic axes wrap). Components reaching the grid's top row are the
//      atmosphere; those smaller than bubble_gas.min_volume dx^D are taken as melt;
//   2b. with bubble_gas.film_rupture w > 0, a melt film thinner than w dx has ruptured: the voids
//      on either side are one component (a bubble under such a film to the atmosphere bursts);
//   3. each component is matched to the previous census's bubbles through the nodes they share:
//      one bubble, the same bubble; several, a coalescence (masses summed); a bubble whose nodes
//      are now the atmosphere's has burst (its gas vented); a component matching none is a void
//      opened in the melt (it starts at the ambient pressure: that mass is booked as nucleated);
//      a bubble matching nothing has collapsed (its gas booked as collapsed);
//   4. the melt's gas: each melt particle's conversion alpha_i is the largest TGA(T_i) its
//      history has reached (irreversible, as Chapter 3's model); what it converts in the step,
//      gas_retained m_i (alpha_new - alpha_old), goes to the void nearest it (breadth-first on
//      the grid), the atmosphere included (vented). The particle keeps its SPH mass and volume
//      (Chapter 3's melt keeps its volume too; shrinkage is left out): the ledger moves the
//      converted mass from the condensed account to the gas, and
//          initial gas + nucleated + converted = in bubbles + vented + collapsed
//      holds to round-off;
//   5. volume = nodes x node volume, temperature = the kernel-weighted mean over the melt it
//      touches, p_b from both; the coating's thickness is the mean over the grid's columns of the
//      height of the highest node that is not atmosphere, E = thickness / its value at t = 0.
// The traction, in every rates pass: a melt particle i with void nodes n of bubble b within 2h
// gains a_i -= sum_b (p_i + P_b) G_ib / rho_i, G_ib = sum_{n in b} dV_n grad_i W(x_i - x_n), the
// multiphase momentum term (5.39) of ghost particles at the melt's density and gauge pressure
// P_b = p_b - p_ambient - (D - 1) sigma / R_b: a melt at pressure P_b beside a bubble is then in
// equilibrium with it. The atmosphere's nodes are ghosts at zero gauge. Every ghost pressure is
// offset by the melt's EoS background pressure X (phases[0].background_pressure): a melt that
// expands around pressurised bubbles is in tension (the Amon & Denson shell's mean stress is
// -2 eta R R' / S^2 below ambient, MPa at 1e8 Pa s), and X keeps p_i + p_j positive there, out
// of the tensile instability, while the ghosts keep its free surfaces in equilibrium.
#pragma once

#include "materials/xy_table.hpp"
#include "sph/io/byte_record.hpp"
#include "sph/io/params.hpp"
#include "sph/physics/particle_state.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

namespace intusph {

inline constexpr double kGasConstantJPerMolK = 8.314462618;

struct BubbleRecord {
  std::int64_t id = 0;
  double gas_mass = 0;    // kg (kg/m in 2-D)
  double volume = 0;      // m^3 (m^2 in 2-D: per unit depth)
  double radius = 0;      // volume-equivalent radius
  double temperature = 0; // C
  double pressure = 0;    // Pa, absolute
  double gauge = 0;       // Pa, what acts on the melt: p - p_ambient - (D - 1) sigma / R
  std::array<double, 3> centroid{0, 0, 0}; // solver axes
  double previous_volume = -1;             // at the previous census (-1: none)
};
static_assert(sizeof(BubbleRecord) == 11 * 8, "no padding: checkpointed as its bytes");

struct BubbleEvent {
  double time = 0;
  std::string kind; // nucleated, burst, coalescence, split, opened, collapsed
  std::int64_t bubble = 0;
  std::vector<std::int64_t> from;
  double gas_mass = 0;
};

// The gas's accounts (kg, kg/m in 2-D). converted counts what the melt has released since t = 0.
struct GasLedger {
  double initial = 0, nucleated = 0, converted = 0, vented = 0, collapsed = 0, in_bubbles = 0;
  double error() const { // relative imbalance
    const double in = initial + nucleated + converted, out = in_bubbles + vented + collapsed;
    return in > 0 ? (out - in) / in : 0.0;
  }
};

template <int Dim, class Real> class BubbleGas {
public:
  using State = ParticleState<Dim, Real>;

  // periodic, lower, upper: the solver axes' box (as PeriodicBox holds them).
  BubbleGas(const Params& prm, const materials::XyTable* conversion,
            const std::array<bool, Dim>& periodic, const std::array<double, Dim>& lower,
            const std::array<double, Dim>& upper)
      : opt_(prm.bubble_gas), conversion_(conversion), dx_(prm.spacing), h_(prm.h),
        background_(prm.phases.front().background_pressure),
        bcc_(prm.lattice == LatticeType::BodyCentredCubic), periodic_(periodic),
        top_limit_(upper[Dim - 1]) {
    const double target = opt_.grid * dx_;
    for (int d = 0; d < Dim; ++d) {
      origin_[d] = lower[d];
      if (d < Dim - 1) {
        const double length = upper[d] - lower[d];
        n_[d] = std::max<long>(1, std::lround(length / target));
        step_[d] = length / double(n_[d]);
      } else {
        step_[d] = target;
      }
    }
    node_volume_ = 1.0;
    for (int d = 0; d < Dim; ++d)
      node_volume_ *= step_[d];
    lateral_ = 1;
    for (int d = 0; d < Dim - 1; ++d)
      lateral_ *= n_[d];
  }

  bool generates_gas() const { return conversion_ != nullptr; }

  // t = 0: the conversions start at TGA(T0) (nothing released yet), then the first census
  // books every void as a nucleus at bubble_gas.initial_pressure (or ambient plus Laplace).
  template <class Kernel> void start(State& s, const Kernel& kernel, double t) {
    if (generates_gas())
      for (std::size_t i = 0; i < s.size(); ++i)
        s.conversion[i] = s.kind[i] == kFluid
                              ? static_cast<Real>(conversion_->at(temperature_of(s, i)))
                              : Real(0);
    if (opt_.partial_ghosts) ghost_scale_ = flat_surface_ghost_scale(kernel);
    census(s, kernel, t);
  }

  // The partial ghosts' density 1 - C fills the missing support as the double-smoothed
  // colour does, which pushes less than the particles' own complement: at a flat surface of
  // the run's lattice they are scaled by kappa = -g / G, g = sum_j V_j grad W the particles'
  // share at the surface row, G the ghosts' (the lattice renormalisation of the census, as
  // conduction's is of its Laplacian). Measured: kappa = 1.224 (Wendland, h = 1.3 dx, grid dx/2).
  double ghost_scale() const { return ghost_scale_; }
  double background() const { return background_; }
  // The melt's background pressure X as it follows the bubbles (bubble_gas.background_factor
  // f > 0): X = max(X, f max_b P_b), never lowered, so that the melt's tension round the
  // bubbles (below their gauge pressure) stays within it. Returns the change (Pa), which the
  // caller applies to the EoS and to every pressure of the melt's phase.
  double follow_bubbles() {
    if (!(opt_.background_factor > 0)) return 0.0;
    double largest = 0;
    for (const auto& b : bubbles_)
      largest = std::max(largest, b.gauge);
    const double X = std::max(background_, opt_.background_factor * largest);
    const double change = X - background_;
    background_ = X;
    return change;
  }
  template <class Kernel> double flat_surface_ghost_scale(const Kernel& kernel) const {
    using R = std::decay_t<decltype(kernel.h)>;
    const double dx = dx_, reach = 2.0 * h_;
    const long L = static_cast<long>(std::ceil(2.0 * reach / dx)) + 2;
    const double V = bcc_ ? 0.5 * std::pow(dx, Dim) : std::pow(dx, Dim);
    // The half-space z < 0: sites (i + 1/2) dx (and the BCC centres i dx); the surface row's
    // particle at lateral 1/2 dx, z = -dx/2.
    std::vector<std::array<double, Dim>> sites;
    std::array<long, Dim> lo{}, hi{};
    lo.fill(-L), hi.fill(L);
    for (int sub = 0; sub < (bcc_ ? 2 : 1); ++sub) {
      const double shift = sub == 0 ? 0.5 : 0.0;
      for_each_index(lo, hi, [&](const std::array<long, Dim>& c) {
        std::array<double, Dim> x{};
        for (int d = 0; d < Dim; ++d)
          x[d] = (double(c[d]) + shift) * dx;
        if (x[Dim - 1] < 0) sites.push_back(x);
      });
    }
    std::array<double, Dim> xi{};
    for (int d = 0; d < Dim - 1; ++d)
      xi[d] = 0.5 * dx;
    xi[Dim - 1] = -0.5 * dx;
    const auto colour_at = [&](const std::array<double, Dim>& x) {
      double c = 0;
      for (const auto& xj : sites) {
        double r2 = 0;
        for (int d = 0; d < Dim; ++d)
          r2 += (x[d] - xj[d]) * (x[d] - xj[d]);
        if (r2 < reach * reach) c += V * double(kernel.w(static_cast<R>(std::sqrt(r2))));
      }
      return c;
    };
    double g = 0; // the particles' share, along z
    for (const auto& xj : sites) {
      double r2 = 0;
      for (int d = 0; d < Dim; ++d)
        r2 += (xi[d] - xj[d]) * (xi[d] - xj[d]);
      if (r2 > 0 && r2 < reach * reach)
        g += V * double(kernel.grad_factor(static_cast<R>(std::sqrt(r2)))) *
             (xi[Dim - 1] - xj[Dim - 1]);
    }
    // The ghosts: nodes (n + 1/2) step about the particle, void or within the band below it.
    const double delta = step_[0];
    const long N = static_cast<long>(std::ceil((reach + dx) / delta)) + 1;
    const long band = static_cast<long>(std::ceil(1.5 * h_ / delta));
    double G = 0, node_volume = std::pow(delta, Dim);
    lo.fill(-N), hi.fill(N);
    for_each_index(lo, hi, [&](const std::array<long, Dim>& c) {
      std::array<double, Dim> x{};
      for (int d = 0; d < Dim; ++d)
        x[d] = (double(c[d]) + 0.5) * delta; // the census's alignment: a face at z = 0
      double r2 = 0;
      for (int d = 0; d < Dim; ++d)
        r2 += (xi[d] - x[d]) * (xi[d] - x[d]);
      // melt nodes farther below the surface than the band carry no ghost
      const bool in_band = x[Dim - 1] > -(double(band) + 0.5) * delta;
      if (r2 > 0 && r2 < reach * reach && in_band) {
        const double f = std::clamp(1.0 - colour_at(x), 0.0, 1.0);
        G += f * node_volume * double(kernel.grad_factor(static_cast<R>(std::sqrt(r2)))) *
             (xi[Dim - 1] - x[Dim - 1]);
      }
    });
    const double kappa = G != 0 ? -g / G : 1.0;
    return std::isfinite(kappa) && kappa > 0.25 && kappa < 4.0 ? kappa : 1.0;
  }

  // The census of the header's steps 1-5, on the state at time t.
  template <class Kernel> void census(State& s, const Kernel& kernel, double t) {
    now_ = t;
    build_colour(s, kernel);
    label_voids();
    match_bubbles(t);
    nearest_voids();
    if (generates_gas()) release_gas(s);
    measure_bubbles(s, kernel);
    measure_thickness();
    if (thickness0_ < 0) thickness0_ = thickness_;
    expansion_max_ = std::max(expansion_max_, expansion_ratio());
    for (auto& b : bubbles_)
      if (b.previous_volume > 0 && t > census_time_) {
        const double rate = std::fabs(b.volume - b.previous_volume) / (t - census_time_);
        if (rate > 0) dt_limit_ = std::min(dt_limit_, opt_.volume_step * b.volume / rate);
      }
    census_time_ = t;
    ledger_.in_bubbles = 0;
    for (const auto& b : bubbles_)
      ledger_.in_bubbles += b.gas_mass;
    ++censuses_;
  }

  // The bubbles' pressure on the melt (header), added to s.acc of fluid particles.
  // (Correcting the void nodes' gradients so that, with the particles' own, they sum to zero
  // was tried: it feeds each interface particle's own disorder back as a force, and the cell
  // test blew up within 0.06 s. The plain quadrature is stable.)
  template <class Kernel> void add_traction(State& s, const Kernel& kernel) const {
    const long reach = support_nodes();
    const long n = static_cast<long>(s.size());
#pragma omp parallel for schedule(static)
    for (long ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      if (s.kind[i] != kFluid || !near_void(s, i, reach)) continue;
      Touch touch{};
      gather_touch(s, i, kernel, touch, true, true, opt_.partial_ghosts);
      const double p_i = s.p[i], rho_i = s.rho[i];
      for (int k = 0; k < touch.count; ++k) {
        const std::int32_t l = touch.label[k];
        const double P =
            background_ + (l >= 1 ? bubbles_[static_cast<std::size_t>(l - 1)].gauge : 0.0);
        for (int d = 0; d < Dim; ++d)
          s.acc[d][i] -= static_cast<Real>((p_i + P) * touch.gradient[k][d] / rho_i);
      }
    }
  }

  // The next step's limit from the bubbles' volume rates (bubble_gas.volume_step); resets.
  double take_dt_limit() {
    const double limit = dt_limit_;
    dt_limit_ = 1e300;
    return limit;
  }

  const std::vector<BubbleRecord>& bubbles() const {
    return bubbles_;
  }
  const GasLedger& ledger() const {
    return ledger_;
  }
  // Events since the last call (for bubble_events.csv).
  std::vector<BubbleEvent> take_events() {
    std::vector<BubbleEvent> out;
    out.swap(events_);
    return out;
  }
  double thickness() const {
    return thickness_;
  }
  double expansion_ratio() const {
    return thickness0_ > 0 ? thickness_ / thickness0_ : 1.0;
  }
  long coalescences() const {
    return coalescences_;
  }
  long bursts() const {
    return bursts_;
  }
  const std::vector<std::int32_t>& node_labels() const {
    return label_;
  }
  // The largest E any census has seen (1 at t = 0).
  double expansion_ratio_max() const {
    return expansion_max_;
  }

  // For the checkpoint: what the last census left for the steps after it (the grid's colour,
  // labels and nearest voids, which the traction reads until the next census; each node's
  // bubble, which the next census matches against; the bubbles, the ledger, the counters and
  // the background pressure), as raw bytes, so that a restart continues bit for bit.
  std::string serialised() const {
    ByteRecordWriter out;
    out.put(static_cast<std::int64_t>(n_[Dim - 1]));
    out.put(static_cast<std::uint64_t>(lateral_));
    out.put_vector(colour_), out.put_vector(label_), out.put_vector(nearest_),
        out.put_vector(distance_), out.put_vector(owner_), out.put_vector(bubbles_);
    out.put(ledger_), out.put(next_id_), out.put(static_cast<std::int64_t>(censuses_)),
        out.put(static_cast<std::int64_t>(coalescences_)),
        out.put(static_cast<std::int64_t>(bursts_));
    out.put(census_time_), out.put(now_), out.put(thickness_), out.put(thickness0_),
        out.put(expansion_max_), out.put(dt_limit_), out.put(background_), out.put(ghost_scale_);
    out.put(static_cast<std::uint8_t>(first_census_));
    return out.text();
  }

  // Restores what serialised() wrote. Returns what is wrong with it, to follow "checkpoint "
  // in a message ("" when it was taken): a record of another grid width, or fields that do
  // not fit together (the state is then unchanged).
  std::string restore(const std::string& bytes) {
    ByteRecordReader in(bytes);
    std::int64_t height = 0, censuses = 0, coalescences = 0, bursts = 0;
    std::uint64_t lateral = 0;
    std::uint8_t first = 0;
    std::vector<double> colour;
    std::vector<std::int32_t> label, nearest, distance;
    std::vector<std::int64_t> owner;
    std::vector<BubbleRecord> bubbles;
    GasLedger ledger;
    std::int64_t next_id = 0;
    double census_time = 0, now = 0, thickness = 0, thickness0 = 0, expansion_max = 0, dt_limit = 0,
           background = 0, ghost_scale = 0;
    const bool read = in.get(height) && in.get(lateral) && in.get_vector(colour) &&
                      in.get_vector(label) && in.get_vector(nearest) && in.get_vector(distance) &&
                      in.get_vector(owner) && in.get_vector(bubbles) && in.get(ledger) &&
                      in.get(next_id) && in.get(censuses) && in.get(coalescences) &&
                      in.get(bursts) && in.get(census_time) && in.get(now) && in.get(thickness) &&
                      in.get(thickness0) && in.get(expansion_max) && in.get(dt_limit) &&
                      in.get(background) && in.get(ghost_scale) && in.get(first) && in.used_up();
    if (!read) return "has a truncated bubble-gas record (or one of another intusph version)";
    if (lateral != lateral_)
      return "has a bubble-gas grid of " + std::to_string(lateral) +
             " columns; this run's bubble_gas.grid gives " + std::to_string(lateral_) +
             " (the case was changed after the checkpoint)";
    const std::size_t nodes = colour.size();
    const auto bubble_count = static_cast<std::int32_t>(bubbles.size());
    bool fits = height >= 1 && nodes == lateral_ * static_cast<std::size_t>(height) &&
                label.size() == nodes && nearest.size() == nodes && distance.size() == nodes &&
                owner.size() == nodes && censuses >= 1 && next_id >= 1 && coalescences >= 0 &&
                bursts >= 0 && std::isfinite(background) && std::isfinite(ghost_scale) &&
                ghost_scale > 0 && thickness0 > 0;
    for (std::size_t k = 0; fits && k < nodes; ++k)
      fits = label[k] >= -1 && label[k] <= bubble_count && nearest[k] >= -1 &&
             nearest[k] <= bubble_count && distance[k] >= -1 && owner[k] >= -1 &&
             owner[k] < next_id && std::isfinite(colour[k]);
    for (std::size_t b = 0; fits && b < bubbles.size(); ++b)
      fits = bubbles[b].id >= 1 && bubbles[b].id < next_id && bubbles[b].volume > 0 &&
             std::isfinite(bubbles[b].gas_mass);
    if (!fits) return "is corrupt (its bubble gas: grid fields or bubbles out of range)";
    n_[Dim - 1] = static_cast<long>(height);
    colour_ = std::move(colour), label_ = std::move(label), nearest_ = std::move(nearest);
    distance_ = std::move(distance), owner_ = std::move(owner), bubbles_ = std::move(bubbles);
    ledger_ = ledger, next_id_ = next_id, censuses_ = static_cast<long>(censuses);
    coalescences_ = static_cast<long>(coalescences), bursts_ = static_cast<long>(bursts);
    census_time_ = census_time, now_ = now, thickness_ = thickness, thickness0_ = thickness0;
    expansion_max_ = expansion_max, dt_limit_ = dt_limit, background_ = background;
    ghost_scale_ = ghost_scale, first_census_ = first != 0;
    events_.clear();
    return "";
  }

private:
  static constexpr int kMaxTouch = 8;
  static constexpr long kSlabLayers = 4; // build_colour's slabs of node layers (a thread's task)
  struct Touch {
    int count = 0;
    std::int32_t label[kMaxTouch];
    double weight[kMaxTouch];
    double gradient[kMaxTouch][Dim];
    void add(std::int32_t l, double w, const double* g) {
      int k = 0;
      while (k < count && label[k] != l)
        ++k;
      if (k == count) {
        if (count == kMaxTouch) return;
        label[k] = l, weight[k] = 0;
        for (int d = 0; d < Dim; ++d)
          gradient[k][d] = 0;
        ++count;
      }
      weight[k] += w;
      for (int d = 0; d < Dim; ++d)
        gradient[k][d] += g[d];
    }
  };

  double temperature_of(const State& s, std::size_t i) const {
    return s.temperature.empty() ? 20.0 : double(s.temperature[i]);
  }

  long support_nodes() const {
    return static_cast<long>(std::ceil(2.0 * h_ / step_[0])) + 1;
  }

  // Node index: the up axis (the last) slowest, so that a taller grid keeps every index.
  std::size_t index_of(const std::array<long, Dim>& c) const {
    std::size_t lateral = 0;
    for (int d = 0; d < Dim - 1; ++d)
      lateral = lateral * static_cast<std::size_t>(n_[d]) + static_cast<std::size_t>(c[d]);
    return static_cast<std::size_t>(c[Dim - 1]) * lateral_ + lateral;
  }
  std::array<long, Dim> coords_of(std::size_t index) const {
    std::array<long, Dim> c{};
    c[Dim - 1] = static_cast<long>(index / lateral_);
    std::size_t lateral = index % lateral_;
    for (int d = Dim - 2; d >= 0; --d) {
      c[d] = static_cast<long>(lateral % static_cast<std::size_t>(n_[d]));
      lateral /= static_cast<std::size_t>(n_[d]);
    }
    return c;
  }
  double node_centre(int d, long c) const {
    return origin_[d] + (double(c) + 0.5) * step_[d];
  }

  // Calls f(node index, r_vector from node to particle) for the nodes within 2h of x, of the
  // up-axis layers first_layer..last_layer only (default: all).
  template <class F>
  void for_nodes_near(const double* x, F&& f, long first_layer = 0,
                      long last_layer = std::numeric_limits<long>::max()) const {
    std::array<long, Dim> lo{}, hi{};
    for (int d = 0; d < Dim; ++d) {
      lo[d] = static_cast<long>(std::ceil((x[d] - 2.0 * h_ - origin_[d]) / step_[d] - 0.5));
      hi[d] = static_cast<long>(std::floor((x[d] + 2.0 * h_ - origin_[d]) / step_[d] - 0.5));
      if (!periodic_[d] || d == Dim - 1)
        lo[d] = std::max(lo[d], 0L), hi[d] = std::min(hi[d], n_[d] - 1);
      if (d == Dim - 1) lo[d] = std::max(lo[d], first_layer), hi[d] = std::min(hi[d], last_layer);
      if (hi[d] < lo[d]) return;
    }
    for_each_index(lo, hi, [&](const std::array<long, Dim>& c) {
      std::array<long, Dim> wrapped = c;
      double r[Dim];
      for (int d = 0; d < Dim; ++d) {
        r[d] = x[d] - node_centre(d, c[d]);
        if (periodic_[d] && d < Dim - 1) wrapped[d] = ((c[d] % n_[d]) + n_[d]) % n_[d];
      }
      f(index_of(wrapped), r);
    });
  }

  // f(c) for every integer point c of the box lo..hi (inclusive), the first axis fastest.
  template <class F>
  static void for_each_index(const std::array<long, Dim>& lo, const std::array<long, Dim>& hi,
                             F&& f) {
    std::array<long, Dim> c = lo;
    while (true) {
      f(c);
      int d = 0;
      while (d < Dim && ++c[d] > hi[d])
        c[d] = lo[d], ++d;
      if (d == Dim) return;
    }
  }

  template <class Kernel> void build_colour(const State& s, const Kernel& kernel) {
    // (A particle thrown far up by a breakdown must not size the grid: the domain's top
    // bounds it, and the breakdown check stops the run at the next step.)
    double top = origin_[Dim - 1];
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.kind[i] == kFluid && std::isfinite(s.x[Dim - 1][i]))
        top = std::max(top, std::min(s.x[Dim - 1][i], top_limit_));
    n_[Dim - 1] =
        static_cast<long>(std::ceil((top + 2.0 * h_ - origin_[Dim - 1]) / step_[Dim - 1])) + 2;
    colour_.assign(lateral_ * static_cast<std::size_t>(n_[Dim - 1]), 0.0);
    // Threads take slabs of kSlabLayers layers of nodes, and each adds every particle's share
    // to its slab's nodes, in particle order: a node's sum is the serial one, bit for bit, for
    // any thread count, with no two threads writing one node. (Each slab scans every particle;
    // for_nodes_near returns at once for one whose support misses the slab.)
    const long slabs = (n_[Dim - 1] + kSlabLayers - 1) / kSlabLayers;
    const long n = static_cast<long>(s.size());
#pragma omp parallel for schedule(dynamic, 1)
    for (long slab = 0; slab < slabs; ++slab) {
      const long first = slab * kSlabLayers, last = first + kSlabLayers - 1;
      for (long jj = 0; jj < n; ++jj) {
        const auto j = static_cast<std::size_t>(jj);
        if (s.kind[j] == kInactive) continue;
        double x[Dim];
        for (int d = 0; d < Dim; ++d)
          x[d] = s.x[d][j];
        const double V = double(s.mass[j]) / double(s.rho[j]);
        for_nodes_near(
            x,
            [&](std::size_t node, const double* r) {
              double r2 = 0;
              for (int d = 0; d < Dim; ++d)
                r2 += r[d] * r[d];
              using R = std::decay_t<decltype(kernel.h)>;
              if (r2 < 4.0 * h_ * h_)
                colour_[node] += V * double(kernel.w(static_cast<R>(std::sqrt(r2))));
            },
            first, last);
      }
    }
  }

  // Face neighbours of a node (periodic lateral axes wrap); returns how many.
  int neighbours_of(std::size_t node, std::array<std::size_t, 2 * Dim>& out,
                    std::array<int, 2 * Dim>* wrap_axis = nullptr,
                    std::array<int, 2 * Dim>* wrap_sign = nullptr) const {
    const auto c = coords_of(node);
    int count = 0;
    for (int d = 0; d < Dim; ++d)
      for (int sign = -1; sign <= 1; sign += 2) {
        auto e = c;
        e[d] += sign;
        int wrapped = 0;
        if (e[d] < 0 || e[d] >= n_[d]) {
          if (!periodic_[d] || d == Dim - 1) continue;
          wrapped = e[d] < 0 ? -1 : 1;
          e[d] = (e[d] + n_[d]) % n_[d];
        }
        if (wrap_axis) (*wrap_axis)[static_cast<std::size_t>(count)] = wrapped ? d : -1;
        if (wrap_sign) (*wrap_sign)[static_cast<std::size_t>(count)] = wrapped;
        out[static_cast<std::size_t>(count++)] = index_of(e);
      }
    return count;
  }

  // Step 2: -1 melt, 0 atmosphere, k >= 1 component k (with its node count and centroid).
  void label_voids() {
    const std::size_t nodes = colour_.size();
    label_.assign(nodes, -1);
    component_nodes_.clear();
    component_centroid_.clear();
    std::vector<std::int32_t> raw(nodes, -2); // -2: not yet visited void
    for (std::size_t k = 0; k < nodes; ++k)
      if (colour_[k] >= 0.5) raw[k] = -1;
    std::vector<std::array<double, Dim>> unwrapped(nodes);
    std::vector<std::size_t> queue;
    std::int32_t components = 0;
    std::vector<bool> reaches_top;
    std::vector<std::vector<std::size_t>> members;
    for (std::size_t seed = 0; seed < nodes; ++seed) {
      if (raw[seed] != -2) continue;
      const std::int32_t id = components++;
      members.emplace_back();
      reaches_top.push_back(false);
      queue.assign(1, seed);
      raw[seed] = id;
      const auto c0 = coords_of(seed);
      for (int d = 0; d < Dim; ++d)
        unwrapped[seed][d] = node_centre(d, c0[d]);
      for (std::size_t head = 0; head < queue.size(); ++head) {
        const std::size_t node = queue[head];
        members.back().push_back(node);
        if (coords_of(node)[Dim - 1] == n_[Dim - 1] - 1) reaches_top.back() = true;
        std::array<std::size_t, 2 * Dim> next{};
        std::array<int, 2 * Dim> axis{}, sign{};
        const int count = neighbours_of(node, next, &axis, &sign);
        const auto c = coords_of(node);
        for (int k = 0; k < count; ++k) {
          const std::size_t e = next[static_cast<std::size_t>(k)];
          if (raw[e] != -2) continue;
          raw[e] = id;
          const auto ce = coords_of(e);
          for (int d = 0; d < Dim; ++d)
            unwrapped[e][d] = unwrapped[node][d] + (double(ce[d]) - double(c[d])) * step_[d];
          const int a = axis[static_cast<std::size_t>(k)];
          if (a >= 0) // across a periodic seam: one step, not the box's width
            unwrapped[e][a] = unwrapped[node][a] + sign[static_cast<std::size_t>(k)] * step_[a];
          queue.push_back(e);
        }
      }
    }
    // Each raw component's centroid in its own unwrapped frame.
    std::vector<std::array<double, Dim>> own_centroid(static_cast<std::size_t>(components));
    for (std::int32_t id = 0; id < components; ++id) {
      auto& c = own_centroid[static_cast<std::size_t>(id)];
      c.fill(0.0);
      const auto& m = members[static_cast<std::size_t>(id)];
      for (std::size_t node : m)
        for (int d = 0; d < Dim; ++d)
          c[d] += unwrapped[node][d] / double(m.size());
    }
    // Step 2b: ruptured films. Voids on either side of a film thinner than
    // bubble_gas.film_rupture dx are one component (root: the smallest raw id).
    std::vector<std::int32_t> root(static_cast<std::size_t>(components));
    for (std::int32_t id = 0; id < components; ++id)
      root[static_cast<std::size_t>(id)] = id;
    if (opt_.film_rupture > 0) {
      join_across_thin_films(raw, root);
      keep_ruptured(raw, root, members, reaches_top);
    }
    const double min_nodes = opt_.min_volume * std::pow(dx_, Dim) / node_volume_;
    std::int32_t next_label = 1;
    for (std::int32_t id = 0; id < components; ++id) {
      if (root[static_cast<std::size_t>(id)] != id) continue;
      std::size_t count = 0;
      bool top = false;
      std::array<double, Dim> sum{};
      const auto& reference = own_centroid[static_cast<std::size_t>(id)];
      for (std::int32_t part = id; part < components; ++part) {
        if (root[static_cast<std::size_t>(part)] != id) continue;
        const auto& m = members[static_cast<std::size_t>(part)];
        count += m.size();
        top = top || reaches_top[static_cast<std::size_t>(part)];
        for (int d = 0; d < Dim; ++d) {
          // A part's frame may be a period away from the root's: the nearest image.
          double c = own_centroid[static_cast<std::size_t>(part)][d];
          if (periodic_[d] && d < Dim - 1) {
            const double length = step_[d] * double(n_[d]);
            c -= length * std::round((c - reference[d]) / length);
          }
          sum[d] += c * double(m.size());
        }
      }
      std::int32_t l = -1;
      if (top) {
        l = 0;
      } else if (double(count) >= min_nodes) {
        l = next_label++;
        std::array<double, 3> centroid{0, 0, 0};
        for (int d = 0; d < Dim; ++d) {
          double& c = centroid[static_cast<std::size_t>(d)];
          c = sum[d] / double(count);
          if (periodic_[d] && d < Dim - 1) {
            const double length = step_[d] * double(n_[d]);
            c = origin_[d] + std::fmod(std::fmod(c - origin_[d], length) + length, length);
          }
        }
        component_nodes_.push_back(count);
        component_centroid_.push_back(centroid);
      }
      for (std::int32_t part = id; part < components; ++part)
        if (root[static_cast<std::size_t>(part)] == id)
          for (std::size_t node : members[static_cast<std::size_t>(part)])
            label_[node] = l;
    }
  }

  // The displacement (m) from a node to its k-th face neighbour, as neighbours_of lists them.
  std::array<double, Dim> step_to(std::size_t node, std::size_t next, int axis, int sign) const {
    const auto c = coords_of(node), e = coords_of(next);
    std::array<double, Dim> v{};
    for (int d = 0; d < Dim; ++d)
      v[d] = (double(e[d]) - double(c[d])) * step_[d];
    if (axis >= 0) v[axis] = sign * step_[axis]; // across a periodic seam: one step
    return v;
  }

  // Union-find over components: a set's root is its smallest id, so joins in a fixed order give
  // the same sets and roots on any run.
  static std::int32_t root_of(const std::vector<std::int32_t>& root, std::int32_t a) {
    while (root[static_cast<std::size_t>(a)] != a)
      a = root[static_cast<std::size_t>(a)];
    return a;
  }
  static void join(std::vector<std::int32_t>& root, std::int32_t a, std::int32_t b) {
    a = root_of(root, a), b = root_of(root, b);
    if (a != b) root[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }
  static void flatten(std::vector<std::int32_t>& root) {
    for (std::size_t id = 0; id < root.size(); ++id)
      root[id] = root_of(root, static_cast<std::int32_t>(id));
  }

  // Step 2b, continued. A ruptured film does not heal: without it, a film near the threshold
  // ruptures and closes census after census, and each time its bubbles' gas is pooled and
  // shared out again (in a viscous melt a torn film barely retracts, so its remnant stays near
  // the threshold). Voids that share a bubble of the previous census stay one bubble, so with
  // film rupture on a bubble never splits; a void most of whose nodes were the atmosphere's
  // stays open to it.
  void keep_ruptured(const std::vector<std::int32_t>& raw, std::vector<std::int32_t>& root,
                     const std::vector<std::vector<std::size_t>>& members,
                     std::vector<bool>& reaches_top) const {
    std::map<std::int64_t, std::int32_t> first_part; // previous bubble -> a void it overlaps
    for (std::size_t k = 0; k < raw.size() && k < owner_.size(); ++k) {
      if (raw[k] < 0 || owner_[k] <= 0) continue;
      const auto [it, inserted] = first_part.emplace(owner_[k], raw[k]);
      if (inserted) continue;
      join(root, it->second, raw[k]);
    }
    flatten(root);
    for (std::size_t id = 0; id < members.size(); ++id) {
      std::size_t was_atmosphere = 0;
      for (std::size_t node : members[id])
        was_atmosphere += node < owner_.size() && owner_[node] == 0;
      if (2 * was_atmosphere > members[id].size()) reaches_top[id] = true;
    }
  }

  // Step 2b. A film's thickness, measured across it: the distance between the nearest void
  // nodes on its two sides, less one node step (each interface, the colour's 1/2 level, lies
  // about half a step from its last void node). Found by a breadth-first sweep from every void
  // node that carries the displacement to its source node, so the distance is Euclidean, not
  // counted in steps; where two sweeps of different components meet, the film between them is
  // measured. Thinner than bubble_gas.film_rupture dx: the two components are joined. The
  // sweep visits nodes in index order and joins roots to the smaller id: deterministic.
  void join_across_thin_films(const std::vector<std::int32_t>& raw,
                              std::vector<std::int32_t>& root) const {
    const double film = opt_.film_rupture * dx_;
    double smallest_step = step_[0];
    for (int d = 1; d < Dim; ++d)
      smallest_step = std::min(smallest_step, step_[d]);
    // Far enough in face steps to reach half of any film that can rupture, in any direction.
    const long depth =
        static_cast<long>(std::ceil(std::sqrt(double(Dim)) * (0.5 * film / smallest_step + 1.0))) +
        1;
    const std::size_t nodes = raw.size();
    std::vector<std::int32_t> source(nodes, -1);
    std::vector<long> distance(nodes, -1);
    std::vector<std::array<double, Dim>> from(nodes); // displacement from the source void node
    std::vector<std::size_t> queue;
    for (std::size_t k = 0; k < nodes; ++k)
      if (raw[k] >= 0) {
        source[k] = raw[k], distance[k] = 0, from[k].fill(0.0);
        queue.push_back(k);
      }
    std::array<std::size_t, 2 * Dim> next{};
    std::array<int, 2 * Dim> axis{}, sign{};
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const std::size_t node = queue[head];
      if (distance[node] >= depth) continue;
      const int count = neighbours_of(node, next, &axis, &sign);
      for (int k = 0; k < count; ++k) {
        const std::size_t e = next[static_cast<std::size_t>(k)];
        if (distance[e] >= 0) continue;
        const auto v =
            step_to(node, e, axis[static_cast<std::size_t>(k)], sign[static_cast<std::size_t>(k)]);
        distance[e] = distance[node] + 1;
        source[e] = source[node];
        for (int d = 0; d < Dim; ++d)
          from[e][d] = from[node][d] + v[d];
        queue.push_back(e);
      }
    }
    const double mean_step = std::pow(node_volume_, 1.0 / Dim);
    for (std::size_t node = 0; node < nodes; ++node) {
      if (source[node] < 0) continue;
      const int count = neighbours_of(node, next, &axis, &sign);
      for (int k = 0; k < count; ++k) {
        const std::size_t e = next[static_cast<std::size_t>(k)];
        if (source[e] < 0 || source[e] == source[node]) continue;
        const auto v =
            step_to(node, e, axis[static_cast<std::size_t>(k)], sign[static_cast<std::size_t>(k)]);
        double across = 0; // from node's source void node to e's
        for (int d = 0; d < Dim; ++d) {
          const double c = from[node][d] + v[d] - from[e][d];
          across += c * c;
        }
        if (std::sqrt(across) - mean_step >= film) continue;
        join(root, source[node], source[e]);
      }
    }
    flatten(root);
  }

  // Step 3: the components against the previous census's bubbles (owner_: bubble ids by node).
  void match_bubbles(double t) {
    const std::size_t components = component_nodes_.size();
    std::vector<BubbleRecord> next(components);
    std::map<std::int64_t, const BubbleRecord*> old;
    for (const auto& b : bubbles_)
      old[b.id] = &b;
    // overlap[(component, bubble)] and the bubbles that now share nodes with the atmosphere
    std::map<std::pair<std::int32_t, std::int64_t>, long> overlap;
    std::map<std::int64_t, long> total, to_atmosphere;
    for (std::size_t k = 0; k < owner_.size() && k < label_.size(); ++k) {
      const std::int64_t b = owner_[k];
      if (b <= 0) continue;
      if (label_[k] == 0) to_atmosphere[b]++;
      if (label_[k] >= 1) overlap[{label_[k], b}]++, total[b]++;
    }
    std::map<std::int64_t, bool> burst;
    for (const auto& [id, record] : old) {
      if (to_atmosphere.count(id)) {
        burst[id] = true;
        ledger_.vented += record->gas_mass;
        events_.push_back({t, "burst", id, {}, record->gas_mass});
        ++bursts_;
      } else if (!total.count(id)) {
        ledger_.collapsed += record->gas_mass;
        events_.push_back({t, "collapsed", id, {}, record->gas_mass});
      }
    }
    // Each surviving bubble's gas, shared by overlap; its id goes to its largest share.
    std::map<std::int64_t, std::pair<std::int32_t, long>> largest; // bubble -> (component, count)
    for (const auto& [key, count] : overlap) {
      const auto [c, b] = key;
      if (burst.count(b)) continue;
      auto& best = largest[b];
      if (count > best.second) best = {c, count};
    }
    std::vector<std::vector<std::pair<std::int64_t, long>>> sources(components);
    for (const auto& [key, count] : overlap) {
      const auto [c, b] = key;
      if (burst.count(b)) continue;
      next[static_cast<std::size_t>(c - 1)].gas_mass +=
          old[b]->gas_mass * double(count) / double(total[b]);
      sources[static_cast<std::size_t>(c - 1)].push_back({b, count});
    }
    for (std::size_t c = 0; c < components; ++c) {
      BubbleRecord& r = next[c];
      const auto& from = sources[c];
      // The id: that of the contributor whose largest share this is, with the most nodes.
      std::int64_t keep = 0;
      long keep_count = 0;
      for (const auto& [b, count] : from)
        if (largest[b].first == static_cast<std::int32_t>(c + 1) && count > keep_count)
          keep = b, keep_count = count;
      if (keep == 0) {
        r.id = next_id_++;
        if (!from.empty()) {
          std::vector<std::int64_t> ids;
          for (const auto& f : from)
            ids.push_back(f.first);
          events_.push_back({t, "split", r.id, ids, r.gas_mass});
        }
      } else {
        r.id = keep;
        r.previous_volume = old[keep]->volume;
        r.temperature = old[keep]->temperature;
      }
      if (from.size() >= 2) {
        std::vector<std::int64_t> ids;
        for (const auto& f : from)
          ids.push_back(f.first);
        events_.push_back({t, "coalescence", r.id, ids, r.gas_mass});
        ++coalescences_;
      }
      r.centroid = component_centroid_[c];
      r.volume = double(component_nodes_[c]) * node_volume_;
      r.radius = Dim == 2 ? std::sqrt(r.volume / kPi) : std::cbrt(3.0 * r.volume / (4.0 * kPi));
    }
    first_census_ = censuses_ == 0;
    opened_.assign(components, false);
    for (std::size_t c = 0; c < components; ++c)
      opened_[c] = sources[c].empty();
    bubbles_ = std::move(next);
    owner_.assign(label_.size(), -1);
    for (std::size_t k = 0; k < label_.size(); ++k)
      owner_[k] = label_[k] >= 1 ? bubbles_[static_cast<std::size_t>(label_[k] - 1)].id
                                 : static_cast<std::int64_t>(label_[k]);
  }

  // The nearest void's label for every node (breadth-first from every void node, in index
  // order: deterministic).
  void nearest_voids() {
    nearest_.assign(label_.size(), -1);
    distance_.assign(label_.size(), -1);
    std::vector<std::size_t> queue;
    for (std::size_t k = 0; k < label_.size(); ++k)
      if (label_[k] >= 0) nearest_[k] = label_[k], distance_[k] = 0, queue.push_back(k);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const std::size_t node = queue[head];
      std::array<std::size_t, 2 * Dim> next{};
      const int count = neighbours_of(node, next);
      for (int k = 0; k < count; ++k) {
        const std::size_t e = next[static_cast<std::size_t>(k)];
        if (distance_[e] >= 0) continue;
        distance_[e] = distance_[node] + 1;
        nearest_[e] = nearest_[node];
        queue.push_back(e);
      }
    }
  }

  std::size_t node_of(const State& s, std::size_t i) const {
    std::array<long, Dim> c{};
    for (int d = 0; d < Dim; ++d) {
      c[d] = static_cast<long>(std::floor((s.x[d][i] - origin_[d]) / step_[d]));
      if (periodic_[d] && d < Dim - 1) c[d] = ((c[d] % n_[d]) + n_[d]) % n_[d];
      c[d] = std::clamp(c[d], 0L, n_[d] - 1);
    }
    return index_of(c);
  }

  bool near_void(const State& s, std::size_t i, long reach) const {
    const std::size_t node = node_of(s, i);
    return distance_[node] >= 0 && distance_[node] <= Dim * reach;
  }

  // Step 4: conversion since the last census, to the nearest void. Summed in id order.
  void release_gas(State& s) {
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.kind[i] == kFluid) order.push_back(i);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return s.id[a] < s.id[b]; });
    for (std::size_t i : order) {
      const double alpha = std::max(double(s.conversion[i]), conversion_->at(temperature_of(s, i)));
      const double released =
          opt_.gas_retained * double(s.mass[i]) * (alpha - double(s.conversion[i]));
      s.conversion[i] = static_cast<Real>(alpha);
      if (!(released > 0)) continue;
      ledger_.converted += released;
      const std::int32_t l = nearest_[node_of(s, i)];
      if (l >= 1)
        bubbles_[static_cast<std::size_t>(l - 1)].gas_mass += released;
      else
        ledger_.vented += released;
    }
  }

  template <class Kernel>
  void gather_touch(const State& s, std::size_t i, const Kernel& kernel, Touch& touch,
                    bool gradient, bool with_atmosphere = false, bool partial = false) const {
    double x[Dim];
    for (int d = 0; d < Dim; ++d)
      x[d] = s.x[d][i];
    const long band = static_cast<long>(std::ceil(1.5 * h_ / step_[0]));
    for_nodes_near(x, [&](std::size_t node, const double* r) {
      std::int32_t l = label_[node];
      double fraction = 1.0;
      if (partial) {
        // Ghosts of density 1 - C: the support the particles leave empty, void and melt nodes
        // alike, so that ghosts and particles fill the kernel smoothly (no lattice staircase).
        if (l < 0 && distance_[node] >= 0 && distance_[node] <= band) l = nearest_[node];
        fraction = ghost_scale_ * std::clamp(1.0 - colour_[node], 0.0, 1.0);
        if (!(fraction > 0)) return;
      }
      if (l < (with_atmosphere ? 0 : 1)) return;
      double r2 = 0;
      for (int d = 0; d < Dim; ++d)
        r2 += r[d] * r[d];
      if (r2 >= 4.0 * h_ * h_) return;
      using R = std::decay_t<decltype(kernel.h)>;
      const R dist = static_cast<R>(std::sqrt(r2));
      double g[Dim] = {};
      if (gradient && dist > 0) {
        const double F = double(kernel.grad_factor(dist)); // grad_i W = F (x_i - x_n)
        for (int d = 0; d < Dim; ++d)
          g[d] = fraction * node_volume_ * F * r[d];
      }
      touch.add(l, fraction * node_volume_ * double(kernel.w(dist)), g);
    });
  }

  // Step 5: temperatures (the melt the bubble touches), pressures; new voids' and the first
  // census's gas at their starting pressure.
  template <class Kernel> void measure_bubbles(const State& s, const Kernel& kernel) {
    const std::size_t m = bubbles_.size();
    // The volume as the integral of 1 - C over the bubble and the band of melt nodes nearest it
    // (1.5 h deep): the smooth colour's share, not a count of whole nodes, so that the volume
    // moves continuously as the interface moves through the grid.
    {
      std::vector<double> volume(m, 0.0);
      const long band = static_cast<long>(std::ceil(1.5 * h_ / step_[0]));
      for (std::size_t k = 0; k < label_.size(); ++k) {
        const std::int32_t l = nearest_[k];
        if (l < 1 || distance_[k] > band) continue;
        volume[static_cast<std::size_t>(l - 1)] += std::clamp(1.0 - colour_[k], 0.0, 1.0);
      }
      for (std::size_t b = 0; b < m; ++b) {
        BubbleRecord& r = bubbles_[b];
        r.volume = volume[b] * node_volume_;
        r.radius = Dim == 2 ? std::sqrt(r.volume / kPi) : std::cbrt(3.0 * r.volume / (4.0 * kPi));
      }
    }
    std::vector<double> weight(m, 0.0), weighted_T(m, 0.0);
    const long reach = support_nodes();
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.kind[i] == kFluid && near_void(s, i, reach)) order.push_back(i);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return s.id[a] < s.id[b]; });
    // Each particle's touch gathered in parallel, then summed in id order (deterministic).
    touches_.resize(std::max(touches_.size(), order.size()));
    const long touching = static_cast<long>(order.size());
#pragma omp parallel for schedule(static)
    for (long k = 0; k < touching; ++k) {
      touches_[static_cast<std::size_t>(k)] = Touch{};
      gather_touch(s, order[static_cast<std::size_t>(k)], kernel,
                   touches_[static_cast<std::size_t>(k)], false);
    }
    for (std::size_t o = 0; o < order.size(); ++o) {
      const Touch& touch = touches_[o];
      const std::size_t i = order[o];
      for (int k = 0; k < touch.count; ++k) {
        const auto b = static_cast<std::size_t>(touch.label[k] - 1);
        weight[b] += touch.weight[k];
        weighted_T[b] += touch.weight[k] * temperature_of(s, i);
      }
    }
    for (std::size_t b = 0; b < m; ++b) {
      BubbleRecord& r = bubbles_[b];
      if (weight[b] > 0)
        r.temperature = weighted_T[b] / weight[b];
      else if (r.temperature == 0)
        r.temperature = 20.0;
      const double T = r.temperature + 273.15;
      const double laplace = (Dim - 1) * opt_.sigma / r.radius;
      if (opened_[b]) {
        const double p0 = first_census_ && opt_.initial_pressure > 0
                              ? opt_.initial_pressure
                              : opt_.ambient_pressure + (first_census_ ? laplace : 0.0);
        r.gas_mass += p0 * r.volume * opt_.molar_mass / (kGasConstantJPerMolK * T);
        (first_census_ ? ledger_.initial : ledger_.nucleated) +=
            p0 * r.volume * opt_.molar_mass / (kGasConstantJPerMolK * T);
        events_.push_back({now_, first_census_ ? "nucleated" : "opened", r.id, {}, r.gas_mass});
      }
      r.pressure = r.gas_mass * kGasConstantJPerMolK * T / (opt_.molar_mass * r.volume);
      r.gauge = r.pressure - opt_.ambient_pressure - laplace;
    }
  }

  void measure_thickness() {
    double sum = 0;
    for (std::size_t col = 0; col < lateral_; ++col) {
      long top = -1;
      for (long k = n_[Dim - 1] - 1; k >= 0; --k)
        if (label_[static_cast<std::size_t>(k) * lateral_ + col] != 0) {
          top = k;
          break;
        }
      sum += double(top + 1) * step_[Dim - 1];
    }
    thickness_ = sum / double(lateral_);
  }

  static constexpr double kPi = 3.14159265358979323846;
  Params::BubbleGas opt_;
  const materials::XyTable* conversion_;
  double dx_, h_;
  double background_; // the melt's (the first phase's) EoS background pressure, Pa
  bool bcc_;          // the lattice (the ghosts' flat-surface scale is measured on it)
  double ghost_scale_ = 1.0;
  std::array<bool, Dim> periodic_;
  double top_limit_; // the domain's top: the grid never reaches beyond it
  std::array<double, Dim> origin_{}, step_{};
  std::array<long, Dim> n_{};
  std::size_t lateral_ = 1;
  double node_volume_ = 0;
  std::vector<double> colour_;
  std::vector<std::int32_t> label_, nearest_, distance_;
  std::vector<std::int64_t> owner_; // the previous census: bubble id per node (0 atmosphere)
  std::vector<std::size_t> component_nodes_;
  std::vector<std::array<double, 3>> component_centroid_;
  std::vector<bool> opened_;
  bool first_census_ = true;
  std::vector<BubbleRecord> bubbles_;
  std::vector<Touch> touches_; // measure_bubbles' per-particle gathers (kept: no reallocation)
  std::vector<BubbleEvent> events_;
  GasLedger ledger_;
  std::int64_t next_id_ = 1;
  long censuses_ = 0, coalescences_ = 0, bursts_ = 0;
  double census_time_ = 0, now_ = 0, thickness_ = 0, thickness0_ = -1, expansion_max_ = 1.0;
  double dt_limit_ = 1e300;
};

} // namespace intusph
