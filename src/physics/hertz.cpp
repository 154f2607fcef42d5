// Hertz contact laws.
#include "tpdnet/physics/hertz.hpp"

#include <cmath>

#include "tpdnet/base/error.hpp"

namespace tpdnet {

HertzRadius hertz_radius_from_string(std::string_view name) {
  if (name == "textbook") return HertzRadius::textbook;
  if (name == "geometric-mean") return HertzRadius::geometric_mean;
  throw Error("hertz_radius \"" + std::string(name) + "\"", "unknown choice (known: textbook, geometric-mean)");
}

std::string to_string(HertzRadius choice) { return choice == HertzRadius::textbook ? "textbook" : "geometric-mean"; }

namespace hertz {

double effective_radius_m(double r_i_m, double r_j_m) { return r_i_m * r_j_m / (r_i_m + r_j_m); }

double contact_law_radius_m(HertzRadius choice, double r_i_m, double r_j_m) {
  return choice == HertzRadius::textbook ? effective_radius_m(r_i_m, r_j_m) : std::sqrt(r_i_m * r_j_m);
}

double effective_modulus_Pa(double E_i_Pa, double nu_i, double E_j_Pa, double nu_j) {
  return 1.0 / ((1.0 - nu_i * nu_i) / E_i_Pa + (1.0 - nu_j * nu_j) / E_j_Pa);
}

double contact_radius_m(double force_N, double radius_m, double effective_modulus_Pa) {
  return std::cbrt(3.0 * force_N * radius_m / (4.0 * effective_modulus_Pa));
}

double effective_shear_modulus_Pa(double E_i_Pa, double nu_i, double E_j_Pa, double nu_j) {
  const double G_i = E_i_Pa / (2.0 * (1.0 + nu_i)), G_j = E_j_Pa / (2.0 * (1.0 + nu_j));
  return 1.0 / ((2.0 - nu_i) / G_i + (2.0 - nu_j) / G_j);
}

NormalContact normal_contact(double overlap_m, double radius_m, double effective_modulus_Pa) {
  NormalContact c;
  c.contact_radius_m = std::sqrt(radius_m * overlap_m);
  c.force_N = 4.0 / 3.0 * effective_modulus_Pa * c.contact_radius_m * overlap_m;
  c.stiffness_N_per_m = 2.0 * effective_modulus_Pa * c.contact_radius_m;
  return c;
}

double tangential_stiffness_N_per_m(double contact_radius_m, double effective_shear_modulus_Pa) {
  return 8.0 * effective_shear_modulus_Pa * contact_radius_m;
}

double force_from_overlap_N(double overlap_m, double radius_m, double effective_modulus_Pa) {
  if (overlap_m <= 0.0) return 0.0;
  return normal_contact(overlap_m, radius_m, effective_modulus_Pa).force_N;
}

double overlap_from_force_m(double force_N, double radius_m, double effective_modulus_Pa) {
  return std::pow(3.0 * force_N / (4.0 * effective_modulus_Pa * std::sqrt(radius_m)), 2.0 / 3.0);
}

double overlap_from_contact_radius_m(double contact_radius_m, double radius_m) {
  return contact_radius_m * contact_radius_m / radius_m;
}

}  // namespace hertz
}  // namespace tpdnet
