// Continuum correlations and bounds for the effective conductivity of a dry packed bed, reported beside
// the network's k_eff. Pure functions; SI units; porosity is the void fraction.
#pragma once

#include <optional>

namespace tpdnet::correlations {

// Hashin & Shtrikman, J. Appl. Phys. 33 (1962) 3125, eq. for two isotropic phases (the same as
// Maxwell's formula with the fluid, or the solid, as the continuous phase):
//   lower = k_f + (1 - e) / (1/(k_s - k_f) + e/(3 k_f)),  upper = k_s + e / (1/(k_f - k_s) + (1 - e)/(3 k_s)).
// For k_s >= k_f. With k_f = 0 the lower bound is 0.
double hashin_shtrikman_lower_W_per_mK(double k_s, double k_f, double porosity);
double hashin_shtrikman_upper_W_per_mK(double k_s, double k_f, double porosity);

// Zehner-Bauer-Schluender model of the stagnant bed without radiation, in the form of the VDI Heat Atlas
// (2nd ed., 2010, ch. D6.3, "Thermal conductivity of packed beds", Tsotsas), with the Smoluchowski
// correction k_G = 1 / (1 + l/d) and the flattening coefficient phi:
//   k_bed/k_f = (1 - sqrt(1-e)) e / (e - 1 + 1/k_G) + sqrt(1-e) (phi k_p + (1 - phi) k_c),
//   k_c = 2/N [ B (k_p - 1) / (N^2 k_G k_p) ln( k_p / (B (k_G + (1 - k_G) k_p)) ) - (B + 1)/2 - (B - 1)/(N k_G) ],
//   N = (1/k_G)(1 - B k_G / k_p) - B (1/k_G - 1),  B = C_f ((1 - e)/e)^(10/9),  k_p = k_s / k_f.
struct ZbsInputs {
  double solid_W_per_mK = 0.0;
  double fluid_W_per_mK = 0.0;  // continuum gas conductivity; 0 with vacuum
  double porosity = 0.4;
  double particle_diameter_m = 0.0;
  double smoluchowski_length_m = 0.0;  // l; 0 for a continuum gas (k_G = 1); ignored in vacuum
  double shape_factor = 1.25;          // C_f, spheres (Zehner & Schluender 1970)
  double flattening = 0.0077;          // phi, the contact-flattening area fraction quoted for spheres
};
double zbs_W_per_mK(const ZbsInputs& in);

// VDI Heat Atlas D6.3 modified mean free path of the Smoluchowski effect:
//   l = 2 (2 - a)/a sqrt(2 pi R T / M) k_g / (P (2 c_p - R/M)),  R = 8.314462618 J/(mol K).
double smoluchowski_length_m(double accommodation, double temperature_K, double pressure_Pa,
                             double molar_mass_kg_per_mol, double gas_W_per_mK, double heat_capacity_J_per_kgK);

// Hadley, Int. J. Heat Mass Transfer 29 (1986) 909, as given in Kaviany, Principles of Heat Transfer in
// Porous Media (and MODELS.md section 6), alpha = k_s/k_f:
//   f0 = 0.8 + 0.1 e;  log10 a0 = -4.898 e (e < 0.0827), -0.405 - 3.154 (e - 0.0827) (e < 0.298),
//   -1.084 - 6.778 (e - 0.298) (e < 0.580);
//   k/k_f = (1 - a0) [e f0 + alpha (1 - e f0)] / [1 - e (1 - f0) + alpha e (1 - f0)]
//         + a0 [2 alpha^2 (1 - e) + (1 + 2 e) alpha] / [(2 + e) alpha + 1 - e].
// No fit outside 0 <= e < 0.58: returns nullopt there (never extrapolated). Needs k_f > 0.
inline constexpr double hadley_max_porosity = 0.58;
std::optional<double> hadley_W_per_mK(double k_s, double k_f, double porosity);

// Masamune & Smith, Ind. Eng. Chem. Fundam. 2 (1963) 136, as the seed's eq. 21 writes it:
//   k = alpha e k_g + (1 - alpha e)(1 - delta) / (f/k_g* + (1 - f)/k_s) + (1 - alpha e) delta k_s,
// with the series path read as gas film then solid (k_s in the second denominator term; the seed prints
// k_g there, which would make the film ratio f drop out in the continuum limit). delta follows from the
// vacuum conductivity: k_vac = (1 - alpha e) delta k_s.
struct MasamuneSmithInputs {
  double alpha = 0.0;       // fraction of the void that conducts as pure gas
  double film_ratio = 0.0;  // f: gas-film share of the series path length
  double porosity = 0.4;
  double solid_W_per_mK = 0.0;
  double gas_W_per_mK = 0.0;           // k_g, continuum
  double rarefied_gas_W_per_mK = 0.0;  // k_g*, at the scene's pressure
  double vacuum_keff_W_per_mK = 0.0;   // fixes delta
};
double masamune_smith_delta(const MasamuneSmithInputs& in);
double masamune_smith_W_per_mK(const MasamuneSmithInputs& in);

}  // namespace tpdnet::correlations
