// The seed's stagnant-gas geometry and the rarefied gas.
#include "tpdnet/physics/gas_models.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "tpdnet/base/error.hpp"

namespace tpdnet {

KennardForm kennard_form_from_string(std::string_view name) {
  if (name == "kennard") return KennardForm::kennard;
  if (name == "as-printed") return KennardForm::as_printed;
  throw Error("kennard \"" + std::string(name) + "\"", "unknown form (known: kennard, as-printed)");
}

std::string to_string(KennardForm form) { return form == KennardForm::kennard ? "kennard" : "as-printed"; }

namespace gas {

double mean_free_path_m(double temperature_K, double pressure_Pa, double molecular_diameter_m) {
  if (pressure_Pa <= 0.0) return std::numeric_limits<double>::infinity();
  return boltzmann_J_per_K * temperature_K /
         (std::numbers::sqrt2 * std::numbers::pi * molecular_diameter_m * molecular_diameter_m * pressure_Pa);
}

double temperature_jump_distance_m(KennardForm form, double a1, double a2, double gamma, double prandtl, double mfp_m) {
  const double walls = (2.0 - a1) / a1 + (2.0 - a2) / a2;
  const double gamma_factor = form == KennardForm::kennard ? 2.0 * gamma / (gamma + 1.0) : gamma / (gamma + 1.0);
  return walls * gamma_factor * mfp_m / prandtl;
}

double rarefied_conductivity_W_per_mK(double k_W_per_mK, double jump_distance_m, double length_m) {
  if (std::isinf(jump_distance_m)) return 0.0;
  return k_W_per_mK / (1.0 + jump_distance_m / length_m);
}

double dry_gas_area_m2(double r, double a) {
  const double s = a / r;
  return 2.0 * std::numbers::pi * r * r * (1.0 - 0.5 * s * s);
}

double dry_gas_length_m(double r, double a) { return r * r * (1.0 - std::numbers::pi / 4.0) / (r - a); }

double dry_conductance_W_per_K(double r, double a, double k_W_per_mK, double jump_distance_m) {
  const double l = dry_gas_length_m(r, a);
  return rarefied_conductivity_W_per_mK(k_W_per_mK, jump_distance_m, l) * dry_gas_area_m2(r, a) / l;
}

}  // namespace gas
}  // namespace tpdnet
