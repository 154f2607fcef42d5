// The stagnant gas around a contact as the seed models it (section 2.3, eqs. 8-13): mean free path,
// Kennard's temperature jump, the rarefied conductivity and the averaged lens. Pure functions; SI units.
#pragma once

#include <string>
#include <string_view>

namespace tpdnet {

// Temperature-jump distance M. Kennard's form (E. H. Kennard, Kinetic Theory of Gases, McGraw-Hill 1938; the seed's
// ref. [18]):
//   M = [(2 - a1)/a1 + (2 - a2)/a2] (2 gamma / (gamma + 1)) Lambda / Pr;
// the seed's eq. 12 prints gamma / (gamma + 1) ("as-printed"), half of Kennard's value.
enum class KennardForm { kennard, as_printed };
KennardForm kennard_form_from_string(std::string_view name);  // "kennard" | "as-printed"
std::string to_string(KennardForm form);

namespace gas {

inline constexpr double boltzmann_J_per_K = 1.380649e-23;  // exact (SI 2019)

// Lambda = k_B T / (sqrt 2 pi d^2 P)  (seed eq. 13); infinite at P = 0.
double mean_free_path_m(double temperature_K, double pressure_Pa, double molecular_diameter_m);

double temperature_jump_distance_m(KennardForm form, double accommodation_1, double accommodation_2,
                                   double heat_capacity_ratio, double prandtl, double mean_free_path_m);

// k_g* = k_g / (1 + M / l)  (seed eq. 11)
double rarefied_conductivity_W_per_mK(double conductivity_W_per_mK, double jump_distance_m, double length_m);

// A dry contact of spheres of radius r with contact radius a (seed eqs. 8-9):
//   A_g = 2 pi r^2 [1 - (a/r)^2 / 2],  l_g = r^2 (1 - pi/4) / (r - a).  Valid for 0 <= a < r.
double dry_gas_area_m2(double radius_m, double contact_radius_m);
double dry_gas_length_m(double radius_m, double contact_radius_m);

// H_g = k_g* A_g / l_g of a dry contact (the vargas2002 model's gas path).
double dry_conductance_W_per_K(double radius_m, double contact_radius_m, double conductivity_W_per_mK,
                               double jump_distance_m);

}  // namespace gas
}  // namespace tpdnet
