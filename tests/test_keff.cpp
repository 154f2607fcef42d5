// k_eff against exact lattice values, a series chain, and coaxial against slab.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_support.hpp"
#include "tpdnet/bed/packing.hpp"

namespace tpdnet::test {
namespace {

// A simple cubic lattice of equal spheres with one conductance H on every contact has k = H / (2r)
// along any axis (cubic symmetry makes the conductivity tensor isotropic); with the bed's area taken
// from its extent (centre extent + one diameter) this holds exactly for every finite slab too.
struct ScCase {
  std::string cells;
  std::string axis;
  double radius_m;
  double force_N;
};

class SimpleCubicSlab : public ::testing::TestWithParam<ScCase> {};

TEST_P(SimpleCubicSlab, EqualsHOverTwoR) {
  const ScCase& c = GetParam();
  const RunResult r = run_text(lattice_scene("sc", c.cells, c.radius_m, c.force_N, c.axis));
  ASSERT_TRUE(r.ok()) << r.steady.message;
  const double H = equal_sphere_contact_conductance(ss304_k, ss304_E, ss304_nu, c.radius_m, c.force_N);
  const double expected = H / (2.0 * c.radius_m);
  EXPECT_NEAR(r.keff.k_eff_W_per_mK / expected, 1.0, 1e-10);
  EXPECT_LT(r.keff.energy_balance, 1e-10);
  EXPECT_LT(r.steady.relative_residual, 1e-12);
  EXPECT_DOUBLE_EQ(r.keff.breakdown.contact, 1.0);
  EXPECT_EQ(r.keff.breakdown.gas, 0.0);
  EXPECT_EQ(r.keff.dimension, 3);
}

INSTANTIATE_TEST_SUITE_P(AxesSizesForces, SimpleCubicSlab,
                         ::testing::Values(ScCase{"[4, 5, 6]", "x", 3e-3, 1.0}, ScCase{"[4, 5, 6]", "y", 3e-3, 1.0},
                                           ScCase{"[4, 5, 6]", "z", 3e-3, 1.0}, ScCase{"[10, 3, 7]", "z", 1e-3, 25.0},
                                           ScCase{"[2, 2, 2]", "x", 5e-4, 0.01},
                                           ScCase{"[12, 11, 13]", "y", 2.5e-3, 3.7}));

TEST(SimpleCubicSlab, TwoDimensionalBedOneParticleDeep) {
  // cells [n, m, 1]: the seed's eq. 19 with depth d_p gives the same H/(2r).
  const RunResult r = run_text(lattice_scene("sc", "[9, 14, 1]", 3e-3, 2.0, "y"));
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.keff.dimension, 2);
  const double H = equal_sphere_contact_conductance(ss304_k, ss304_E, ss304_nu, 3e-3, 2.0);
  EXPECT_NEAR(r.keff.k_eff_W_per_mK / (H / 6e-3), 1.0, 1e-10);
}

// Infinite-lattice conductivity of a network with one conductance H between nearest neighbours:
// k = (1 / (2 v)) sum_j H d_z^2 over the neighbours j of a site, v the volume per site.
//   bcc (a = 4r/sqrt3, v = a^3/2, 8 neighbours at (+-a/2)^3):      k = (sqrt3/2) H / r
//   fcc (a = 2 sqrt2 r, v = a^3/4, 12 neighbours at a/2 (1,1,0)): k = sqrt2 H / r
//   hex2d one deep (area per site 2 sqrt3 r^2, depth 2r):          k = (sqrt3/2) H / r
// Finite slabs differ by O(1/n) from surface layers; Richardson extrapolation from n and 2n removes
// that leading term, so the extrapolated value must approach the infinite-lattice one closely.
struct LatticeLimit {
  std::string lattice;
  int n;          // cells of the smaller bed along each axis
  double factor;  // k / (H / r)
  bool two_d;
};

class LatticeConvergence : public ::testing::TestWithParam<LatticeLimit> {};

TEST_P(LatticeConvergence, ApproachesInfiniteLatticeValue) {
  const LatticeLimit& c = GetParam();
  const double r = 2e-3, F = 5.0;
  const double H = equal_sphere_contact_conductance(ss304_k, ss304_E, ss304_nu, r, F);
  const double exact = c.factor * H / r;
  auto cells = [&](int n) {
    std::string s = "[";
    for (int d = 0; d < (c.two_d ? 2 : 3); ++d) s += (d ? ", " : "") + std::to_string(n);
    return s + "]";
  };
  const std::string axis = c.two_d ? "y" : "z";
  const RunResult small = run_text(lattice_scene(c.lattice, cells(c.n), r, F, axis));
  const RunResult large = run_text(lattice_scene(c.lattice, cells(2 * c.n), r, F, axis));
  ASSERT_TRUE(small.ok() && large.ok());
  const double e_small = std::abs(small.keff.k_eff_W_per_mK / exact - 1.0);
  const double e_large = std::abs(large.keff.k_eff_W_per_mK / exact - 1.0);
  EXPECT_LT(e_large, e_small) << "error must shrink as the bed grows";
  EXPECT_LT(e_large, 0.1);
  const double extrapolated = 2.0 * large.keff.k_eff_W_per_mK - small.keff.k_eff_W_per_mK;
  EXPECT_NEAR(extrapolated / exact, 1.0, 0.01);
  EXPECT_LT(large.keff.energy_balance, 1e-10);
}

INSTANTIATE_TEST_SUITE_P(BccFccHex, LatticeConvergence,
                         ::testing::Values(LatticeLimit{"bcc", 12, std::sqrt(3.0) / 2.0, false},
                                           LatticeLimit{"fcc", 8, std::sqrt(2.0), false},
                                           LatticeLimit{"hex2d", 20, std::sqrt(3.0) / 2.0, true}));

TEST(SeriesChain, ResistancesAdd) {
  // Five spheres of different radii in a row along x; each contact gets its own force from a contact
  // file, so each conductance differs. Q = dT / sum(1/H_k), with H_k from Hertz for unequal spheres.
  TempDir dir;
  const double radii[5] = {1e-3, 2e-3, 1.5e-3, 3e-3, 1e-3};
  const double forces[4] = {1.0, 4.0, 0.5, 2.0};
  std::string csv = "x_m,y_m,z_m,radius_m\n";
  double x = 0.0;
  for (int i = 0; i < 5; ++i) {
    if (i > 0) x += radii[i - 1] + radii[i];
    csv += num(x) + ",0,0," + num(radii[i]) + "\n";
  }
  dir.write("chain.csv", csv);
  std::string contacts = "i,j,force_N\n";
  for (int k = 0; k < 4; ++k) contacts += std::to_string(k) + "," + std::to_string(k + 1) + "," + num(forces[k]) + "\n";
  dir.write("chain_contacts.csv", contacts);
  const std::string scene = scene_text("chain_glass_400K");
  const RunResult r = run_text(scene, dir.path());
  ASSERT_TRUE(r.ok());
  double resistance = 0.0;
  for (int k = 0; k < 4; ++k) {
    const double Rs = radii[k] * radii[k + 1] / (radii[k] + radii[k + 1]);
    const double E_star = glass_E / (2.0 * (1.0 - glass_nu * glass_nu));
    const double a = std::cbrt(3.0 * forces[k] * Rs / (4.0 * E_star));
    resistance += 1.0 / (2.0 * glass_k * a);
  }
  EXPECT_NEAR(r.keff.heat_flow_W / (100.0 / resistance), 1.0, 1e-12);
  EXPECT_NEAR(r.keff.heat_flow_cold_W, -r.keff.heat_flow_W, 1e-12 * r.keff.heat_flow_W);
}

TEST(Coaxial, FineLatticeApproachesSlabValue) {
  // A simple cubic disc one sphere deep, axis along z: hot core r < 0.25 L, cold shell r > 0.9 L (L the
  // bed's half-width). The square lattice is isotropic in the plane with k = H/(2r), so eq. 20 with the
  // boundary layers' mean radii must approach that value as the core spans more spheres; the
  // staircase boundaries leave an error that halves with each doubling (measured: 1.0% at 81, 0.5% at
  // 161 spheres across).
  const double rp = 1e-3, F = 2.0;
  auto run = [&](int n) {
    const std::string scene = "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [" + std::to_string(n) +
                              ", " + std::to_string(n) +
                              ", 1]\nradius_m = 1e-3\ncontact_force_N = 2.0\n[boundary]\nkind = "
                              "\"coaxial\"\naxis = \"z\"\nR1_m = " +
                              num(0.25 * n * rp) + "\nR2_m = " + num(0.9 * n * rp) + "\n";
    return run_text(scene);
  };
  const RunResult coarse = run(81), fine = run(161);
  ASSERT_TRUE(coarse.ok() && fine.ok());
  const double slab = equal_sphere_contact_conductance(ss304_k, ss304_E, ss304_nu, rp, F) / (2.0 * rp);
  const double e_coarse = std::abs(coarse.keff.k_eff_W_per_mK / slab - 1.0);
  const double e_fine = std::abs(fine.keff.k_eff_W_per_mK / slab - 1.0);
  EXPECT_LT(e_fine, e_coarse);
  EXPECT_LT(e_fine, 0.01);
  EXPECT_LT(fine.keff.energy_balance, 1e-10);
  EXPECT_GT(fine.keff.outer_radius_m, fine.keff.inner_radius_m);
}

TEST(Coaxial, LayersAreTheBedsContactsWhateverTheModelAndTheGas) {
  // A 3-D bcc block about its axis (its second neighbours, apart, share radical faces). A model's gas edges apart (near
  // pairs, a face model's faces) reach set particles deeper than the contacts do; the layers, and with them k_eff's
  // geometry, must not follow them: R1 and R2 are the same for every model and from vacuum to a gas, so k_eff is
  // continuous as the gas fades (here to 1e-3 Pa, where it carries a few parts in 1e4 of the heat).
  const std::string bed =
      "[packing]\nsource = \"lattice\"\nlattice = \"bcc\"\ncells = [8, 8, 3]\nradius_m = 1e-3\n"
      "contact_force_N = 2.0\n";
  const std::string sets = "[boundary]\nkind = \"coaxial\"\naxis = \"z\"\nR1_m = 0.003\nR2_m = 0.0075\n";
  auto run = [&](const std::string& model, const std::string& fluid) {
    return run_text(bed + fluid + "[conduction]\nmodel = \"" + model + "\"\n" + sets);
  };
  const RunResult seed = run("vargas2002", "");
  ASSERT_TRUE(seed.ok());
  for (const char* model : {"voronoi_core", "radical_face"}) {
    const RunResult vacuum = run(model, "");
    const RunResult faint = run(model, "[fluid]\ngas = \"air\"\npressure_Pa = 1e-3\n");
    ASSERT_TRUE(vacuum.ok() && faint.ok()) << model;
    ASSERT_GT(faint.near_pairs->size(), 0u) << model;
    EXPECT_EQ(faint.keff.inner_radius_m, seed.keff.inner_radius_m) << model;
    EXPECT_EQ(faint.keff.outer_radius_m, seed.keff.outer_radius_m) << model;
    EXPECT_EQ(vacuum.keff.inner_radius_m, seed.keff.inner_radius_m) << model;
    EXPECT_LT(faint.keff.breakdown.gas, 1e-3) << model;
    EXPECT_NEAR(faint.keff.k_eff_W_per_mK / vacuum.keff.k_eff_W_per_mK, 1.0, 1e-3) << model;
  }
  // Spheres apart have no contacts: the layers are then the set particles with an edge to a free one.
  const RunResult apart = run_text(
      "[packing]\nsource = \"lattice\"\nlattice = \"bcc\"\ncells = [8, 8, 3]\nradius_m = 1e-3\nspacing_m = 2.2e-3\n"
      "[fluid]\ngas = \"air\"\npressure_Pa = 1e5\n[conduction]\nmodel = \"voronoi_core\"\n" +
      sets);
  ASSERT_TRUE(apart.ok()) << apart.steady.message;
  EXPECT_GT(apart.keff.outer_radius_m, apart.keff.inner_radius_m);
}

TEST(HertzRadiusOption, GeometricMeanRaisesContactRadiusByCubeRootOfTwo) {
  // Equal spheres: the seed's geometric-mean reading puts r into the Hertz law instead of r/2.
  std::string text = lattice_scene("sc", "[3, 3, 4]", 3e-3, 2.0, "z");
  text.replace(text.find("[solid]\n"), 8, "[solid]\nhertz_radius = \"geometric-mean\"\n");
  const RunResult geo = run_text(text);
  const RunResult book = run_text(lattice_scene("sc", "[3, 3, 4]", 3e-3, 2.0, "z"));
  ASSERT_TRUE(geo.ok() && book.ok());
  EXPECT_NEAR(geo.keff.k_eff_W_per_mK / book.keff.k_eff_W_per_mK, std::cbrt(2.0), 1e-12);
}

TEST(Biot, WarnsAboveOneTenth) {
  // Glass spheres of 1 mm under 5 kN: a / r is large, so Bi = 2a/(pi r) > 0.1.
  const RunResult r = run_text(lattice_scene("sc", "[2, 2, 3]", 1e-3, 5000.0, "z", "glass"));
  ASSERT_TRUE(r.ok());
  const double E_star = glass_E / (2.0 * (1.0 - glass_nu * glass_nu));
  const double a = std::cbrt(3.0 * 5000.0 * 0.5e-3 / (4.0 * E_star));
  EXPECT_NEAR(r.max_biot, 2.0 * a / (std::numbers::pi * 1e-3), 1e-12);
  ASSERT_GT(r.max_biot, 0.1);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("Biot"), std::string::npos);
}

