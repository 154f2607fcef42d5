// The uniform medium on a bed's radical tessellation (see uniform_medium.hpp): one tube integral per face,
// then the bed's own network, solve and k_eff formula.
#include "tpdnet/run/uniform_medium.hpp"

#include <optional>

#include "solvers/solver_rule.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/network/bed_network.hpp"
#include "tpdnet/network/conductance.hpp"
#include "tpdnet/network/keff.hpp"
#include "tpdnet/physics/conduction_formulas.hpp"
#include "tpdnet/solvers/steady.hpp"
#include "tpdnet/tessellation/face_pairs.hpp"

namespace tpdnet {

double uniform_medium_ratio(const Packing& packing, const std::vector<Contact>& contacts, const BoundarySpec& spec,
                            const BoundaryAssignment& boundary, KnownFaces known) {
  const char* place = "[boundary] normalize";
  if (bed_dimension(packing) != 3)
    throw Error(place,
                "needs a 3-D bed: the uniform medium is solved on the bed's radical tessellation, and this "
                "bed is one particle deep");
  std::optional<tessellation::FacePairs> found;
  if (!known.faces || !known.apart) {
    found = tessellation::face_pairs(packing, contacts, tessellation::bed_region(packing));
    known = {&found->apart, &found->faces};
  }
  std::vector<Contact> pairs = contacts;
  pairs.insert(pairs.end(), known.apart->begin(), known.apart->end());
  if (known.faces->size() != pairs.size())
    throw InternalError("uniform medium", "the faces do not match the pairs one to one");
  // A periodic cell's pinned particle is no set: there every particle is free.
  const bool sets = boundary.periodic_axis < 0;
  auto held = [&](int i) { return sets && boundary.role[static_cast<std::size_t>(i)] != NodeRole::free; };
  constexpr double k_W_per_mK = 1.0;
  ContactConductances conductances;
  conductances.per_contact.resize(pairs.size());
  conductances.contact_radius_m.assign(pairs.size(), 0.0);
  const auto count = static_cast<std::ptrdiff_t>(pairs.size());
#pragma omp parallel for schedule(dynamic, 256)
  for (std::ptrdiff_t n = 0; n < count; ++n) {
    const auto k = static_cast<std::size_t>(n);
    const Contact& c = pairs[k];
    const FaceShape& face = (*known.faces)[k];
    if (!(face.area_m2 > 0.0)) continue;
    const Particle& pi = packing.particles[static_cast<std::size_t>(c.i)];
    const Particle& pj = packing.particles[static_cast<std::size_t>(c.j)];
    // The tubes with no spreading and no spot: k A / d between free spheres (the excess vanishes), a held
    // sphere's solid conducting as tpdnet resolve's isothermal sets do.
    const double ki = held(c.i) ? held_solid_factor * k_W_per_mK : k_W_per_mK;
    const double kj = held(c.j) ? held_solid_factor * k_W_per_mK : k_W_per_mK;
    const conduction::FaceTubes t =
        conduction::face_tubes_W_per_K(face, pi.radius_m, pj.radius_m, c.distance_m, 0.0, ki, kj, k_W_per_mK, 0.0);
    conductances.per_contact[k].gas_W_per_K = t.uniform_W_per_K + t.excess_W_per_K;
  }
  // The solids give the nodes' capacities only, which a steady solve does not use.
  const Solid medium{"uniform medium", "", 1.0, 0.3, 1.0, k_W_per_mK, 1.0, 0.0, {}};
  const std::vector<const Solid*> solids(std::max<std::size_t>(1, packing.material_names.size()), &medium);
  const Network network = build_network(packing, solids, pairs, conductances, boundary, spec.hot_K, spec.cold_K);
  const SolverChoice choice = choose_steady_solver("auto", 3, network.free_count(), 1);
  const SteadySolution solution = solve_steady(network, choice.solver);
  if (!solution.ok()) throw Error(place, "the uniform medium's solve failed: " + solution.message);
  const KeffResult keff = compute_keff(packing, network, solution.rise_K, spec, boundary, 3);
  return keff.k_eff_W_per_mK / k_W_per_mK;
}

}  // namespace tpdnet
