// Hertz contact of two elastic spheres (Johnson, Contact Mechanics, 1985/1987, section 4.2; the seed's
// ref. [13]) and Mindlin's tangential stiffness (section 7.2): the one Hertz of the project, used by the
// conductance network and the DEM alike. SI units. Valid for small overlaps delta << R* and frictionless normal
// loading.
#pragma once

#include <string>
#include <string_view>

namespace tpdnet {

// Which radius enters a = (3 F R / (4 E*))^(1/3): textbook Hertz uses R* = r_i r_j / (r_i + r_j); the
// seed's wording ("r* is the geometric mean of the particle radii") gives sqrt(r_i r_j).
enum class HertzRadius { textbook, geometric_mean };
HertzRadius hertz_radius_from_string(std::string_view name);  // "textbook" | "geometric-mean"
std::string to_string(HertzRadius choice);

namespace hertz {

// R* = r_i r_j / (r_i + r_j)  (r/2 for equal spheres)
double effective_radius_m(double r_i_m, double r_j_m);
// The radius the chosen convention puts into the contact-radius law.
double contact_law_radius_m(HertzRadius choice, double r_i_m, double r_j_m);
// 1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j
double effective_modulus_Pa(double E_i_Pa, double nu_i, double E_j_Pa, double nu_j);
// a = (3 F R / (4 E*))^(1/3)
double contact_radius_m(double force_N, double radius_m, double effective_modulus_Pa);
// 1/G* = (2 - nu_i)/G_i + (2 - nu_j)/G_j with G = E / (2 (1 + nu))  (Mindlin; Johnson section 7.2)
double effective_shear_modulus_Pa(double E_i_Pa, double nu_i, double E_j_Pa, double nu_j);
// The normal contact at overlap delta > 0: a = sqrt(R delta), F = (4/3) E* a delta, dF/ddelta = 2 E* a.
struct NormalContact {
  double contact_radius_m = 0.0;
  double force_N = 0.0;
  double stiffness_N_per_m = 0.0;
};
NormalContact normal_contact(double overlap_m, double radius_m, double effective_modulus_Pa);
// Mindlin's tangential stiffness of a sticking contact of radius a: 8 G* a.
double tangential_stiffness_N_per_m(double contact_radius_m, double effective_shear_modulus_Pa);
// F = (4/3) E* sqrt(R) delta^(3/2); zero for delta <= 0
double force_from_overlap_N(double overlap_m, double radius_m, double effective_modulus_Pa);
// delta = (3 F / (4 E* sqrt(R)))^(2/3), the inverse of force_from_overlap_N
double overlap_from_force_m(double force_N, double radius_m, double effective_modulus_Pa);
// delta = a^2 / R
double overlap_from_contact_radius_m(double contact_radius_m, double radius_m);

}  // namespace hertz
}  // namespace tpdnet
