// The neighbour passes of one force evaluation, in order (SPHysics ac and its callers made one
// object), and the other neighbour passes of a step: shifting, the density filter and the
// divergence of position for output.
//
// One evaluation: the cell list is rebuilt (particles sorted by cell), then
//   density summation 5.30 (continuity: summation) ->
//   kernel gradient correction (kernel_gradient_correction) ->
//   Hu & Adams surface stress 5.58-5.63 (surface tension) ->
//   continuity, momentum, viscosity, XSPH 5.33/5.34, 5.43, 5.50-5.57 ->
//   interface forces 5.64, 5.86 (surface tension, no-penetration),
// with explicit conduction (heat_conduction.hpp) summed inside the rates pass when it is on.
// A distributed run passes its DomainExchange (one process passes none): each pass then runs on the
// owned particles plus their halo, and what one pass computes for the next is refreshed on the
// ghosts. The run's options (kernel, viscosity model, continuity form, correction) are compile-time
// arguments of the passes; the constructor chooses the compiled configuration once, so no
// option is switched on per evaluation or per pair.
#pragma once

#include "sph/io/material_inputs.hpp"
#include "sph/io/params.hpp"
#include "sph/parallel/domain_exchange.hpp"
#include "sph/physics/cell_list.hpp"
#include "sph/physics/density_filter.hpp"
#include "sph/physics/free_surface.hpp"
#include "sph/physics/interactions.hpp"
#include "sph/physics/interface_forces.hpp"
#include "sph/physics/kernel_correction.hpp"
#include "sph/physics/kernels.hpp"
#include "sph/physics/particle_shifting.hpp"
#include "sph/physics/particle_state.hpp"
#include "sph/physics/phase_table.hpp"
#include "sph/physics/surface_tension.hpp"

#include <functional>
#include <variant>
#include <vector>

