// Pair conductances from Hertz contact radii and the scene's conduction model.
#include "tpdnet/network/conductance.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <memory>
#include <numbers>
#include <optional>
#include <string>

#include "base/format.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet {

ContactConductances compute_conductances(const Packing& packing, const std::vector<const Solid*>& solids,
                                         const std::vector<Contact>& pairs, const ConductanceOptions& options) {
  if (!options.model) throw Error("conductances", "no conduction model was chosen");
  const ConductionModel& model = *options.model;
  ContactConductances out;
  out.per_contact.resize(pairs.size());
  out.contact_radius_m.resize(pairs.size());
  auto name = [&](const Contact& c) {
    auto row = [&](int i) { return options.input_row ? (*options.input_row)[static_cast<std::size_t>(i)] : i; };
    return "contact of particles " + std::to_string(row(c.i)) + " and " + std::to_string(row(c.j)) +
           " (0-based input rows)";
  };
  const GasPath* gas = options.gas ? &*options.gas : nullptr;
  const bool faces_per_pair = options.faces && options.faces->size() == pairs.size();
  if (gas && model.info().uses_faces && !faces_per_pair)
    throw InternalError("conductances", "the " + model.info().name + " model needs one face per pair");
  const bool nodes_per_pair = faces_per_pair && options.face_nodes && options.face_nodes->size() == pairs.size();
  const bool columns_per_pair = nodes_per_pair && options.face_columns && options.face_columns->size() == pairs.size();
  const bool known_radii = options.contact_radius_m && options.contact_radius_m->size() == pairs.size();
  // The last Hertz radius and what it came from: a lattice or a monodisperse bed under one force repeats
  // them contact after contact, and the cube root was the loop's largest cost there (same value, bit for bit).
  struct {
    const Solid* si = nullptr;
    const Solid* sj = nullptr;
    double r_i_m = 0.0, r_j_m = 0.0, force_N = 0.0, a_m = 0.0;
  } last;
  struct PairOf {
    const Particle& pi;
    const Particle& pj;
    const Solid& si;
    const Solid& sj;
  };
  auto pair_of = [&](const Contact& c) {
    const Particle& pi = packing.particles[static_cast<std::size_t>(c.i)];
    const Particle& pj = packing.particles[static_cast<std::size_t>(c.j)];
    return PairOf{pi, pj, *solids[static_cast<std::size_t>(pi.material)],
                  *solids[static_cast<std::size_t>(pj.material)]};
  };
  // 1. Contact radii, in order (the repeat cache above is sequential; the cube root is cheap beside step 2).
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const Contact& c = pairs[k];
    const bool touching = k < options.touching_pairs;
    const auto [pi, pj, si, sj] = pair_of(c);
    double a = 0.0;
    if (known_radii) {
      a = (*options.contact_radius_m)[k];
    } else if (touching && &si == last.si && &sj == last.sj && pi.radius_m == last.r_i_m && pj.radius_m == last.r_j_m &&
               c.force_N == last.force_N) {
      a = last.a_m;
    } else if (touching) {
      const double E =
          hertz::effective_modulus_Pa(si.youngs_modulus_Pa, si.poisson_ratio, sj.youngs_modulus_Pa, sj.poisson_ratio);
      const double R = hertz::contact_law_radius_m(options.hertz_radius, pi.radius_m, pj.radius_m);
      a = hertz::contact_radius_m(c.force_N, R, E);
      last = {&si, &sj, pi.radius_m, pj.radius_m, c.force_N, a};
    }
    const double r = std::min(pi.radius_m, pj.radius_m);
    if (!(a < r))
      throw Error(name(c),
                  "Hertz contact radius " + detail::format_number(a, "%g") + " m under " +
                      detail::format_number(c.force_N, "%g") +
                      " N is not smaller than the particle radius: the load is far past Hertz's small-strain range");
    out.contact_radius_m[k] = a;
  }
  // 2. The model's conductances, pair by pair and independent of each other: in parallel (the face models
  // cost microseconds a pair). The first failing pair's error in pair order is the one reported, whatever
  // the team size.
  const bool hold_sets = options.held && model.info().uses_faces;
  const auto count = static_cast<std::ptrdiff_t>(pairs.size());
  std::ptrdiff_t failed_at = count;
  std::exception_ptr failure;  // an Error is reported with the pair's name, anything else as it was thrown
  std::string failure_message;
