// Liquid bridges: geometry against DESIGN.md's reference values, the toroidal volume against quadrature,
// saturation <-> filling angle, validity errors, and a lattice with bridges against formulas.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_support.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/physics/liquid_models.hpp"

namespace tpdnet::test {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

TEST(LiquidBridge, GeometryMatchesReferenceValues) {
  // DESIGN.md 3.3 (r = 3 mm, a = 47 um): phi = 20 deg: A_l/r^2 = 0.309, l_l/r = 0.0208, A_g/r^2 = 5.973,
  // l_g/r = 0.316; phi = 30 deg: A_l/r^2 = 0.914, l_l/r = 0.0448.
  const double r = 3e-3, a = 47e-6;
  const auto g20 = liquid::bridge_geometry(r, a, 20 * deg);
  EXPECT_NEAR(g20.liquid_area_m2 / (r * r), 0.309, 0.0005);
  EXPECT_NEAR(g20.liquid_length_m / r, 0.0208, 0.00005);
  EXPECT_NEAR(g20.gas_area_m2 / (r * r), 5.973, 0.0005);
  EXPECT_NEAR(g20.gas_length_m / r, 0.316, 0.0005);
  const auto g30 = liquid::bridge_geometry(r, a, 30 * deg);
  EXPECT_NEAR(g30.liquid_area_m2 / (r * r), 0.914, 0.0005);
  EXPECT_NEAR(g30.liquid_length_m / r, 0.0448, 0.00005);
}

TEST(LiquidBridge, GapAreaIsTheIntegralOfTheGap) {
  // G(phi) = int_0^{r_cap} (r - sqrt(r^2 - x^2)) dx, by midpoint quadrature here.
  const double r = 2e-3;
  for (double phi_deg : {5.0, 20.0, 40.0}) {
    const double rc = r * std::sin(phi_deg * deg);
    const int n = 200000;
    double s = 0.0;
    for (int k = 0; k < n; ++k) {
      const double x = (k + 0.5) * rc / n;
      s += (r - std::sqrt(r * r - x * x)) * rc / n;
    }
    EXPECT_NEAR(liquid::gap_area_m2(r, phi_deg * deg) / s, 1.0, 1e-8);
  }
}

TEST(LiquidBridge, ToroidalVolumeClosedFormMatchesQuadrature) {
  for (double phi_deg : {2.0, 10.0, 20.0, 30.0, 40.0, 45.0})
    EXPECT_NEAR(
        liquid::bridge_volume_m3(1.0, phi_deg * deg) / liquid::bridge_volume_quadrature_m3(1.0, phi_deg * deg, 20000),
        1.0, 1e-9)
        << phi_deg;
  // DESIGN.md 3.3 reference values (r = 1).
  EXPECT_NEAR(liquid::bridge_volume_m3(1.0, 10 * deg), 0.00113, 0.000005);
  EXPECT_NEAR(liquid::bridge_volume_m3(1.0, 20 * deg), 0.01437, 0.000005);
  EXPECT_NEAR(liquid::bridge_volume_m3(1.0, 30 * deg), 0.05946, 0.000005);
  EXPECT_NEAR(liquid::bridge_volume_m3(1.0, 40 * deg), 0.1569, 0.00005);
  // Scales with r^3.
  EXPECT_NEAR(liquid::bridge_volume_m3(3e-3, 25 * deg) / (27e-9 * liquid::bridge_volume_m3(1.0, 25 * deg)), 1.0, 1e-12);
}

TEST(LiquidBridge, SaturationRoundTrip) {
  // Z = 6, porosity 0.4 (DESIGN.md: phi = 30 deg holds S ~ 6.4 %, 40 deg ~ 17 %), per unit sphere.
  const double r = 1.0, n = 1000.0, contacts = 3.0 * n;
  const double void_volume = 0.4 / 0.6 * n * 4.0 / 3.0 * std::numbers::pi;
  EXPECT_NEAR(liquid::saturation_from_filling_angle(30 * deg, r, contacts, void_volume), 0.064, 0.001);
  EXPECT_NEAR(liquid::saturation_from_filling_angle(40 * deg, r, contacts, void_volume), 0.169, 0.002);
  for (double S : {0.001, 0.02, 0.1, 0.2}) {
    const double phi = liquid::filling_angle_from_saturation(S, r, contacts, void_volume, 45 * deg);
    EXPECT_NEAR(liquid::saturation_from_filling_angle(phi, r, contacts, void_volume) / S, 1.0, 1e-12);
  }
  EXPECT_THROW(liquid::filling_angle_from_saturation(0.5, r, contacts, void_volume, 45 * deg), Error);
  EXPECT_THROW(liquid::filling_angle_from_saturation(0.0, r, contacts, void_volume, 45 * deg), Error);
}

TEST(LiquidBridge, ValidityLimitsAreErrorsNamingTheValue) {
  auto message = [](double r, double a, double phi) {
    try {
      liquid::bridge_geometry(r, a, phi);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // eq. 14 as printed goes negative below about 3 deg for r = 3 mm, a = 47 um (DESIGN.md 3.3).
  EXPECT_NE(message(3e-3, 47e-6, 2 * deg).find("A_l"), std::string::npos);
  EXPECT_NE(message(3e-3, 1e-3, 10 * deg).find("does not exceed the contact radius"), std::string::npos);
  EXPECT_NE(message(3e-3, 47e-6, 95 * deg).find("(0, 90)"), std::string::npos);
  EXPECT_EQ(message(3e-3, 47e-6, 4 * deg), "no error");
}

TEST(LiquidBridge, ConductanceRisesWithFillingAngle) {
  double previous = 0.0;
  for (double phi_deg : {5.0, 10.0, 20.0, 30.0, 40.0, 45.0}) {
    const std::string scene = lattice_scene("sc", "[3, 3, 4]", 3e-3, 3.0, "z") +
                              "[fluid]\nliquid = \"water\"\nfilling_angle_deg = " + num(phi_deg) + "\n";
    const RunResult r = run_text(scene);
    ASSERT_TRUE(r.ok());
    const double H_l = r.conductances.per_contact[0].liquid_W_per_K;
    EXPECT_GT(H_l, previous) << phi_deg;
    previous = H_l;
  }
}

TEST(LiquidBridge, SimpleCubicWithWaterAndAirIsSumOverTwoR) {
  // H_t = H_c + H_l + H_g with eqs. 14-18 written out here; water k at 305 K interpolated from
  // Incropera Table A.6 (0.613 at 300 K, 0.645 at 325 K); air as in test_gas.
  const double r = 3e-3, F = 3.0, phi = 20 * deg, P = 101325.0, T = 305.0, pi = std::numbers::pi;
  const std::string scene =
      lattice_scene("sc", "[4, 4, 5]", r, F, "z") +
      "[fluid]\ngas = \"air\"\npressure_Pa = 101325\nliquid = \"water\"\nfilling_angle_deg = 20\n";
  const RunResult res = run_text(scene);
  ASSERT_TRUE(res.ok());
  const double E_star = ss304_E / (2.0 * (1.0 - ss304_nu * ss304_nu));
  const double a = std::cbrt(3.0 * F * (r / 2.0) / (4.0 * E_star));
  const double rc = r * std::sin(phi);
  const double G = rc * r - (r * r * phi / 2.0 + rc * std::sqrt(r * r - rc * rc) / 2.0);
  const double A_l =
      4 * pi * r * r * ((pi / 2 - phi) * std::tan(phi) - (1 - std::cos(phi))) * ((1 - std::cos(phi)) / std::cos(phi)) -
      pi * a * a;
  const double l_l = G / (rc - a);
  const double A_g = 2 * pi * r * r - A_l - pi * a * a;
  const double l_g = (r * r * (1 - pi / 4) - G) / (r - rc);
  const double k_w = 0.613 + (T - 300.0) / 25.0 * (0.645 - 0.613);
  const double mfp = 1.380649e-23 * T / (std::sqrt(2.0) * pi * 3.66e-10 * 3.66e-10 * P);
  const double M = 2.0 * (2.0 - 0.95) / 0.95 * (2.0 * 1.4 / 2.4) * mfp / 0.707;
  const double k_air = 0.0262 + 0.05 * (0.0333 - 0.0262);
  const double H = 2.0 * ss304_k * a + k_w * A_l / l_l + k_air / (1.0 + M / l_g) * A_g / l_g;
  EXPECT_NEAR(res.keff.k_eff_W_per_mK / (H / (2.0 * r)), 1.0, 1e-10);
  EXPECT_NEAR(res.keff.breakdown.liquid, k_w * A_l / l_l / H, 1e-10);
  EXPECT_GT(res.max_biot, 0.1);  // liquid bridges on steel break the small-Biot assumption: warned
}

TEST(LiquidBridge, SaturationInTheSceneSetsTheFillingAngle) {
  const std::string scene =
      lattice_scene("sc", "[6, 6, 6]", 3e-3, 3.0, "z") + "[fluid]\nliquid = \"glycerin\"\nsaturation = 0.03\n";
  const RunResult r = run_text(scene);
  ASSERT_TRUE(r.ok());
  // Check against the bed's own numbers: contacts * V_b(phi) / V_void = S.
  const double box = std::pow(6 * 6e-3, 3), spheres = 216 * 4.0 / 3.0 * std::numbers::pi * 27e-9;
  const double Vb = liquid::bridge_volume_m3(3e-3, r.fluid.filling_angle_deg * deg);
  EXPECT_NEAR(static_cast<double>(r.contacts->size()) * Vb / (box - spheres), 0.03, 1e-10);
  EXPECT_EQ(r.fluid.merged_bridge_fraction, 0.0);  // sc: neighbours 90 deg apart, phi < 45 deg
}

TEST(LiquidBridge, MergedBridgesAreReported) {
  // hex2d neighbours are 60 deg apart: bridges of 35 deg overlap (2 phi > 60 deg).
  const std::string scene =
      lattice_scene("hex2d", "[6, 6]", 3e-3, 3.0, "y") + "[fluid]\nliquid = \"water\"\nfilling_angle_deg = 35\n";
  const RunResult r = run_text(scene);
  ASSERT_TRUE(r.ok());
  EXPECT_GT(r.fluid.merged_bridge_fraction, 0.0);
  bool warned = false;
  for (const auto& w : r.warnings) warned = warned || w.find("pendular") != std::string::npos;
  EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace tpdnet::test