// A face model holds the sets' spheres isothermal (their solid 1e6 times better), so pairs with a held sphere
// are left out of max Biot (issue 35: 5.17e3 on the shipped bed). In vacuum a free contact of radical_face is
// the spot 2 k a in series with the two spheres' 1/(2 k R) each, H = 2 k a / (1 + 2 a / R): its Biot number
// is the seed's 2a/(pi R) divided by 1 + 2a/R.
TEST(Biot, FreePairsOnlyAndTheSpotInSeriesForAFaceModel) {
  const double R = 1e-3, force_N = 5000.0;
  const RunResult seed = run_text(lattice_scene("sc", "[3, 3, 6]", R, force_N, "z", "glass"));
  const RunResult face = run_text(lattice_scene("sc", "[3, 3, 6]", R, force_N, "z", "glass", "radical_face"));
  ASSERT_TRUE(seed.ok() && face.ok());
  const double E_star = glass_E / (2.0 * (1.0 - glass_nu * glass_nu));
  const double a = std::cbrt(3.0 * force_N * 0.5 * R / (4.0 * E_star));
  EXPECT_NEAR(seed.max_biot, 2.0 * a / (std::numbers::pi * R), 1e-12);
  EXPECT_NEAR(face.max_biot, seed.max_biot / (1.0 + 2.0 * a / R), 1e-9 * seed.max_biot);
}

}  // namespace
}  // namespace tpdnet::test