#pragma omp parallel for schedule(dynamic, 256)
  for (std::ptrdiff_t n = 0; n < count; ++n) {
    const auto k = static_cast<std::size_t>(n);
    const Contact& c = pairs[k];
    const bool touching = k < options.touching_pairs;
    const auto [pi, pj, si, sj] = pair_of(c);
    const PairGeometry geometry{pi.radius_m,
                                pj.radius_m,
                                c.distance_m,
                                out.contact_radius_m[k],
                                faces_per_pair ? &(*options.faces)[k] : nullptr,
                                nodes_per_pair ? &(*options.face_nodes)[k] : nullptr,
                                columns_per_pair ? &(*options.face_columns)[k] : nullptr};
    const PairSolids pair_solids{si.conductivity_W_per_mK, sj.conductivity_W_per_mK};
    PairSolids tube_solids = pair_solids;
    if (hold_sets) {
      if ((*options.held)[static_cast<std::size_t>(c.i)]) tube_solids.conductivity_i_W_per_mK *= held_solid_factor;
      if ((*options.held)[static_cast<std::size_t>(c.j)]) tube_solids.conductivity_j_W_per_mK *= held_solid_factor;
    }
    EdgeConductance& H = out.per_contact[k];
    try {
      // A held (isothermal) sphere adds no resistance of its own to a face model's contact either.
      if (touching) H.contact_W_per_K = model.solid_W_per_K(geometry, tube_solids);
      if (gas || (touching && options.liquid)) {
        const LiquidPath* liquid = touching && options.liquid ? &*options.liquid : nullptr;
        FluidConductance f = model.fluid_W_per_K(geometry, tube_solids, gas, liquid, options.bed);
        if (options.interior == InteriorModel::cylinder) {
          // The gas and the liquid leave the particle through the same interior: the cylinders are in series
          // with their sum, which is then shared in proportion.
          const double fluid = f.gas_W_per_K + f.liquid_W_per_K;
          const double series =
              in_series_W_per_K(fluid, interior_cylinder_W_per_K(si.conductivity_W_per_mK, pi.radius_m, pj.radius_m),
                                interior_cylinder_W_per_K(sj.conductivity_W_per_mK, pj.radius_m, pi.radius_m));
          const double scale = fluid > 0.0 ? series / fluid : 0.0;
          f.gas_W_per_K *= scale;
          f.liquid_W_per_K *= scale;
        }
        H.gas_W_per_K = f.gas_W_per_K;
        H.liquid_W_per_K = f.liquid_W_per_K;
      }
    } catch (const Error& e) {
#pragma omp critical(tpdnet_conductance_failure)
      if (n < failed_at) failed_at = n, failure = nullptr, failure_message = e.what();
    } catch (...) {
#pragma omp critical(tpdnet_conductance_failure)
      if (n < failed_at) failed_at = n, failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
  if (failed_at < count) throw Error(name(pairs[static_cast<std::size_t>(failed_at)]), failure_message);
  // 3. Bi = H_t / (pi k_s r): the seed's 2a/(pi r) for the solid term alone (H_c = 2 k_s a), extended to the
  // whole contact conductance, since the decoupling of contacts needs H_t small against the particle's
  // own conductance ~ k_s r whatever carries the heat.
  // The largest ratio is kept as its numerator and denominator (compared by cross-multiplying, both
  // positive): one division at the end instead of one per pair, which was half the loop's time.
  // Pairs with a held particle are left out: its solid is isothermal by construction (a face model's
  // tubes conduct 1e6 times better there), so their ratio says nothing of the decoupling of free contacts.
  double max_biot_num = 0.0, max_biot_den = 1.0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (options.held && ((*options.held)[static_cast<std::size_t>(pairs[k].i)] ||
                         (*options.held)[static_cast<std::size_t>(pairs[k].j)]))
      continue;
    const auto [pi, pj, si, sj] = pair_of(pairs[k]);
    const PairSolids pair_solids{si.conductivity_W_per_mK, sj.conductivity_W_per_mK};
    const double k_s = pair_solids.pair_conductivity_W_per_mK();
    const double biot_num = out.per_contact[k].total_W_per_K(),
                 biot_den = std::numbers::pi * k_s * std::min(pi.radius_m, pj.radius_m);
    if (biot_num * max_biot_den > max_biot_num * biot_den) max_biot_num = biot_num, max_biot_den = biot_den;
  }
  out.max_biot = max_biot_num / max_biot_den;
  return out;
}

std::shared_ptr<const std::vector<conduction::FaceTubeNodes>> face_quadrature(
    const ConductionModel& model, const Packing& packing, const std::vector<Contact>& contacts,
    const std::vector<Contact>& near, const std::vector<FaceShape>& faces, std::size_t budget_bytes) {
  if (faces.size() != contacts.size() + near.size()) throw InternalError("face_quadrature", "one face per pair");
  auto out = std::make_shared<std::vector<conduction::FaceTubeNodes>>(faces.size());
  const auto count = static_cast<std::ptrdiff_t>(faces.size());
  std::atomic<std::size_t> bytes{0};  // all threads' together: the first to pass the budget stops them all
  std::atomic<bool> kept{false};
#pragma omp parallel for schedule(dynamic, 256)
  for (std::ptrdiff_t n = 0; n < count; ++n) {
    if (bytes.load(std::memory_order_relaxed) > budget_bytes) continue;  // the whole is dropped below
    const auto k = static_cast<std::size_t>(n);
    const Contact& c = k < contacts.size() ? contacts[k] : near[k - contacts.size()];
    const PairGeometry pair{packing.particles[static_cast<std::size_t>(c.i)].radius_m,
                            packing.particles[static_cast<std::size_t>(c.j)].radius_m, c.distance_m, 0.0, &faces[k]};
    if (std::optional<conduction::FaceTubeNodes> nodes = model.pair_quadrature(pair)) {
      bytes.fetch_add(nodes->bytes(), std::memory_order_relaxed);
      (*out)[k] = std::move(*nodes);
      kept.store(true, std::memory_order_relaxed);
    }
  }
  if (!kept.load() || bytes.load() > budget_bytes) return nullptr;
  return out;
}

}  // namespace tpdnet