namespace intusph {

template <int Dim, class Real = double> class RatePipeline {
public:
  using State = ParticleState<Dim, Real>;
  using Kernel = std::variant<kernels::Wendland<Dim, Real>, kernels::CubicSpline<Dim, Real>,
                              kernels::Quadratic<Dim, Real>, kernels::Gaussian<Dim, Real>>;

  // materials: sigma(T) of a thermal run (may be null: every sigma constant).
  RatePipeline(const Params& prm, const PhaseTable& phases,
               const MaterialInputs* materials = nullptr)
      : prm_(prm), phases_(phases),
        kernel_(kernels::with_kernel<Dim, Real>(prm.kernel, prm.h,
                                                [](const auto& k) { return Kernel(k); })) {
    for (std::size_t k = 0; k < prm.surface_tension.size(); ++k) {
      const auto& pair = prm.surface_tension[k];
      const bool varies = materials && !materials->sigma[k].is_constant();
      if (pair.sigma > 0 || varies)
        tension_.push_back(
            {pair.phase_a, pair.phase_b, pair.sigma, varies ? &materials->sigma[k] : nullptr});
    }
    std::visit([this](const auto& k) { this->template choose<std::decay_t<decltype(k)>>(); },
               kernel_);
  }

  // The optional fields the run's passes use (the state allocates only those): the kernel
  // correction matrix, the surface stress, and the XSPH sum only where it moves particles.
  static typename State::Optional fields_used(const Params& prm) {
    typename State::Optional used;
    used.correction = prm.kernel_gradient_correction;
    used.surface_stress = false;
    for (const auto& pair : prm.surface_tension)
      used.surface_stress = used.surface_stress || pair.sigma > 0;
    used.xsph = prm.xsph_epsilon != 0;
    used.thermal = prm.thermal.enabled;
    for (const auto& ph : prm.phases)
      used.varying_viscosity = used.varying_viscosity || !ph.viscosity_table.empty();
    used.surface_detection = prm.thermal.enabled && prm.thermal.surface.enabled;
    used.conversion = prm.bubble_gas.enabled && !prm.bubble_gas.tga_table.empty();
    return used;
  }

  // Explicit conduction inside the rates pass (null: none); the driver owns the constants.
  void set_conduction(const ConductionConstants<Real>* conduction) { conduction_ = conduction; }
  // Whether the next evaluation also sums conduction's geometric terms (its renormalisation,
  // the divergence of position: heat_conduction.hpp).
  void set_conduction_geometry(bool due) { conduction_geometry_ = due; }
  bool with_xsph() const { return fields_used(prm_).xsph; }

  using Exchange = DomainExchange<Dim, Real>;

  // One force evaluation: rates (acc, drho, xsph, visc_rate) at the state's positions.
  RateSummary evaluate(State& s, CellList<Dim>& cells, Exchange* halo = nullptr) const {
    rebuild(s, cells, halo);
    RateSummary rates = (this->*evaluate_)(s, cells, halo);
    if (halo) {
      halo->end(s);
      rates = {};
      for (std::size_t i = 0; i < s.size(); ++i) {
        if (s.kind[i] == kInactive) continue;
        rates.max_visc_rate = std::max(rates.max_visc_rate, double(s.visc_rate[i]));
        rates.pair_count += s.neighbour_count[i];
      }
    }
    return rates;
  }

  // Particle shifting (5.66-5.70), between steps, on the state a step produced.
  void shift(State& s, CellList<Dim>& cells, double dt, ShiftingScratch& scratch,
             Exchange* halo = nullptr) const {
    rebuild(s, cells, halo);
    std::function<void(std::vector<double>&)> refresh;
    if (halo) refresh = [halo](std::vector<double>& c) { halo->refresh(c); };
    std::visit(
        [&](const auto& kernel) {
          shift_particles<Dim>(s, cells, kernel, phases_, prm_.shifting, dt, scratch,
                               free_surface_threshold(Dim, prm_.free_surface_threshold), refresh);
        },
        kernel_);
    if (halo) halo->end(s);
  }

  void filter_density(State& s, CellList<Dim>& cells, std::vector<double>& scratch,
                      Exchange* halo = nullptr) const {
    rebuild(s, cells, halo);
    std::visit(
        [&](const auto& kernel) {
          density_filter<Dim>(s, cells, kernel, phases_, prm_.density_filter.type, scratch);
        },
        kernel_);
    if (halo) halo->end(s);
  }

  // 5.71 for output, on a fresh cell list (with the halo, and the ghosts' entries dropped
  // from `out` with them).
  void divergence_of_position(State& s, CellList<Dim>& cells, std::vector<double>& out,
                              Exchange* halo = nullptr) const {
    rebuild(s, cells, halo);
    std::visit(
        [&](const auto& kernel) { intusph::divergence_of_position<Dim>(s, cells, kernel, out); },
        kernel_);
    if (halo) halo->end(s, out);
  }

  template <class F> decltype(auto) visit_kernel(F&& f) const {
    return std::visit(std::forward<F>(f), kernel_);
  }

private:
  using Evaluate = RateSummary (RatePipeline::*)(State&, const CellList<Dim>&, Exchange*) const;

  // The cell list for a pass; with a halo, the ghosts come in first.
  static void rebuild(State& s, CellList<Dim>& cells, Exchange* halo) {
    if (halo) halo->begin(s, cells);
    cells.rebuild(s);
    if (halo) halo->after_rebuild(s, cells);
  }

  // Summation densities use the multiphase form of the rates (its drho is then discarded).
  template <class K> void choose() {
    const bool standard = prm_.continuity == ContinuityForm::Standard;
    // With the implicit viscous step the rates carry no viscous term: the artificial form
    // with every alpha 0 (laminar phases have none) leaves the explicit forces only.
    if (prm_.phases.front().viscosity_model == ViscosityModel::Artificial ||
        prm_.implicit_viscosity.enabled)
      standard ? choose<K, ViscosityModel::Artificial, ContinuityForm::Standard>()
               : choose<K, ViscosityModel::Artificial, ContinuityForm::Multiphase>();
    else
      standard ? choose<K, ViscosityModel::Laminar, ContinuityForm::Standard>()
               : choose<K, ViscosityModel::Laminar, ContinuityForm::Multiphase>();
  }
  template <class K, ViscosityModel V, ContinuityForm C> void choose() {
    evaluate_ = prm_.kernel_gradient_correction ? &RatePipeline::evaluate_with<K, V, C, true>
                                                : &RatePipeline::evaluate_with<K, V, C, false>;
  }

  template <class K, ViscosityModel V, ContinuityForm C, bool Corrected>
  RateSummary evaluate_with(State& s, const CellList<Dim>& cells, Exchange* halo) const {
    const K& kernel = std::get<K>(kernel_);
    const bool summation = prm_.continuity == ContinuityForm::Summation;
    const bool distributed = halo != nullptr;
    if (summation) {
      density_summation<Dim>(s, cells, kernel, phases_);
      if (distributed) halo->refresh(s.rho, s.p, s.cs);
    }
    if (Corrected) {
      compute_gradient_correction<Dim>(s, cells, kernel);
      if (distributed) halo->refresh_each(s.correction);
    }
    if (!tension_.empty()) {
      compute_surface_stress<Dim>(s, cells, kernel, tension_, prm_.surface_tension_wu);
      if (distributed) {
        halo->refresh_each(s.surface_stress);
        halo->refresh(s.on_interface);
      }
    }
    // The interface terms: in the rates pass's sweep where it is pair-once, a pass of their
    // own after it with kernel correction.
    const bool interface = !tension_.empty() || prm_.no_penetration_xi > 0;
    const bool in_rates_sweep = interface && !Corrected;
    InterfaceSweep<Dim, Real> sweep;
    if (in_rates_sweep) sweep = begin_interface_sweep(s, cells, prm_.no_penetration_xi);
    const RateSummary rates = compute_rates<Dim, K, V, C, Corrected>(
        s, cells, kernel, phases_, with_xsph(), conduction_, conduction_geometry_,
        in_rates_sweep ? &sweep : nullptr);
    if (in_rates_sweep) finish_interface_sweep(s, sweep);
    if (interface && Corrected)
      add_interface_forces<Dim, K, Corrected>(s, cells, kernel, prm_.no_penetration_xi,
                                              rates_scan_positions<Dim, Real>(s));
    if (summation)
      for (std::size_t i = 0; i < s.size(); ++i)
        if (s.kind[i] == kFluid) s.drho[i] = 0.0; // density is summed, not integrated
    return rates;
  }

  const Params& prm_;
  const PhaseTable& phases_;
  Kernel kernel_;
  std::vector<SurfaceTensionTerm> tension_;
  const ConductionConstants<Real>* conduction_ = nullptr;
  bool conduction_geometry_ = false;
  Evaluate evaluate_ = nullptr;
};

} // namespace intusph