namespace {

using namespace tpdnet;
using namespace tpdnet::test;

// A periodic block of a Bravais lattice with equal conductances H on its nearest-neighbour edges: the
// affine field T = -G z solves it, so k = (H / 2V) sum_j d_z^2 over a particle's neighbours, V the volume
// per particle: sc H/a, bcc 2H/a, fcc 4H/a (a the cubic cell's edge).
struct PeriodicCase {
  const char* lattice;
  double factor;
  double edge_over_nn;
};

TEST(PeriodicLattice, BlocksMatchTheAffineSolutionAtAnySize) {
  for (const PeriodicCase c : {PeriodicCase{"sc", 1.0, 1.0}, PeriodicCase{"bcc", 2.0, 2.0 / std::sqrt(3.0)},
                               PeriodicCase{"fcc", 4.0, std::sqrt(2.0)}})
    for (const int n : {3, 4}) {
      const std::string scene = "[packing]\nsource = \"lattice\"\nlattice = \"" + std::string(c.lattice) +
                                "\"\ncells = [" + std::to_string(n) + ", " + std::to_string(n) + ", " +
                                std::to_string(n) +
                                "]\nradius_m = 1e-3\ncontact_force_N = 2.0\n[solid]\nmaterial = \"ss304\"\n"
                                "[boundary]\nkind = \"periodic\"\naxis = \"y\"\n";
      const RunResult r = run_text(scene);
      ASSERT_TRUE(r.ok()) << r.failure();
      const double H = r.conductances.per_contact.front().total_W_per_K();
      const double a = c.edge_over_nn * 2e-3;
      EXPECT_NEAR(r.keff.k_eff_W_per_mK / (c.factor * H / a), 1.0, 1e-10) << c.lattice << " " << n;
      EXPECT_LT(r.keff.energy_balance, 1e-10);
      EXPECT_NEAR(r.keff.breakdown.contact, 1.0, 1e-12);
    }
}

TEST(PeriodicLattice, RefusesWhatItCannotSolve) {
  const std::string base =
      "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [2, 3, 3]\nradius_m = 1e-3\ncontact_force_N = 2.0\n"
      "[solid]\nmaterial = \"ss304\"\n[boundary]\nkind = \"periodic\"\n";
  EXPECT_THROW(run_text(base), Error);  // 2 cells: a particle's two neighbours would be one particle
  const std::string apart =
      "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [3, 3, 3]\nradius_m = 1e-3\nspacing_m = 2.2e-3\n"
      "[solid]\nmaterial = \"ss304\"\n[boundary]\nkind = \"periodic\"\n";
  EXPECT_THROW(run_text(apart), Error);  // in vacuum nothing crosses the period
  EXPECT_THROW(parse_scene(apart + "[solve]\nmode = \"transient\"\nt_end_s = 1\n", "t.toml", "."), Error);
}

}  // namespace
