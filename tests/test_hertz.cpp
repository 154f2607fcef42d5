// Hertz contact laws and the solid contact conductance against their closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tpdnet/base/error.hpp"
#include "tpdnet/physics/contact_models.hpp"
#include "tpdnet/physics/hertz.hpp"

namespace tpdnet {
namespace {

TEST(Hertz, EffectiveRadiusAndModulus) {
  EXPECT_DOUBLE_EQ(hertz::effective_radius_m(3e-3, 3e-3), 1.5e-3);
  EXPECT_DOUBLE_EQ(hertz::effective_radius_m(1e-3, 3e-3), 0.75e-3);
  EXPECT_DOUBLE_EQ(hertz::contact_law_radius_m(HertzRadius::geometric_mean, 1e-3, 4e-3), 2e-3);
  // Like solids: E* = E / (2 (1 - nu^2)).
  EXPECT_NEAR(hertz::effective_modulus_Pa(193e9, 0.29, 193e9, 0.29), 193e9 / (2 * (1 - 0.29 * 0.29)), 1.0);
}

TEST(Hertz, ForceOverlapAndContactRadiusAreOneLaw) {
  // F = (4/3) E* sqrt(R) delta^1.5 and a = (3 F R / 4 E*)^(1/3) imply delta = a^2 / R.
  const double R = 1.5e-3, E = 1.05e11;
  for (double F : {1e-3, 0.1, 3.0, 100.0, 5000.0}) {
    const double a = hertz::contact_radius_m(F, R, E);
    EXPECT_NEAR(a, std::cbrt(3 * F * R / (4 * E)), 1e-18);
    const double delta = hertz::overlap_from_contact_radius_m(a, R);
    EXPECT_NEAR(hertz::force_from_overlap_N(delta, R, E) / F, 1.0, 1e-12);
  }
  EXPECT_EQ(hertz::force_from_overlap_N(-1e-9, R, E), 0.0);
  EXPECT_EQ(hertz::force_from_overlap_N(0.0, R, E), 0.0);
}

TEST(Hertz, StiffnessesAndInversesAgreeWithTheForceLaw) {
  const double R = 1.5e-3, E = 1.05e11, nu = 0.29, E_real = 1.93e11;
  for (double delta : {1e-9, 1e-7, 3e-6}) {
    const hertz::NormalContact c = hertz::normal_contact(delta, R, E);
    EXPECT_NEAR(c.contact_radius_m, std::sqrt(R * delta), 1e-15 * std::sqrt(R * delta));
    EXPECT_NEAR(c.force_N / (4.0 / 3.0 * E * std::sqrt(R) * std::pow(delta, 1.5)), 1.0, 1e-13);
    // dF/ddelta by central differences of the force law
    const double h = 1e-4 * delta;
    const double dF =
        (hertz::force_from_overlap_N(delta + h, R, E) - hertz::force_from_overlap_N(delta - h, R, E)) / (2 * h);
    EXPECT_NEAR(c.stiffness_N_per_m / dF, 1.0, 1e-7);
    EXPECT_NEAR(hertz::overlap_from_force_m(c.force_N, R, E) / delta, 1.0, 1e-12);
  }
  // Like spheres: E* = E / (2 (1 - nu^2)), G* = G / (2 (2 - nu)) with G = E / (2 (1 + nu)) (Johnson 7.2).
  EXPECT_NEAR(hertz::effective_modulus_Pa(E_real, nu, E_real, nu) / (E_real / (2 * (1 - nu * nu))), 1.0, 1e-14);
  EXPECT_NEAR(hertz::effective_shear_modulus_Pa(E_real, nu, E_real, nu) / (E_real / (4 * (2 - nu) * (1 + nu))), 1.0,
              1e-14);
  EXPECT_DOUBLE_EQ(hertz::tangential_stiffness_N_per_m(2e-5, 3e10), 8 * 3e10 * 2e-5);
}

TEST(ContactHelpers, PairConductivityAndBiot) {
  EXPECT_DOUBLE_EQ(contact::pair_conductivity_W_per_mK(15.0, 15.0), 15.0);
  EXPECT_DOUBLE_EQ(contact::pair_conductivity_W_per_mK(1.0, 3.0), 1.5);
  EXPECT_DOUBLE_EQ(contact::biot_number(3e-5, 3e-3), 2 * 3e-5 / (std::numbers::pi * 3e-3));
  EXPECT_THROW(hertz_radius_from_string("arithmetic"), Error);
}

}  // namespace
}  // namespace tpdnet
