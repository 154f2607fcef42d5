// Contact conductances from Hertz contact radii and the chosen models.
#include "tpdnet/conductance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "format.hpp"
#include "tpdnet/error.hpp"

namespace tpdnet {

ContactConductances compute_conductances(const Packing& packing, const std::vector<const Solid*>& solids,
                                         const std::vector<Contact>& contacts, const ConductanceOptions& options) {
  ContactConductances out;
  out.per_contact.resize(contacts.size());
  out.contact_radius_m.resize(contacts.size());
  auto name = [&](const Contact& c) {
    auto row = [&](int i) { return options.input_row ? (*options.input_row)[static_cast<std::size_t>(i)] : i; };
    return "contact of particles " + std::to_string(row(c.i)) + " and " + std::to_string(row(c.j)) + " (0-based input rows)";
  };
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const Contact& c = contacts[k];
    const Particle& pi = packing.particles[static_cast<std::size_t>(c.i)];
    const Particle& pj = packing.particles[static_cast<std::size_t>(c.j)];
    const Solid& si = *solids[static_cast<std::size_t>(pi.material)];
    const Solid& sj = *solids[static_cast<std::size_t>(pj.material)];
    const double E = hertz::effective_modulus_Pa(si.youngs_modulus_Pa, si.poisson_ratio, sj.youngs_modulus_Pa,
                                                 sj.poisson_ratio);
    const double R = hertz::contact_law_radius_m(options.hertz_radius, pi.radius_m, pj.radius_m);
    const double a = hertz::contact_radius_m(c.force_N, R, E);
    const double k_s = contact::pair_conductivity_W_per_mK(si.conductivity_W_per_mK, sj.conductivity_W_per_mK);
    const double r = std::min(pi.radius_m, pj.radius_m);
    EdgeConductance& H = out.per_contact[k];
    out.contact_radius_m[k] = a;
    H.contact_W_per_K = contact::conductance_W_per_K(options.contact_model, k_s, a);
    if (!(a < r))
      throw Error(name(c), "Hertz contact radius " + detail::format_number(a, "%g") + " m under " +
                               detail::format_number(c.force_N, "%g") +
                               " N is not smaller than the particle radius: the load is far past Hertz's small-strain range");

    if (options.liquid) {
      liquid::BridgeGeometry g;
      try {
        g = liquid::bridge_geometry(r, a, options.liquid->filling_angle_rad);
      } catch (const Error& e) {
        throw Error(name(c), e.what());
      }
      H.liquid_W_per_K = options.liquid->conductivity_W_per_mK * g.liquid_area_m2 / g.liquid_length_m;
      if (options.gas) {
        const double k_star =
            gas::rarefied_conductivity_W_per_mK(options.gas->conductivity_W_per_mK, options.gas->jump_distance_m,
                                                g.gas_length_m);
        H.gas_W_per_K = k_star * g.gas_area_m2 / g.gas_length_m;
      }
    } else if (options.gas) {
      H.gas_W_per_K = gas::dry_conductance_W_per_K(options.gas->model, r, a, options.gas->conductivity_W_per_mK,
                                                   options.gas->jump_distance_m);
    }
    // Bi = H_t / (pi k_s r): the seed's 2a/(pi r) for the solid term alone (H_c = 2 k_s a), extended to the
    // whole contact conductance, since the decoupling of contacts needs H_t small against the particle's
    // own conductance ~ k_s r whatever carries the heat.
    out.max_biot = std::max(out.max_biot, H.total_W_per_K() / (std::numbers::pi * k_s * r));
  }
  return out;
}

}  // namespace tpdnet
