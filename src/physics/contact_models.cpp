// Solid contact helpers.
#include "tpdnet/physics/contact_models.hpp"

#include <numbers>

namespace tpdnet {

namespace contact {

double pair_conductivity_W_per_mK(double k_i_W_per_mK, double k_j_W_per_mK) {
  return 2.0 * k_i_W_per_mK * k_j_W_per_mK / (k_i_W_per_mK + k_j_W_per_mK);
}

double biot_number(double contact_radius_m, double particle_radius_m) {
  return 2.0 * contact_radius_m / (std::numbers::pi * particle_radius_m);
}

}  // namespace contact
}  // namespace tpdnet
