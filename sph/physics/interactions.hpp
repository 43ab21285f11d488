// The interaction pass: continuity, momentum, viscosity and XSPH in one neighbour loop
// (replaces SPHysics ac, celij, self, viscosity_artificial, viscosity_laminar and the
// XSPH part of correct).
//
// Thesis equations: continuity 5.33 (standard) or 5.34 (multiphase, Colagrossi & Landrini);
// momentum 5.43 with Monaghan's artificial viscosity 5.50-5.53, alpha averaged across
// phases 5.54 and eta^2 = 0.01 h^2 (the thesis's "0.01h" is SPHysics's eta = 0.1 h);
// laminar viscosity 5.55-5.57 in the Lo & Shao form SPHysics uses,
//   a_i += sum_j m_j 4 nu_ij / (rho_i + rho_j) (r_ij . grad W) / (r^2 + eta^2) v_ij,
// with nu_ij = 2 nu_i nu_j / (nu_i + nu_j) (5.57 with its missing factor 2 restored);
// Monaghan's (2000) tensile correction with the cubic spline and the Gaussian, as SPHysics
// applies it.
//
// Each pair once (the SPHysics way: celij and self visit a pair once and update both
// particles), cells coloured so that threads never contend and every sum runs in an order
// fixed by the particles for any thread count. Boundary particles gain density from fluid
// neighbours only, as in SPHysics. With Corrected, grad W is replaced by L_i grad W
// (kernel_correction.hpp), which is not antisymmetric, so each particle then gathers over
// all its neighbours instead.
#pragma once

#include "sph/physics/cell_list.hpp"
#include "sph/physics/heat_conduction.hpp"
#include "sph/physics/interface_forces.hpp"
#include "sph/physics/kernel_correction.hpp"
#include "sph/physics/kernels.hpp"
#include "sph/physics/neighbour_loop.hpp"
#include "sph/physics/particle_state.hpp"
#include "sph/physics/phase_table.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

