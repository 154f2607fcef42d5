// [boundary] normalize: the uniform medium's k_eff ratio on a bed between its own sets, against the exact
// value of a touching simple cubic slab (its columns are chains of cubes; the isothermal end spheres' tubes
// integrate in closed form), a periodic cell (exactly 1), and its errors and outputs.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "test_support.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/run/run.hpp"
#include "tpdnet/run/uniform_medium.hpp"

namespace {

using namespace tpdnet;
using namespace tpdnet::test;

constexpr double pi = std::numbers::pi;

std::string with_normalize(std::string toml) {
  const auto at = toml.find("[boundary]\n") + std::string("[boundary]\n").size();
  return toml.insert(at, "normalize = true\n");
}

TEST(UniformMedium, TouchingSimpleCubicSlabHasItsChainsExactRatio) {
  // Touching sc spheres of radius R: every radical cell is a cube of side 2R (the region is the box of the
  // sphere surfaces), so every column along z is the same chain and no heat crosses between columns. Free
  // neighbours conduct k (2R)^2 / (2R) = 2 k R. An isothermal end sphere and its free neighbour: tubes from
  // its surface, length 2R - sqrt(R^2 - rho^2) over the disc rho < R and 2R over the square's corners:
  //   g_h / k = 2 pi int_0^R u du / (2R - u) + (4 - pi) R^2 / (2R) = 2 pi R (2 ln 2 - 1) + (4 - pi) R / 2.
  // With n layers, the hot and cold sets the end layers: Q = m^2 dT / (2/g_h + (n - 3)/(2 k R)) over the
  // cross-section (2 R m)^2 and the length (n - 1) 2R between the sets' centres.
  const double R = 1e-3;
  const int m = 3, n = 6;
  const double g_h = 2.0 * pi * R * (2.0 * std::log(2.0) - 1.0) + (4.0 - pi) * R / 2.0;
  const double Q = m * m / (2.0 / g_h + (n - 3) / (2.0 * R));
  const double exact = Q * (n - 1) * 2.0 * R / std::pow(2.0 * R * m, 2);
  for (const char* fluid : {"", "[fluid]\ngas = \"air\"\npressure_Pa = 101325.0\n"}) {
    std::string toml = lattice_scene("sc", "[3, 3, 6]", R, 1.0, "z");
    toml.insert(toml.find("[boundary]"), fluid);
    const RunResult r = run_text(with_normalize(toml));
    ASSERT_TRUE(r.uniform_medium_ratio.has_value());
    EXPECT_NEAR(*r.uniform_medium_ratio / exact, 1.0, 1e-6) << "fluid: " << fluid << " exact " << exact;
    EXPECT_DOUBLE_EQ(r.k_eff_normalized_W_per_mK(), r.keff.k_eff_W_per_mK / *r.uniform_medium_ratio);
    // The end spheres' isothermal halves reach past the sets' centres: the bed's value is not 1.
    EXPECT_GT(*r.uniform_medium_ratio, 1.1);
  }
}

TEST(UniformMedium, PeriodicCellIsItsOwnUniformMedium) {
  for (const char* lattice : {"sc", "fcc"}) {
    const std::string toml = std::string("[packing]\nsource = \"lattice\"\nlattice = \"") + lattice +
                             "\"\ncells = [3, 3, 3]\nradius_m = 1e-3\nspacing_m = 2.2e-3\n[solid]\nmaterial = "
                             "\"glass\"\n[fluid]\ngas = \"air\"\npressure_Pa = 1e5\n[conduction]\nmodel = "
                             "\"radical_face\"\n[boundary]\nkind = \"periodic\"\n";
    const RunResult r = run_text(with_normalize(toml));
    ASSERT_TRUE(r.uniform_medium_ratio.has_value());
    EXPECT_NEAR(*r.uniform_medium_ratio, 1.0, 1e-8) << lattice;
  }
}

TEST(UniformMedium, OnlyWhenAskedFor) {
  const RunResult r = run_text(lattice_scene("sc", "[3, 3, 4]", 1e-3, 1.0, "z"));
  EXPECT_FALSE(r.uniform_medium_ratio.has_value());
  EXPECT_EQ(r.times.uniform_medium_s, 0.0);
}

TEST(UniformMedium, OneParticleDeepBedIsRefusedNamingTheKey) {
  const std::string toml = with_normalize(lattice_scene("hex2d", "[6, 6]", 1e-3, 1.0, "x"));
  try {
    run_text(toml);
    ADD_FAILURE() << "a 2-D bed was normalized";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("normalize"), std::string::npos) << what;
    EXPECT_NE(what.find("3-D"), std::string::npos) << what;
  }
  std::string wrong = lattice_scene("sc", "[3, 3, 4]", 1e-3, 1.0, "z");
  wrong.insert(wrong.find("[boundary]\n") + 11, "normalize = 1\n");
  try {
    run_text(wrong);
    ADD_FAILURE() << "normalize = 1 was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("normalize"), std::string::npos) << e.what();
  }
}

}  // namespace
