// A contact's disc between two half-spaces (resolve/contact_disc, issue 37's sub-grid films): the ring solve
// against closed forms: an interface H = c / sqrt(b^2 - rho^2), whose flux is the isothermal disc's at any c, so
// that G = 2 pi b / (1/c + pi kappa / 2) exactly (measured within 6e-4 at 40 rings, second order in the rings); the
// film-limited and constriction-limited ends; a neck inside its film at either end of the film's conductance.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "resolve/contact_disc.hpp"

namespace tpdnet::test {
namespace {

using resolve::ContactDisc;
constexpr double pi = std::numbers::pi;

// A disc of equal solids k with a uniform interface H (W/(m^2 K)) beyond its neck of radius a.
ContactDisc uniform_film(double a, double b, double k, double H) {
  ContactDisc disc;
  disc.isothermal_m = a;
  disc.outer_m = b;
  disc.core_m = a > 0.0 ? a : b;
  disc.k_i_W_per_mK = k;
  disc.k_j_W_per_mK = k;
  disc.ring_conductance_W_per_K = [H](double r1, double r2) { return H * pi * (r2 * r2 - r1 * r1); };
  return disc;
}

TEST(ContactDisc, AnInterfaceWithTheIsothermalDiscsFluxGivesItsClosedFormAtAnyConductance) {
  // With q = A / sqrt(b^2 - rho^2) the solids' rise is uniform over the disc (pi A kappa / 2) and so is the
  // jump q / H = A / c: the closed form holds from film-limited (c -> 0) to constriction-limited (c -> inf).
  const double b = 2e-5, k_i = 16.0, k_j = 1.4, kappa = 1.0 / k_i + 1.0 / k_j;
  for (const double c : {1e-3, 1e-1, 1.0, 10.0, 1e2, 1e4}) {
    ContactDisc disc;
    disc.outer_m = b;
    disc.core_m = b;
    disc.k_i_W_per_mK = k_i;
    disc.k_j_W_per_mK = k_j;
    disc.ring_conductance_W_per_K = [&](double r1, double r2) {
      return 2.0 * pi * c * (std::sqrt(b * b - r1 * r1) - std::sqrt(b * b - r2 * r2));
    };
    const double exact = 1.0 / (2.0 * pi * b) * (1.0 / c + pi * kappa / 2.0);
    EXPECT_NEAR(resolve::contact_disc_resistance_K_per_W(disc) / exact, 1.0, 1.5e-3) << "c = " << c;
  }
}

TEST(ContactDisc, AThinUniformFilmIsItsAreaTimesItsConductanceAndAThickOneTheIsothermalDisc) {
  const double b = 1e-4, k = 20.0, kappa = 2.0 / k;
  for (const double H : {1e-2, 1e12}) {
    const ContactDisc disc = uniform_film(0.0, b, k, H);
    const double series = 1.0 / (H * pi * b * b) + kappa / (4.0 * b);  // each end of it exact
    const double limit = H < 1.0 ? 1.0 / (H * pi * b * b) : kappa / (4.0 * b);
    EXPECT_NEAR(resolve::contact_disc_resistance_K_per_W(disc) / series, 1.0, H < 1.0 ? 1e-6 : 1e-2) << H;
    EXPECT_NEAR(series / limit, 1.0, 1e-6);
  }
}

TEST(ContactDisc, ANeckInsideItsFilmIsTheNeckAloneOrTheWholeDiscAtTheFilmsTwoEnds) {
  const double a = 1e-6, b = 5e-5, k = 16.0, kappa = 2.0 / k;
  for (const double H : {1e-3, 1e14}) {
    const ContactDisc disc = uniform_film(a, b, k, H);
    const double radius = H < 1.0 ? a : b;
    EXPECT_NEAR(resolve::contact_disc_resistance_K_per_W(disc) / (kappa / (4.0 * radius)), 1.0, 1e-2) << H;
  }
  EXPECT_DOUBLE_EQ(resolve::contact_disc_resistance_K_per_W(uniform_film(b, b, k, 1.0)), kappa / (4.0 * b));
}

}  // namespace
}  // namespace tpdnet::test
