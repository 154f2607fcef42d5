// The stagnant-gas term against formulas evaluated here, its limits, and the rarefied transition.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_support.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/physics/gas_models.hpp"

namespace tpdnet::test {
namespace {

// Air as data/fluids.toml holds it, restated (CRC hard-sphere diameter, Incropera Pr and gamma,
// CRC k(T) at 300 and 400 K, seed accommodation 0.95).
constexpr double air_d = 3.66e-10, air_Pr = 0.707, air_gamma = 1.40, air_acc = 0.95;
double air_k(double T) { return 0.0262 + (T - 300.0) / 100.0 * (0.0333 - 0.0262); }

std::string gas_scene(const std::string& gas, double pressure_Pa, double r, double F, const std::string& extra = "") {
  std::string s = lattice_scene("sc", "[4, 4, 5]", r, F, "z");
  return s + "[fluid]\ngas = \"" + gas + "\"\npressure_Pa = " + num(pressure_Pa) + "\n" + extra;
}

// H_g for equal spheres by seed eqs. 8-13 with Kennard's temperature jump, written out independently.
double air_gas_conductance(double r, double a, double T, double P, double gamma_factor_scale = 1.0) {
  constexpr double kB = 1.380649e-23, pi = std::numbers::pi;
  const double mfp = kB * T / (std::sqrt(2.0) * pi * air_d * air_d * P);
  const double M =
      2.0 * (2.0 - air_acc) / air_acc * (2.0 * air_gamma / (air_gamma + 1.0)) * gamma_factor_scale * mfp / air_Pr;
  const double A = 2.0 * pi * r * r * (1.0 - 0.5 * (a / r) * (a / r));
  const double l = r * r * (1.0 - pi / 4.0) / (r - a);
  return air_k(T) / (1.0 + M / l) * A / l;
}

double equal_sphere_contact_radius(double E, double nu, double r, double F) {
  return std::cbrt(3.0 * F * (r / 2.0) / (4.0 * E / (2.0 * (1.0 - nu * nu))));
}

TEST(GasConductance, SimpleCubicInAirIsHcPlusHgOverTwoR) {
  for (double P : {10.0, 1000.0, 101325.0}) {
    const double r = 3e-3, F = 3.0;
    const RunResult res = run_text(gas_scene("air", P, r, F));
    ASSERT_TRUE(res.ok());
    const double a = equal_sphere_contact_radius(ss304_E, ss304_nu, r, F);
    const double Hc = 2.0 * ss304_k * a;
    const double Hg = air_gas_conductance(r, a, 305.0, P);
    EXPECT_NEAR(res.keff.k_eff_W_per_mK / ((Hc + Hg) / (2.0 * r)), 1.0, 1e-10) << "P = " << P;
    EXPECT_NEAR(res.keff.breakdown.gas, Hg / (Hc + Hg), 1e-10);
    EXPECT_NEAR(res.keff.breakdown.contact + res.keff.breakdown.gas, 1.0, 1e-12);
  }
}

TEST(GasConductance, AsPrintedKennardHalvesTheJumpDistance) {
  const double r = 3e-3, F = 3.0, P = 100.0;
  const RunResult res = run_text(gas_scene("air", P, r, F, "kennard = \"as-printed\"\n"));
  ASSERT_TRUE(res.ok());
  const double a = equal_sphere_contact_radius(ss304_E, ss304_nu, r, F);
  const double Hg = air_gas_conductance(r, a, 305.0, P, 0.5);
  EXPECT_NEAR(res.keff.k_eff_W_per_mK / ((2.0 * ss304_k * a + Hg) / (2.0 * r)), 1.0, 1e-10);
}

TEST(GasConductance, LowPressureApproachesVacuumAndHighPressureTheContinuum) {
  const double r = 3e-3, F = 3.0;
  const RunResult vacuum = run_text(lattice_scene("sc", "[4, 4, 5]", r, F, "z"));
  const RunResult low = run_text(gas_scene("air", 1e-4, r, F));
  const RunResult lower = run_text(gas_scene("air", 1e-5, r, F));
  ASSERT_TRUE(vacuum.ok() && low.ok() && lower.ok());
  EXPECT_NEAR(lower.keff.k_eff_W_per_mK / vacuum.keff.k_eff_W_per_mK, 1.0, 1e-6);
  // Free-molecule regime: the gas term is proportional to the pressure (seed 3.1.1).
  EXPECT_NEAR(
      (low.keff.k_eff_W_per_mK - vacuum.keff.k_eff_W_per_mK) / (lower.keff.k_eff_W_per_mK - vacuum.keff.k_eff_W_per_mK),
      10.0, 1e-3);
  // At 1 GPa of an ideal gas M is negligible against l_g: k_g* -> k_g.
  const double a = equal_sphere_contact_radius(ss304_E, ss304_nu, r, F);
  const double l = r * r * (1.0 - std::numbers::pi / 4.0) / (r - a);
  const double Hg_continuum = air_k(305.0) * 2.0 * std::numbers::pi * r * r * (1.0 - 0.5 * (a / r) * (a / r)) / l;
  const RunResult high = run_text(gas_scene("air", 1e9, r, F));
  ASSERT_TRUE(high.ok());
  EXPECT_NEAR(high.keff.k_eff_W_per_mK / ((2.0 * ss304_k * a + Hg_continuum) / (2.0 * r)), 1.0, 1e-4);
}

// The pressure at which the gas term reaches half its continuum value (M = l_g), by bisection on runs.
double half_pressure_Pa(const std::string& gas) {
  const double r = 3e-3, F = 3.0;
  const double k_vac = run_text(lattice_scene("sc", "[3, 3, 4]", r, F, "z")).keff.k_eff_W_per_mK;
  const double k_cont = run_text(gas_scene(gas, 1e10, r, F)).keff.k_eff_W_per_mK;
  double lo = 1e-2, hi = 1e8;
  for (int it = 0; it < 60; ++it) {
    const double mid = std::sqrt(lo * hi);
    const double k = run_text(gas_scene(gas, mid, r, F)).keff.k_eff_W_per_mK;
    ((k - k_vac) < 0.5 * (k_cont - k_vac) ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

TEST(GasConductance, TransitionWhereMeanFreePathIsNearTheGapLength) {
  const double P_air = half_pressure_Pa("air");
  const double r = 3e-3;
  const double l_g = r * r * (1.0 - std::numbers::pi / 4.0) / r;  // a << r
  const double mfp = 1.380649e-23 * 305.0 / (std::sqrt(2.0) * std::numbers::pi * air_d * air_d * P_air);
  // M = l_g there, and M = (2 (2-a)/a) (2 gamma/(gamma+1)) Lambda / Pr = 3.65 Lambda for air: Lambda ~ l_g / 3.65.
  EXPECT_GT(mfp / l_g, 0.1);
  EXPECT_LT(mfp / l_g, 1.0);
  EXPECT_NEAR(mfp / l_g, 1.0 / (2.0 * (2.0 - air_acc) / air_acc * (2.0 * air_gamma / (air_gamma + 1.0)) / air_Pr),
              0.01);
  // Helium (small molecules, accommodation 0.3) stays rarefied to far higher pressure (seed 3.1.1).
  EXPECT_GT(half_pressure_Pa("helium"), 5.0 * P_air);
}

TEST(GasConductance, VacuumComputesNoGasTerm) {
  const RunResult res = run_text(lattice_scene("sc", "[3, 3, 4]", 3e-3, 3.0, "z"));
  ASSERT_TRUE(res.ok());
  for (const auto& H : res.conductances.per_contact) {
    EXPECT_EQ(H.gas_W_per_K, 0.0);
    EXPECT_EQ(H.liquid_W_per_K, 0.0);
  }
  EXPECT_EQ(res.fluid.mean_free_path_m, 0.0);  // never evaluated
}

TEST(GasData, TableInterpolationAndRange) {
  const MaterialLibrary lib = MaterialLibrary::builtin();
  const Gas& air = lib.gas("air");
  EXPECT_NEAR(air.conductivity_W_per_mK.at(350.0, "air"), 0.5 * (0.0262 + 0.0333), 1e-15);
  EXPECT_NEAR(air.conductivity_W_per_mK.at(550.0, "air"), 0.5 * (0.0397 + 0.0457), 1e-15);
  EXPECT_THROW(air.conductivity_W_per_mK.at(650.0, "air"), Error);
  for (const auto& name : lib.gas_names())
    for (const char* key : {"molar_mass_kg_per_mol", "molecular_diameter_m", "prandtl", "heat_capacity_ratio",
                            "heat_capacity_J_per_kgK", "conductivity_W_per_mK"})
      EXPECT_TRUE(lib.gas(name).sources.count(key)) << name << "." << key << " has no source";
  EXPECT_EQ(lib.gas("air").accommodation, 0.95);  // seed section 3.1
  EXPECT_EQ(lib.gas("co2").accommodation, 1.0);
  EXPECT_EQ(lib.gas("helium").accommodation, 0.3);
}

TEST(GasModel, MeanFreePathFormula) {
  // Lambda = k_B T / (sqrt2 pi d^2 P): air at 298.15 K and 100 kPa with d = 3.66e-10 m is about 69 nm
  // (CRC lists 68 nm for N2 with d = 3.70e-10 m).
  EXPECT_NEAR(gas::mean_free_path_m(298.15, 1e5, 3.70e-10), 67.7e-9, 0.1e-9);
  EXPECT_TRUE(std::isinf(gas::mean_free_path_m(300.0, 0.0, 3.7e-10)));
}

}  // namespace
}  // namespace tpdnet::test
