// Correlations: identities, limits, ordering, and values computed by hand (a separate transcription of
// the VDI Heat Atlas equations in Python, quoted below).
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.hpp"
#include "tpdnet/physics/correlations.hpp"

namespace tpdnet::test {
namespace {

using namespace tpdnet::correlations;

TEST(HashinShtrikman, HandValuesAndLimits) {
  // k_s = 15, k_f = 0.026, e = 0.4: lower = 0.026 + 0.6 / (1/14.974 + 0.4/0.078) = 0.1414959...
  EXPECT_NEAR(hashin_shtrikman_lower_W_per_mK(15.0, 0.026, 0.4), 0.026 + 0.6 / (1.0 / 14.974 + 0.4 / 0.078), 1e-15);
  EXPECT_NEAR(hashin_shtrikman_lower_W_per_mK(15.0, 0.026, 0.4), 0.141496, 1e-6);
  // upper = 15 + 0.4 / (1/(0.026 - 15) + 0.6/45) = 15 + 0.4 / (-0.0667824 + 0.0133333) = 7.5163...
  EXPECT_NEAR(hashin_shtrikman_upper_W_per_mK(15.0, 0.026, 0.4), 15.0 + 0.4 / (1.0 / (0.026 - 15.0) + 0.6 / 45.0),
              1e-12);
  for (double e : {0.0, 1.0}) {
    EXPECT_NEAR(hashin_shtrikman_lower_W_per_mK(15.0, 0.026, e), e == 0.0 ? 15.0 : 0.026, 1e-12);
    EXPECT_NEAR(hashin_shtrikman_upper_W_per_mK(15.0, 0.026, e), e == 0.0 ? 15.0 : 0.026, 1e-12);
  }
  EXPECT_EQ(hashin_shtrikman_lower_W_per_mK(2.0, 2.0, 0.4), 2.0);
  EXPECT_EQ(hashin_shtrikman_lower_W_per_mK(15.0, 0.0, 0.4), 0.0);
}

TEST(Zbs, EqualConductivitiesGiveTheFluidValue) {
  ZbsInputs in;
  in.solid_W_per_mK = 0.5;
  in.fluid_W_per_mK = 0.5;
  in.particle_diameter_m = 6e-3;
  for (double e : {0.3, 0.4, 0.5}) {
    in.porosity = e;
    EXPECT_NEAR(zbs_W_per_mK(in), 0.5, 1e-12) << e;
  }
}

TEST(Zbs, HandValuesAndBounds) {
  // Python, VDI Heat Atlas D6.3 without radiation:
  //   kp = 15/0.0262; B = 1.25*(0.6/0.4)**(10/9); N = (1/kG)*(1-B*kG/kp) - B*(1/kG-1)
  //   kc = 2/N*(B*(kp-1)/(N*N*kG*kp)*log(kp/(B*(kG+(1-kG)*kp))) - (B+1)/2 - (B-1)/(N*kG))
  //   bed = (1-sqrt(0.6))*0.4/(0.4-1+1/kG) + sqrt(0.6)*(0.0077*kp + (1-0.0077)*kc); k = bed*0.0262
  //   kG = 1 -> 0.44881385526201045;  kG = 1/(1 + 0.5) -> 0.12137969726472467
  ZbsInputs in;
  in.solid_W_per_mK = 15.0;
  in.fluid_W_per_mK = 0.0262;
  in.porosity = 0.4;
  in.particle_diameter_m = 6e-3;
  EXPECT_NEAR(zbs_W_per_mK(in), 0.44881385526201045, 1e-13);
  in.smoluchowski_length_m = 3e-3;
  EXPECT_NEAR(zbs_W_per_mK(in), 0.12137969726472467, 1e-13);
  // Within the Hashin-Shtrikman bounds, and falling as the gas rarefies.
  in.smoluchowski_length_m = 0.0;
  const double k0 = zbs_W_per_mK(in);
  EXPECT_GT(k0, hashin_shtrikman_lower_W_per_mK(15.0, 0.0262, 0.4));
  EXPECT_LT(k0, hashin_shtrikman_upper_W_per_mK(15.0, 0.0262, 0.4));
  double previous = k0;
  for (double l : {1e-5, 1e-4, 1e-3, 1e-2, 1e-1}) {
    in.smoluchowski_length_m = l;
    const double k = zbs_W_per_mK(in);
    EXPECT_LT(k, previous);
    previous = k;
  }
  // Vacuum limit: only the flattened contacts conduct, sqrt(1 - e) phi k_s.
  in.fluid_W_per_mK = 0.0;
  EXPECT_NEAR(zbs_W_per_mK(in), std::sqrt(0.6) * 0.0077 * 15.0, 1e-15);
}

TEST(Zbs, SmoluchowskiLengthHandValue) {
  // l = 2 (2-a)/a sqrt(2 pi R T / M) k_g / (P (2 c_p - R/M)), air at 300 K and 1 atm, a = 0.95:
  //   2*1.1053*sqrt(2*pi*8.314462618*300/0.02896)*0.0262/(101325*(2*1007 - 8.314462618/0.02896))
  const double R = 8.314462618;
  const double expected = 2.0 * (2.0 - 0.95) / 0.95 * std::sqrt(2.0 * M_PI * R * 300.0 / 0.02896) * 0.0262 /
                          (101325.0 * (2.0 * 1007.0 - R / 0.02896));
  EXPECT_NEAR(smoluchowski_length_m(0.95, 300.0, 101325.0, 0.02896, 0.0262, 1007.0), expected, 1e-20);
  EXPECT_NEAR(expected, 2.4349046495213841e-07, 1e-20);  // the same line evaluated in Python
}

// MODELS.md section 6 check values ("worked here from the formula" of Hadley 1986 as Kaviany gives it).
// As the Smoluchowski length grows k_G -> 0 and ZBS tends to its vacuum value sqrt(1 - e) phi k_s; at an
// infinite length (a pressure that rounds M to infinity) it is that limit, not 1/k_G's NaN (issue 35).
TEST(Zbs, InfinitelyRarefiedGasGivesTheVacuumLimit) {
  correlations::ZbsInputs in;
  in.solid_W_per_mK = 1.0;
  in.fluid_W_per_mK = 0.026;
  in.porosity = 0.4;
  in.particle_diameter_m = 1e-3;
  const double vacuum = std::sqrt(1.0 - in.porosity) * in.flattening * in.solid_W_per_mK;
  in.smoluchowski_length_m = INFINITY;
  EXPECT_DOUBLE_EQ(correlations::zbs_W_per_mK(in), vacuum);
  double previous = INFINITY;
  for (double l : {1e-2, 1.0, 1e2, 1e4}) {  // monotone towards the limit from above
    in.smoluchowski_length_m = l;
    const double k = correlations::zbs_W_per_mK(in);
    EXPECT_LT(k, previous);
    EXPECT_GT(k, vacuum);
    previous = k;
  }
  EXPECT_NEAR(previous / vacuum, 1.0, 1e-3);
}

TEST(Hadley, CheckValuesAndRange) {
  EXPECT_NEAR(*hadley_W_per_mK(10.0, 1.0, 0.40), 4.4462, 5e-5);
  EXPECT_NEAR(*hadley_W_per_mK(100.0, 1.0, 0.40), 9.7936, 5e-5);
  EXPECT_NEAR(*hadley_W_per_mK(1000.0, 1.0, 0.40), 18.4566, 5e-5);
  EXPECT_NEAR(*hadley_W_per_mK(100.0, 1.0, 0.30), 16.3644, 5e-5);
  EXPECT_NEAR(*hadley_W_per_mK(26.0, 0.026, 0.40), 18.4566 * 0.026, 5e-5 * 0.026);  // scales with k_f
  // The branches join at their limits (log10 alpha0 is continuous to the printed digits).
  for (double e : {0.0827, 0.298})
    EXPECT_NEAR(*hadley_W_per_mK(50.0, 1.0, e - 1e-9), *hadley_W_per_mK(50.0, 1.0, e + 1e-9),
                2e-3 * *hadley_W_per_mK(50.0, 1.0, e));
  // No fit outside 0 <= e < 0.58, and none in vacuum: never extrapolated.
  EXPECT_FALSE(hadley_W_per_mK(100.0, 1.0, 0.58).has_value());
  EXPECT_FALSE(hadley_W_per_mK(100.0, 1.0, -0.01).has_value());
  EXPECT_FALSE(hadley_W_per_mK(100.0, 0.0, 0.4).has_value());
  // Equal phases: the fluid's own conductivity.
  EXPECT_NEAR(*hadley_W_per_mK(0.5, 0.5, 0.4), 0.5, 1e-12);
}

TEST(MasamuneSmith, LimitsFollowTheFormula) {
  MasamuneSmithInputs in;
  in.alpha = 1.0;
  in.film_ratio = 0.1;
  in.porosity = 0.4;
  in.solid_W_per_mK = 15.0;
  in.vacuum_keff_W_per_mK = 0.28;
  // In vacuum (k_g = k_g* = 0) the correlation returns the vacuum k_eff that fixed delta.
  EXPECT_NEAR(masamune_smith_W_per_mK(in), 0.28, 1e-15);
  EXPECT_NEAR(masamune_smith_delta(in), 0.28 / (0.6 * 15.0), 1e-15);
  // Continuum air, by hand: 0.4*0.0262 + 0.6*(1-delta)/(0.1/0.0262 + 0.9/15) + 0.28.
  in.gas_W_per_mK = 0.0262;
  in.rarefied_gas_W_per_mK = 0.0262;
  const double delta = 0.28 / 9.0;
  EXPECT_NEAR(masamune_smith_W_per_mK(in), 0.4 * 0.0262 + 0.6 * (1 - delta) / (0.1 / 0.0262 + 0.9 / 15.0) + 0.28,
              1e-12);
}

TEST(Correlations, ReportedBesideKeffForDryBedsOnly) {
  const std::string dry =
      lattice_scene("sc", "[4, 4, 4]", 3e-3, 3.0, "z") + "[fluid]\ngas = \"air\"\npressure_Pa = 1e5\n";
  const RunResult r = run_text(dry);
  ASSERT_TRUE(r.correlations.applicable);
  EXPECT_GT(r.correlations.zbs_W_per_mK, r.correlations.hashin_shtrikman_lower_W_per_mK);
  EXPECT_FALSE(r.correlations.masamune_smith_W_per_mK.has_value());
  const std::string wet =
      lattice_scene("sc", "[4, 4, 4]", 3e-3, 3.0, "z") + "[fluid]\nliquid = \"water\"\nfilling_angle_deg = 20\n";
  EXPECT_FALSE(run_text(wet).correlations.applicable);
  // Masamune-Smith with the network's vacuum k_eff as delta's anchor.
  const RunResult ms = run_text(dry + "[correlations]\nmasamune_alpha = 1.0\nmasamune_film_ratio = 0.1\n");
  ASSERT_TRUE(ms.correlations.masamune_smith_W_per_mK.has_value());
  const RunResult vac = run_text(lattice_scene("sc", "[4, 4, 4]", 3e-3, 3.0, "z"));
  EXPECT_NEAR(*ms.correlations.vacuum_keff_W_per_mK, vac.keff.k_eff_W_per_mK, 1e-14);
}

}  // namespace
}  // namespace tpdnet::test