namespace intusph {

// The neighbour values the rates read, gathered in pair order (one per thread, reused; it
// grows to the largest neighbour count and then never allocates). `coefficient` is the
// neighbour phase's alpha (artificial viscosity) or nu (laminar).
template <int Dim, class Real> struct NeighbourValues {
  std::vector<Real> v[Dim], rho, p, mass, cs, coefficient,
      fluid; // fluid: 1 or 0
             // Explicit conduction: temperature, renormalisation, and by thermal class the pair's
  // conductance with particle i, 1/c, whether it conducts (heat_conduction.hpp), the class.
  std::vector<Real> T, scale, kappa, inv_c, conducting, klass;
  template <class Constants>
  void fill_thermal(const std::uint32_t* js, std::size_t n, const Constants& c,
                    std::int32_t class_i) {
    if (T.size() < n) {
      const std::size_t grown = std::max(n, 2 * T.size());
      for (auto* a : {&T, &scale, &kappa, &inv_c, &conducting, &klass})
        a->resize(grown);
    }
    // From the packed copy (one place per neighbour); the by-class values looked up.
    const Real* kappa_row = c.kappa.data() + static_cast<std::size_t>(class_i) * c.classes;
    const Real *inv_c_of = c.inverse_heat_capacity.data(), *conducting_of = c.conducting.data();
    const auto* packed = c.packed.data();
    Real *T_to = T.data(), *scale_to = scale.data(), *kappa_to = kappa.data(),
         *inv_c_to = inv_c.data(), *conducting_to = conducting.data(), *class_to = klass.data();
    for (std::size_t k = 0; k < n; ++k) {
      const auto& p = packed[js[k]];
      const auto cj = static_cast<std::size_t>(p.klass);
      T_to[k] = p.T, scale_to[k] = p.scale, class_to[k] = static_cast<Real>(p.klass);
      kappa_to[k] = kappa_row[cj], inv_c_to[k] = inv_c_of[cj], conducting_to[k] = conducting_of[cj];
    }
  }
  // per_particle: the coefficient of each particle (s.nu, where eta follows the temperature)
  // instead of its phase's.
  template <class Coefficient>
  void fill(const ParticleState<Dim, Real>& s, const std::uint32_t* js, std::size_t n,
            Coefficient&& coefficient_of, const Real* per_particle = nullptr) {
    if (rho.size() < n) {
      const std::size_t grown = std::max(n, 2 * rho.size());
      for (auto* a : {&rho, &p, &mass, &cs, &coefficient, &fluid})
        a->resize(grown);
      for (int d = 0; d < Dim; ++d)
        v[d].resize(grown);
    }
    // Raw pointers, so that the compiler keeps them in registers (the stores could reach
    // the vectors' own pointers, as far as it knows), one field per loop.
    const std::uint32_t* const pick = js;
    const auto copy = [&](const Real* from, Real* to) {
      for (std::size_t k = 0; k < n; ++k)
        to[k] = from[pick[k]];
    };
    for (int d = 0; d < Dim; ++d)
      copy(s.v[d].data(), v[d].data());
    copy(s.rho.data(), rho.data());
    copy(s.p.data(), p.data());
    copy(s.mass.data(), mass.data());
    copy(s.cs.data(), cs.data());
    const std::int32_t* phase = s.phase.data();
    const std::uint8_t* kind = s.kind.data();
    Real *coefficient_to = coefficient.data(), *fluid_to = fluid.data();
    if (per_particle) copy(per_particle, coefficient_to);
    for (std::size_t k = 0; k < n; ++k) {
      if (!per_particle) coefficient_to[k] = coefficient_of(phase[pick[k]]);
      fluid_to[k] = kind[pick[k]] == kFluid ? Real(1.0) : Real(0.0);
    }
  }
};

struct RateSummary {
  double max_visc_rate = 0.0; // max over pairs of v_ij . r_ij / (r^2 + eta^2), time-step 5.83
  std::size_t pair_count = 0; // interacting pairs counted from both sides
};

// The float scan positions compute_rates has written (kScanInFloat), for a pass right after it,
// before anything moves: null where it writes none.
template <int Dim, class Real>
const typename ParticleState<Dim, Real>::ScanPositions*
rates_scan_positions(const ParticleState<Dim, Real>& s) {
  if constexpr (kScanInFloat<Dim>)
    return &s.scan;
  else
    return nullptr;
}

// The interface terms (surface tension 5.64, no-penetration 5.86), where phases meet: without
// kernel correction, `interface` (begin_interface_sweep, interface_forces.hpp) has them added
// in this sweep, from each pair list the pass has made anyway (the caller then adds them to acc
// with finish_interface_sweep); the sums are those of add_interface_forces' pass of its own,
// bit for bit (the same pairs, met in the same order). With correction, that pass.
//
// Two sweeps share the pair physics below. Without kernel correction every pair is met once
// (for_each_particle_forward) and its terms go to both particles: the momentum terms are
// antisymmetric and the continuity terms symmetric in (i, j), with m_j on i's side and m_i
// on j's. With it, grad W differs on the two sides (L_i grad W against L_j grad W), so each
// particle sums over all its neighbours (the gather sweep). Either way the sums arrive in an
// order fixed by the particles alone, so the result is the same for any thread count.
template <int Dim, class Kernel, ViscosityModel Visc, ContinuityForm Cont, bool Corrected,
          class Real>
RateSummary compute_rates(ParticleState<Dim, Real>& s, const CellList<Dim>& cells,
                          const Kernel& kernel, const PhaseTable& phases, bool with_xsph,
                          const ConductionConstants<Real>* conduction = nullptr,
                          bool conduction_geometry = false,
                          const InterfaceSweep<Dim, Real>* interface = nullptr) {
  const Real h = kernel.h;
  const double support2 = 4.0 * kernel.h * kernel.h;
  const Real eta2 = Real(0.01) * h * h;
  const Real inv_w_delta_p = Real(1.0) / kernel.w_delta_p();
  const auto alpha_of = [&](int phase) {
    return static_cast<Real>(phases.alpha[static_cast<std::size_t>(phase)]);
  };
  const auto nu_of = [&](int phase) {
    return static_cast<Real>(phases.nu[static_cast<std::size_t>(phase)]);
  };
  const auto coefficient_of = [&](int phase) {
    return Visc == ViscosityModel::Artificial ? alpha_of(phase) : nu_of(phase);
  };
  constexpr bool pair_once = !Corrected;
  // Laminar viscosity per particle where eta follows the temperature (s.nu kept by the driver).
  const bool per_particle_nu = Visc == ViscosityModel::Laminar && !s.nu.empty();
  // The conduction renormalisation's sums and the divergence of position, when they are due
  // (conduction_geometry: a pass of their own over the same pairs, heat_conduction.hpp).
  const bool with_div = conduction && conduction->with_div_r && conduction_geometry;
  // The sums start at zero (pair-once: earlier cells add to a particle before its own does).
  const std::size_t n = s.size();
  if (conduction) conduction->packed.resize(n);
  // The candidate scan's float positions (neighbour_loop.hpp, scan_bounds), written here
  // with the sums' zeroing, so they are current for this pass and cost no extra loop.
  constexpr bool float_scan = kScanInFloat<Dim>;
  double largest_offset = 0.0;
  if constexpr (float_scan) begin_scan_positions(s, cells);
#pragma omp parallel for schedule(static) reduction(max : largest_offset)
  for (std::size_t i = 0; i < n; ++i) {
    if constexpr (float_scan) largest_offset = std::max(largest_offset, write_scan_position(s, i));
    s.drho[i] = Real(0.0), s.visc_rate[i] = Real(0.0), s.neighbour_count[i] = 0;
    for (int d = 0; d < Dim; ++d)
      s.acc[d][i] = Real(0.0);
    if (with_xsph)
      for (int d = 0; d < Dim; ++d)
        s.xsph[d][i] = Real(0.0);
    if (conduction) {
      s.dtemp[i] = Real(0.0);
      if (conduction_geometry) s.conduction_norm[i] = Real(0.0);
      if (with_div) s.div_r[i] = Real(0.0);
      s.thermal_class[i] = conduction->class_of(s, i);
      conduction->packed[i] = {s.temperature[i], s.conduction_scale[i], s.thermal_class[i]};
    }
  }
  if constexpr (float_scan) finish_scan_positions(s, cells, 2.0 * kernel.h, largest_offset);
  auto& scan = s.scan;

  const auto particle_rates = [&](std::uint32_t i, const auto& neighbours) {
    const bool fluid_i = s.kind[i] == kFluid;
    const Real rho_i = s.rho[i], m_i = s.mass[i], p_i = s.p[i];
    const Real pr_i = s.p[i] / (rho_i * rho_i), inv_rho_i = Real(1.0) / rho_i;
    const Real alpha_i = alpha_of(s.phase[i]);
    const Real nu_i = per_particle_nu ? s.nu[i] : nu_of(s.phase[i]);
    const Real cs_i = s.cs[i];
    Real vi[Dim], acc[Dim] = {}, xsph[Dim] = {};
    for (int d = 0; d < Dim; ++d)
      vi[d] = s.v[d][i];
    Real drho = Real(0.0), visc_rate = Real(0.0);
    const Real tensile_i = s.p[i] > 0 ? Real(0.01) * pr_i : Real(0.2) * std::fabs(pr_i);
    Real L[Dim * Dim];
    if constexpr (Corrected)
      for (int k = 0; k < Dim * Dim; ++k)
        L[k] = s.correction[k][i];

    // The interacting neighbours first (boundary particles gain density from fluid
    // neighbours only), then the physics vectorised over them: each lane keeps partial sums,
    // combined in a fixed order, so the result is the same for any number of threads.
    thread_local PairList<Dim, Real> pairs;
    thread_local NeighbourValues<Dim, Real> nv;
    neighbours.gather(pairs, !fluid_i, float_scan ? &scan : nullptr);
    const std::uint32_t* pair_j = pairs.j.data();
    const Real* pair_r2 = pairs.r2.data();
    const Real* pair_dx[Dim];
    for (int d = 0; d < Dim; ++d)
      pair_dx[d] = pairs.dx[d].data();
    const std::size_t n_pairs = pairs.n;
    // What the physics reads of each neighbour, copied next to each other, so the pair loop
    // below reads memory in order only and vectorises (no gathers in it).
    nv.fill(s, pair_j, n_pairs, coefficient_of, per_particle_nu ? s.nu.data() : nullptr);
    // Explicit conduction (heat_conduction.hpp) in the same pair loop: i's values, the
    // neighbours' copied like the others.
    // (Constants, so that the vectorised loop below keeps them in registers.)
    const std::int32_t class_of_i = conduction ? s.thermal_class[i] : 0;
    const auto class_index = static_cast<std::size_t>(class_of_i);
    if (conduction) nv.fill_thermal(pair_j, n_pairs, *conduction, class_of_i);
    const Real T_i = conduction ? s.temperature[i] : Real(0),
               scale_i = conduction ? s.conduction_scale[i] : Real(0),
               inv_c_i = conduction ? conduction->inverse_heat_capacity[class_index] : Real(0),
               conducting_i = conduction ? conduction->conducting[class_index] : Real(0),
               class_i = static_cast<Real>(class_of_i);
    Real dtemp = Real(0.0);
    const Real *T_js = nv.T.data(), *scale_js = nv.scale.data(), *kappa_js = nv.kappa.data(),
               *inv_c_js = nv.inv_c.data(), *conducting_js = nv.conducting.data(),
               *class_js = nv.klass.data();

    const Real* v_j[Dim];
    for (int d = 0; d < Dim; ++d)
      v_j[d] = nv.v[d].data();
    const Real *rho_js = nv.rho.data(), *p_js = nv.p.data(), *m_js = nv.mass.data(),
               *cs_js = nv.cs.data(), *coef_js = nv.coefficient.data(), *fluid_js = nv.fluid.data();
    Real *drho_of = s.drho.data(), *visc_rate_of = s.visc_rate.data(), *acc_of[Dim], *xsph_of[Dim];
    std::uint32_t* count_of = s.neighbour_count.data();
    for (int d = 0; d < Dim; ++d)
      acc_of[d] = s.acc[d].data(), xsph_of[d] = with_xsph ? s.xsph[d].data() : nullptr;
    // One loop per case (fluid or boundary i, with or without XSPH), each without branches,
    // so the compiler vectorises it.
    auto pair_loop = [&](auto fluid_tag, auto xsph_tag, auto thermal_tag) {
      constexpr bool fluid = decltype(fluid_tag)::value, with_x = decltype(xsph_tag)::value;
      constexpr bool thermal = decltype(thermal_tag)::value;
      // The momentum terms are needed wherever one side of the pair is fluid.
      constexpr bool momentum = fluid || pair_once;
      // In chunks, each chunk's time-step criteria and far-side terms kept on the stack,
      // where the compiler knows no neighbour array can reach them (a store it could not
      // place would keep the loop scalar), then the max taken and j's terms added after the
      // chunk (a max reduction of doubles would keep the loop scalar too).
      constexpr std::size_t kChunk = 64;
      for (std::size_t first = 0; first < n_pairs; first += kChunk) {
        const std::size_t last = std::min(n_pairs, first + kChunk);
        Real chunk_visc[kChunk], far_drho[kChunk], far_acc[Dim][kChunk], far_xsph[Dim][kChunk];
        Real far_dtemp[thermal ? kChunk : 1];
#pragma omp simd reduction(+ : drho, acc[:Dim], xsph[:Dim], dtemp)
        for (std::size_t k = first; k < last; ++k) {
          Real dx[Dim];
          for (int d = 0; d < Dim; ++d)
            dx[d] = pair_dx[d][k];
          const Real r2 = pair_r2[k];
          const Real rad = std::sqrt(r2);
          const Real F = kernel.grad_factor(rad); // grad_i W_ij = F dx
          Real grad[Dim];
          kernel_gradient<Dim, Corrected>(L, F, dx, grad);
          Real dv[Dim], dot_vr = Real(0.0), dot_v_grad = Real(0.0), dot_r_grad = Real(0.0);
          for (int d = 0; d < Dim; ++d) {
            dv[d] = vi[d] - v_j[d][k];
            dot_vr += dv[d] * dx[d];
            dot_v_grad += dv[d] * grad[d];
            dot_r_grad += dx[d] * grad[d];
          }
          const Real m_j = m_js[k];
          const Real rho_j = rho_js[k];
          const Real p_j = p_js[k];
          // The four reciprocals a pair needs, 1/(r^2 + eta^2), 1/(rho_i + rho_j), 1/rho_j and
          // 1/rho_j^2, from one division: the divider, not the arithmetic, bounds this loop.
          const Real soft_r2 = r2 + eta2, rho_sum = rho_i + rho_j;
          const Real inv_all = Real(1.0) / (soft_r2 * rho_sum * rho_j * rho_j);
          const Real inv_rho_j = inv_all * soft_r2 * rho_sum * rho_j;
          const Real inv_soft_r2 = inv_all * rho_sum * rho_j * rho_j;
          // The time-step criterion's max is taken after the loop: a max reduction of doubles
          // would keep the loop scalar (IEEE max is not associative for the compiler).
          const Real visc_criterion = dot_vr * inv_soft_r2;
          // Continuity: symmetric in (i, j) (both v_ij and grad W change sign).
          if constexpr (Cont == ContinuityForm::Standard) {
            drho += m_j * dot_v_grad;
            if constexpr (pair_once) far_drho[k - first] = m_i * dot_v_grad;
          } else {
            drho += (m_j * inv_rho_j) * dot_v_grad;
            if constexpr (pair_once) far_drho[k - first] = (m_i * inv_rho_i) * dot_v_grad;
          }
          if constexpr (momentum) {
            const Real pr_j = p_j * inv_rho_j * inv_rho_j;
            // 5.43 (SPHysics) for one fluid; the multiphase form 5.39/5.65 uses
            // (P_i + P_j) / (rho_i rho_j), which stays smooth across a density jump.
            Real p_v = Cont == ContinuityForm::Standard ? pr_i + pr_j
                                                        : (p_i + p_j) * inv_rho_i * inv_rho_j;
            if constexpr (Kernel::tensile_correction) {
              Real fab = kernel.w(rad) * inv_w_delta_p;
              fab *= fab;
              fab *= fab;
              // Both sides computed, then selected: no branch in the loop.
              const Real tensile_pos = Real(0.01) * pr_j, tensile_neg = Real(0.2) * std::fabs(pr_j);
              const Real tensile_j = p_j > 0 ? tensile_pos : tensile_neg;
              p_v += (tensile_i + tensile_j) * fab;
            }
            const Real inv_rho_bar = Real(2.0) * inv_all * soft_r2 * rho_j * rho_j;
            if constexpr (Visc == ViscosityModel::Artificial) {
              // Only approaching pairs (v_ij . r_ij < 0) are damped: a select, not a branch.
              const Real mu = h * std::min(dot_vr, Real(0.0)) * inv_soft_r2;
              const Real alpha = Real(0.5) * (alpha_i + coef_js[k]);
              const Real c_bar = Real(0.5) * (cs_i + cs_js[k]);
              p_v += -alpha * c_bar * mu * inv_rho_bar;
            }
            // Momentum: p_v grad W is antisymmetric in (i, j), and so are the viscous and
            // XSPH terms below (v_ij changes sign, their coefficients do not).
            Real far_a[Dim];
            for (int d = 0; d < Dim; ++d) {
              if constexpr (fluid) acc[d] -= m_j * p_v * grad[d];
              far_a[d] = m_i * p_v * grad[d];
            }
            if constexpr (Visc == ViscosityModel::Laminar) {
              const Real nu_j = coef_js[k];
              // (nu_i = nu_j = 0 gives 0 / 1: no branch in the loop.)
              const Real nu_sum = nu_i + nu_j;
              const Real nu_ij =
                  Real(2.0) * nu_i * nu_j / (nu_sum > Real(0.0) ? nu_sum : Real(1.0));
              const Real lam = Real(2.0) * nu_ij * inv_rho_bar * dot_r_grad * inv_soft_r2;
              for (int d = 0; d < Dim; ++d) {
                if constexpr (fluid) acc[d] += m_j * lam * dv[d];
                far_a[d] -= m_i * lam * dv[d];
              }
            }
            // Only a fluid j moves (a select, not a branch).
            const bool fluid_j = fluid_js[k] > Real(0.0);
            if constexpr (pair_once)
              for (int d = 0; d < Dim; ++d)
                far_acc[d][k - first] = fluid_j ? far_a[d] : Real(0.0);
            if constexpr (with_x) {
              const Real wx = kernel.w(rad) * inv_rho_bar;
              for (int d = 0; d < Dim; ++d) {
                if constexpr (fluid) xsph[d] -= m_j * wx * dv[d];
                if constexpr (pair_once)
                  far_xsph[d][k - first] = fluid_j ? m_i * wx * dv[d] : Real(0.0);
              }
            }
          }
          if constexpr (thermal) {
            // Conduction (heat_conduction.hpp): kappa_ij (c_i + c_j) / 2 (T_j - T_i) G / (rho_i
            // rho_j), G = -(x . grad W) / (r^2 + eta^2) >= 0, to both sides.
            // (Every neighbour value loaded first, then selected: a load inside a select would
            // be a masked load, which keeps the loop scalar.)
            const Real r2_F = F * r2; // x_ij . grad_i W_ij, uncorrected
            const Real G = -r2_F * inv_soft_r2;
            const bool fluid_j = fluid_js[k] > Real(0.0);
            const Real scale_j = scale_js[k];
            const Real mean_scale = Real(0.5) * (scale_i + scale_j);
            const Real scale = fluid ? (fluid_j ? mean_scale : scale_i) : scale_j;
            const Real flux = kappa_js[k] * scale * (T_js[k] - T_i) * G * inv_rho_i * inv_rho_j;
            dtemp += m_j * flux * inv_c_i;
            const Real far = -m_i * flux * inv_c_js[k];
            far_dtemp[k - first] = fluid_j ? far : Real(0.0);
          }
          chunk_visc[k - first] = visc_criterion;
        }
        for (std::size_t k = 0; k < last - first; ++k)
          visc_rate = std::max(visc_rate, chunk_visc[k]);
        if constexpr (pair_once)
          // j's share, in pair order (no other thread reaches j: see
          // for_each_particle_forward).
          for (std::size_t k = 0; k < last - first; ++k) {
            const std::uint32_t j = pair_j[first + k];
            drho_of[j] += far_drho[k];
            visc_rate_of[j] = std::max(visc_rate_of[j], chunk_visc[k]);
            count_of[j] += 1;
            for (int d = 0; d < Dim; ++d)
              acc_of[d][j] += far_acc[d][k];
            if constexpr (with_x)
              for (int d = 0; d < Dim; ++d)
                xsph_of[d][j] += far_xsph[d][k];
            if constexpr (thermal) s.dtemp[j] += far_dtemp[k];
          }
      }
    };
    using yes = std::true_type;
    using no = std::false_type;
    const auto with_thermal = [&](auto fluid_tag, auto xsph_tag) {
      if (conduction)
        pair_loop(fluid_tag, xsph_tag, yes{});
      else
        pair_loop(fluid_tag, xsph_tag, no{});
    };
    if (!fluid_i && !(pair_once && with_xsph))
      with_thermal(no{}, no{});
    else if (!fluid_i)
      with_thermal(no{}, yes{});
    else if (with_xsph)
      with_thermal(yes{}, yes{});
    else
      with_thermal(yes{}, no{});
    if (conduction && fluid_i) s.dtemp[i] += dtemp;
    if (conduction && conduction_geometry)
      conduction_geometry_pairs<Dim, pair_once>(
          s, i, pairs, kernel, nv.mass.data(), nv.rho.data(), nv.fluid.data(), conducting_js,
          class_js, conducting_i, class_i, static_cast<Real>(conduction->phases), with_div);
    if constexpr (pair_once)
      if (interface && interface->owner[i]) interface->add_pairs(s, kernel, i, pairs);
    // i's own share, after whatever earlier cells gave it.
    drho_of[i] += drho;
    visc_rate_of[i] = std::max(visc_rate_of[i], visc_rate);
    count_of[i] += static_cast<std::uint32_t>(n_pairs);
    for (int d = 0; d < Dim; ++d)
      acc_of[d][i] += acc[d];
    if (with_xsph)
      for (int d = 0; d < Dim; ++d)
        xsph_of[d][i] += xsph[d];
  };
  if constexpr (pair_once)
    for_each_particle_forward<Dim>(cells, s, support2, particle_rates);
  else
    for_each_particle<Dim>(cells, s, support2, particle_rates);
  if constexpr (Cont != ContinuityForm::Standard) {
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      s.drho[i] *= s.rho[i]; // 5.34: rho_i sum_j (m_j / rho_j) v_ij . grad W
  }
  // Reductions in a fixed order after the loop: the same result for any thread count.
  RateSummary summary;
  // Inactive particles are in no cell, so their entries are stale: skip them.
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] == kInactive) continue;
    summary.max_visc_rate = std::max(summary.max_visc_rate, double(s.visc_rate[i]));
    summary.pair_count += s.neighbour_count[i];
  }
  return summary;
}

} // namespace intusph

namespace intusph {

// Density by summation, thesis 5.30: rho_i = sum_j m_j W_ij over all neighbours (boundary
// particles included, so wall-adjacent fluid has full support) plus the self term. For
// flows without a free surface (periodic boxes), where the kernel support is complete;
// boundary particles keep their continuity density.
template <int Dim, class Kernel, class Real>
void density_summation(ParticleState<Dim, Real>& s, const CellList<Dim>& cells,
                       const Kernel& kernel, const PhaseTable& phases) {
  const Real w0 = kernel.w(Real(0));
  for_each_particle<Dim>(
      cells, s, 4.0 * kernel.h * kernel.h, [&](std::uint32_t i, const auto& neighbours) {
        if (s.kind[i] != kFluid) return;
        Real sum = s.mass[i] * w0;
        neighbours.for_each([&](std::uint32_t j, const Real*, Real r2) {
          sum += s.mass[j] * kernel.w(std::sqrt(r2));
        });
        s.drho[i] = sum; // staged: rho is read by neighbours until every sum is done
      });
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != kFluid) continue;
    s.rho[i] = s.drho[i];
    phases.refresh_pressure(s, i);
  }
}

} // namespace intusph
