// The resolved solve against exact answers: a uniform medium (k_s = k_f) gives k_f to round-off on every
// lattice; unit cells of sc, bcc and fcc lattices match Kushch's multipole values (Micromechanics of
// Composites, Elsevier 2013, Tables 3.1-3.3, Appendix A.2) within 1% with an error estimate that covers
// the error; Maxwell's dilute limit; Richardson extrapolation on exact power laws; and the refusals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>

#include "cli_support.hpp"
#include "resolve/discretize.hpp"
#include "resolve/level.hpp"
#include "test_support.hpp"
#include "tpdnet/resolve/resolve.hpp"
#include "tpdnet/resolve/richardson.hpp"

namespace {

using namespace tpdnet;
using namespace tpdnet::test;

constexpr double air_k_300K = 0.0262;  // data/fluids.toml at 300 K

// A periodic unit cell of `kind` at solid fraction c (or the spacing given), spheres of k = alpha k_air, in
// air at 10 MPa (continuum) and 300 K.
std::string cell_scene(const std::string& kind, double c, double alpha, double spacing_m = 0.0) {
  const double r = 0.5e-3;
  const double n = kind == "sc" ? 1.0 : kind == "bcc" ? 2.0 : 4.0;
  const double a = r * std::cbrt(n * 4.0 * std::numbers::pi / (3.0 * c));
  const double nn = kind == "sc" ? a : kind == "bcc" ? std::sqrt(3.0) * a / 2.0 : a / std::sqrt(2.0);
  return "[packing]\nsource = \"lattice\"\nlattice = \"" + kind + "\"\ncells = [3, 3, 3]\nradius_m = " + num(r) +
         "\nspacing_m = " + num(spacing_m > 0.0 ? spacing_m : nn) +
         "\n[solid]\nmaterial = \"glass\"\nconductivity_W_per_mK = " + num(alpha * air_k_300K) +
         "\n[fluid]\ngas = \"air\"\npressure_Pa = 1e7\ntemperature_K = 300\n[boundary]\nkind = \"periodic\"\n";
}

resolve::ResolveResult resolve_text(const std::string& toml, resolve::ResolveOptions options = {}) {
  const Scene scene = parse_scene(toml, "test.toml", ".");
  return resolve::resolve_scene(scene, MaterialLibrary::builtin(), options);
}

std::vector<double> spacings_for(std::vector<double> cells_a_side) {
  for (double& n : cells_a_side) n = 1.0 / n;
  return cells_a_side;
}

TEST(Richardson, RecoversTheLimitAndOrderOfAPowerLawOnUnevenGrids) {
  // Issue 37: the grids round to 22, 32 and 49 cells (ratios 1.455, 1.531), not the nominal 1.5; the order and
  // limit come from the grids' own spacings.
  const double p = 1.7, limit = 5.0;
  const std::vector<double> h = spacings_for({22.0, 32.0, 49.0});
  std::vector<double> v;
  for (double hl : h) v.push_back(limit + 30.0 * std::pow(hl, p));
  const auto e = resolve::richardson(v, h);
  EXPECT_NEAR(e.observed_order, p, 1e-9);
  EXPECT_NEAR(e.value, limit, 1e-9);
  EXPECT_TRUE(e.monotone && e.asymptotic);
  // Roache's safety factor 1.25 on the correction the levels imply.
  EXPECT_NEAR(e.error_estimate, 1.25 * std::abs(v.back() - limit), 1e-9);
}

TEST(Richardson, AnOrderOutsideTheRangeIsNotClampedIntoAnEstimate) {
  // Issue 37: levels 1.90, 1.95, 1.951 (true limit 2.0) gave 1.9513 +- 0.00025 with the order clamped to 4:
  // an error 200 times the estimate. The observed order (9.7) is reported as it is, the levels are called not
  // asymptotic, and the guess from the differences (3 x 0.05) covers the true error (0.049).
  const auto e = resolve::richardson({1.90, 1.95, 1.951}, spacings_for({1.0, 1.5, 2.25}));
  EXPECT_FALSE(e.asymptotic);
  EXPECT_GT(e.observed_order, 4.0);
  EXPECT_DOUBLE_EQ(e.value, 1.951);
  EXPECT_GE(e.error_estimate, 2.0 - 1.951);
  EXPECT_NE(e.not_asymptotic.find("outside [0.5, 2.2]"), std::string::npos) << e.not_asymptotic;
  // Above the scheme's second order (with a tenth for noise): a staircase's uneven convergence. The levels of
  // the concentric spheres with g = r1 at 21, 32 and 48 cells per diameter (exact 3.5904) give order 3.75.
  const auto staircase = resolve::richardson({3.536637, 3.564406, 3.570698}, spacings_for({43.0, 64.0, 96.0}));
  EXPECT_FALSE(staircase.asymptotic);
  EXPECT_GE(staircase.error_estimate, 3.590392 - staircase.value);
}

TEST(Richardson, AcceleratingOrAlternatingLevelsAreNotAsymptotic) {
  // Issue 37: differences that grow (-0.35% then -0.49%) were called "not monotone" and the last step taken as
  // the error, which bounds no accelerating sequence. Both are flagged, with the finest value kept.
  const auto accelerating = resolve::richardson({1.0, 0.9965, 0.9916}, spacings_for({1.0, 1.5, 2.25}));
  EXPECT_FALSE(accelerating.asymptotic);
  EXPECT_NE(accelerating.not_asymptotic.find("grow"), std::string::npos) << accelerating.not_asymptotic;
  EXPECT_DOUBLE_EQ(accelerating.value, 0.9916);
  const auto alternating = resolve::richardson({1.0, 1.2, 1.1}, spacings_for({1.0, 1.5, 2.25}));
  EXPECT_FALSE(alternating.monotone || alternating.asymptotic);
  EXPECT_DOUBLE_EQ(alternating.value, 1.1);
  EXPECT_DOUBLE_EQ(alternating.error_estimate, 3.0 * 0.2);
  EXPECT_TRUE(std::isinf(resolve::richardson({1.0}, {1.0}).error_estimate));
  const auto same = resolve::richardson({2.0, 2.0, 2.0}, spacings_for({1.0, 1.5, 2.25}));
  EXPECT_TRUE(same.asymptotic);
  EXPECT_EQ(same.error_estimate, 0.0);
  // A uniform medium's levels differ in their last bits (measured on a periodic random cell: 3e-18 of
  // 0.0262 W/(m K), the sign changing): round-off, not a sequence that fails to converge.
  const auto rounded =
      resolve::richardson({0.0262, 0.0262 * (1.0 + 2e-16), 0.0262 * (1.0 - 1e-16)}, spacings_for({1.0, 1.5, 2.25}));
  EXPECT_TRUE(rounded.asymptotic) << rounded.not_asymptotic;
  EXPECT_LE(rounded.error_estimate, 1e-15 * 0.0262);
  // Differences of 1e-9 relative still count as levels that change sign.
  EXPECT_FALSE(resolve::richardson({1.0, 1.0 + 1e-9, 1.0 - 1e-9}, spacings_for({1.0, 1.5, 2.25})).asymptotic);
}

TEST(ResolveSolver, APfmgBreakdownIsCaughtAndSolvedWithSmg) {
  // Issue 37: a touching fcc cell in vacuum (glass at 2.62 W/(m K), 1 N, a/R ~ 0.03): PFMG-CG stopped after one
  // iteration with hypre reporting a residual of 0, and that level's 2.06 W/(m K) (7x the next) entered the
  // extrapolation. The true residual (3e-3 there) now shows it, the level is solved again with SMG, and every
  // level agrees with an SMG-only solve; the levels (0.508, 0.429, 0.358 at 48 cells per diameter) are far from
  // converged, which the result says instead of extrapolating them.
  const std::string fcc =
      "[packing]\nsource = \"lattice\"\nlattice = \"fcc\"\ncells = [3, 3, 3]\nradius_m = 1e-3\ncontact_force_N = "
      "1.0\n[solid]\nmaterial = \"glass\"\nconductivity_W_per_mK = 2.62\n[boundary]\nkind = \"periodic\"\n";
  resolve::ResolveOptions o;
  o.cells_per_diameter = 48.0;
  const auto r = resolve_text(fcc, o);
  o.smg = true;
  const auto smg = resolve_text(fcc, o);
  ASSERT_EQ(r.levels.size(), smg.levels.size());
  for (std::size_t l = 0; l < r.levels.size(); ++l) {
    EXPECT_GT(r.levels[l].iterations, 1) << l;
    EXPECT_LE(r.levels[l].relative_residual, 1e-9) << l;
    EXPECT_NEAR(r.levels[l].k_eff_W_per_mK / smg.levels[l].k_eff_W_per_mK, 1.0, 1e-6) << l;
  }
  EXPECT_FALSE(r.k_eff.asymptotic);
  EXPECT_DOUBLE_EQ(r.k_eff.value, r.levels.back().k_eff_W_per_mK);
  bool said = false;
  for (const auto& w : r.warnings) said |= w.find("--neck-min-cells") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(ResolveGrid, EachSpheresMeanRiseIsTheNextLevelsGuess) {
  // Nested iteration: a finer level's cells start at their sphere's mean rise on the coarser one (cells of the
  // fluid and cells not solved left out; a sphere without a solved cell gets none). Measured on the shipped bed
  // in vacuum (10 cells per diameter): CG 89, 68, 73 iterations a level against 119, 83, 86 from the linear
  // profile, 70 s against 82 s, every level's k_eff the same to 1e-10. The same means by particle (two spheres
  // of one particle, an image without one) are the particles' resolved temperatures.
  resolve::LevelField field;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  field.rise_K = {1.0, 3.0, 7.0, nan, 5.0, 2.0};
  field.sphere_at = {0, 0, -1, 1, 2, 2};
  const std::vector<double> mean = resolve::mean_rise_K(field, {0, 1, 2, 3}, 4);
  ASSERT_EQ(mean.size(), 4u);
  EXPECT_DOUBLE_EQ(mean[0], 2.0);
  EXPECT_TRUE(std::isnan(mean[1]));
  EXPECT_DOUBLE_EQ(mean[2], 3.5);
  EXPECT_TRUE(std::isnan(mean[3]));
  const std::vector<double> by_particle = resolve::mean_rise_K(field, {0, -1, 0}, 1);
  ASSERT_EQ(by_particle.size(), 1u);
  EXPECT_DOUBLE_EQ(by_particle[0], (1.0 + 3.0 + 5.0 + 2.0) / 4.0);
}

TEST(ResolveGrid, GradedNodesSpanTheDomainAndRefineAtTheFoci) {
  resolve::Geometry g;
  g.domain.lo = {0.0, 0.0, 0.0};
  g.domain.hi = {1.0, 2.0, 1.0};
  g.mean_diameter_m = 1.0;
  resolve::Grading grading;
  grading.grading = 8.0;
  grading.foci_m[0] = {0.0, 1.0};
  const resolve::Grid grid = resolve::make_grid(g, 16.0, grading);
  EXPECT_FALSE(grid.uniform);
  EXPECT_DOUBLE_EQ(grid.nodes_m[0].front(), 0.0);
  EXPECT_DOUBLE_EQ(grid.nodes_m[0].back(), 1.0);
  for (int i = 0; i < grid.cells[0]; ++i) EXPECT_GT(grid.width(0, i), 0.0);
  EXPECT_LT(grid.width(0, 0), 1.5 / 16.0 / 8.0);                   // fine at a focus
  EXPECT_LT(grid.width(0, grid.cells[0] / 2), 1.0 / 16.0 * 1.05);  // coarse between
  EXPECT_GT(grid.width(0, grid.cells[0] / 2), 0.5 / 16.0);
  EXPECT_EQ(grid.cells[1], 32);  // uniform axes: whole cells of 1/16
}

TEST(Resolve, UniformMediumGivesTheFluidConductivityOnEveryLattice) {
  // k_s = k_f in the continuum gas: every face takes k_f, whatever the phases, so the field is linear and
  // k_eff = k_f. (The gas's temperature jump, on by default, is an interface resistance at the sphere surfaces
  // even at k_s = k_f: a medium with it is not uniform.)
  for (const std::string kind : {"sc", "bcc", "fcc"})
    for (const double c : {0.3, 0.5}) {
      resolve::ResolveOptions o;
      o.cells_per_diameter = 24.0;
      o.levels = 2;
      o.temperature_jump = false;
      const auto r = resolve_text(cell_scene(kind, c, 1.0), o);
      for (const auto& level : r.levels)
        EXPECT_NEAR(level.k_eff_W_per_mK / air_k_300K, 1.0, 1e-8) << kind << " c " << c;
    }
}

struct KushchCase {
  std::string kind;
  double c, alpha;
  double exact = kushch_k_over_km(kind, c, alpha);  // k_e / k_m, data/reference/kushch2013.csv
};

TEST(Resolve, UnitCellsMatchKushchMultipoleValuesWithinOnePercent) {
  const std::vector<KushchCase> cases{{"sc", 0.5, 10.0}, {"sc", 0.5, 1000.0}, {"sc", 0.4, 10.0},
                                      {"sc", 0.5, 1e8},  {"fcc", 0.6, 100.0}, {"bcc", 0.6, 10.0}};
  for (const auto& k : cases) {
    resolve::ResolveOptions o;
    o.cells_per_diameter = 64.0;
    const auto r = resolve_text(cell_scene(k.kind, k.c, k.alpha), o);
    const double value = r.k_eff.value / air_k_300K, estimate = r.k_eff.error_estimate / air_k_300K;
    const std::string what = k.kind + " c " + num(k.c) + " alpha " + num(k.alpha);
    EXPECT_NEAR(value / k.exact, 1.0, 0.01) << what;
    EXPECT_GE(estimate, std::abs(value - k.exact)) << what << ": the error estimate does not cover the error";
    for (const auto& level : r.levels) EXPECT_LT(level.energy_balance, 1e-6) << what;
  }
}

TEST(Resolve, DiluteCellFollowsMaxwell) {
  // sc, c = 0.1, alpha -> infinity: Maxwell 1 + 3c/(1 - c) = 1.3333; Kushch's exact value 1.334.
  resolve::ResolveOptions o;
  o.cells_per_diameter = 32.0;
  const auto r = resolve_text(cell_scene("sc", 0.1, 1e8), o);
  EXPECT_NEAR(r.k_eff.value / air_k_300K, 1.0 + 3.0 * 0.1 / 0.9, 0.005);
  EXPECT_NEAR(r.k_eff.value / air_k_300K / kushch_k_over_km("sc", 0.1, 1e8), 1.0, 0.005);
}

TEST(Resolve, RefusesWhatItCannotResolve) {
  resolve::ResolveOptions coarse;
  coarse.cells_per_diameter = 1.5;
  EXPECT_THROW(resolve_text(cell_scene("sc", 0.5, 10.0), coarse), Error);
  resolve::ResolveOptions small_memory;
  small_memory.max_memory_GB = 1e-4;
  try {
    resolve_text(cell_scene("sc", 0.5, 10.0), small_memory);
    FAIL() << "no memory refusal";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("GB"), std::string::npos) << e.what();
  }
  // A touching lattice's Hertz necks (a/R = 0.1) against a uniform grid that can neither resolve them nor
  // carry them as links (over half a cell).
  const std::string touching =
      "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [3, 3, 3]\nradius_m = 1e-3\ncontact_force_N = 281\n"
      "[solid]\nmaterial = \"ss304\"\n[boundary]\nkind = \"periodic\"\n";
  resolve::ResolveOptions uniform;
  uniform.grading = 1.0;
  uniform.cells_per_diameter = 16.0;
  try {
    resolve_text(touching, uniform);
    FAIL() << "no neck refusal";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("neck"), std::string::npos) << e.what();
  }
  // Spheres apart in vacuum: nothing conducts between the sets, and no level may pass for a solve.
  try {
    resolve_text(
        "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [3, 3, 3]\nradius_m = 1e-3\n"
        "spacing_m = 2.2e-3\n[solid]\nmaterial = \"glass\"\n[boundary]\nkind = \"periodic\"\n");
    FAIL() << "no refusal for a cell that conducts nothing";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no heat leaves the hot set"), std::string::npos) << e.what();
  }
  // A periodic boundary on a bed that is not a lattice.
  EXPECT_THROW(parse_scene("[packing]\nsource = \"dem\"\n[boundary]\nkind = \"periodic\"\n", "t.toml", "."), Error);
}

TEST(Resolve, VacuumNeckMatchesTheSpotWithTheSpheresInSeries) {
  // Touching sc lattice in vacuum, a/R = 0.05: the contact spot in two half-spaces conducts 2 k_s a (the seed's
  // constriction), and each sphere between its two contacts adds, to first order in a/R, (ln(4R/a) - 1 - L) /
  // (2 pi k_s R) with L = -0.1137 (tests/test_resolve_links.cpp): k_eff = 0.9473 of the spot's k_s a / R. The
  // neck is under half a cell at the default 16 cells per diameter, so the lattice is solved as a periodic
  // block with its contacts as links: measured 0.9539 +- 0.0084 of the spot (levels 0.9733, 0.9664, 0.9606),
  // +0.7% of the first-order form. (The eighth cell with the neck resolved gave 0.876 +- 0.010 at its
  // defaults and 0.848 to 0.884 at 128 to 200 cells per diameter, converging at first order in h / a: a
  // reference whose estimate did not cover its error.)
  const std::string scene =
      "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [3, 3, 3]\nradius_m = 1e-3\ncontact_force_N = 35.1\n"
      "[solid]\nmaterial = \"ss304\"\n[boundary]\nkind = \"periodic\"\n";
  const auto r = resolve_text(scene);
  const double R = 1e-3, a = r.min_neck_radius_m, k_s = r.solid_W_per_mK;
  EXPECT_NEAR(a / R, 0.05, 0.002);
  EXPECT_EQ(r.linked_necks, r.necks);
  const double spot = k_s * a / R;
  const double first_order = 1.0 / (1.0 + (a / R) * (std::log(4.0 * R / a) - 1.0 + 0.1137) / std::numbers::pi);
  EXPECT_NEAR(r.k_eff.value / spot / first_order, 1.0, 0.015) << "spot " << spot;
}

TEST(Resolve, AnEighthCellsResolvedNecksCarryTheirCheckAgainstTheLinksInTheEstimate) {
  // The lattice above in air at 1 atm (k_s / k_f 573): its necks stay resolved in the graded eighth cell (links
  // carry no film). Two gradings of the same cell (neck_min_cells 1 and 8) gave 0.8035 +- 0.013 and 0.8355 +-
  // 0.010 W/(m K): estimates that did not cover each other. In vacuum the eighth cell's necks give 0.657 W/(m K)
  // against the linked block's 0.7153, and that difference is now in each estimate: each run's k_eff +- its
  // estimate must cover the other grading's k_eff (an independent discretization of the same cell).
  const std::string scene =
      "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [3, 3, 3]\nradius_m = 1e-3\ncontact_force_N = 35.1\n"
      "[solid]\nmaterial = \"ss304\"\n[fluid]\ngas = \"air\"\npressure_Pa = 101325\ntemperature_K = 300\n"
      "[boundary]\nkind = \"periodic\"\n";
  resolve::ResolveOptions coarse_necks, fine_necks;
  fine_necks.neck_min_cells = 8.0;
  const auto a = resolve_text(scene, coarse_necks), b = resolve_text(scene, fine_necks);
  for (const auto* r : {&a, &b}) {
    EXPECT_EQ(r->linked_necks, 0u);
    ASSERT_TRUE(r->neck_check.has_value());
    const auto& c = *r->neck_check;
    // The block's links meet the first-order form (the test above); the eighth cell's necks lie under them.
    EXPECT_LT(c.eighth_vacuum_W_per_mK, c.block_vacuum_W_per_mK);
    EXPECT_DOUBLE_EQ(c.added_W_per_mK,
                     std::abs(c.eighth_vacuum_W_per_mK - c.block_vacuum_W_per_mK) + c.block_error_estimate_W_per_mK);
    EXPECT_GE(r->k_eff.error_estimate, c.added_W_per_mK);
  }
  EXPECT_EQ(a.neck_check->block_vacuum_W_per_mK, b.neck_check->block_vacuum_W_per_mK);  // one block for both
  EXPECT_GT(std::abs(a.k_eff.value - b.k_eff.value), 0.02);  // the gradings differ by more than their levels show
  EXPECT_LE(std::abs(a.k_eff.value - b.k_eff.value), a.k_eff.error_estimate);
  EXPECT_LE(std::abs(a.k_eff.value - b.k_eff.value), b.k_eff.error_estimate);
  auto warns_resolved = [](const resolve::ResolveResult& r) {
    return std::any_of(r.warnings.begin(), r.warnings.end(),
                       [](const std::string& w) { return w.find("resolved as solid") != std::string::npos; });
  };
  EXPECT_FALSE(warns_resolved(a));  // the check stands in for the warning
  // Necks too wide for any link (a/R = 0.2 at 2246 N): no check, and the warning that the levels do not cover
  // them (measured: levels 2.217, 2.282, 2.325 W/(m K) rising, a resolved periodic block 1.756 to 2.182).
  std::string wide = scene;
  wide.replace(wide.find("35.1"), 4, "2246");
  const auto w = resolve_text(wide);
  EXPECT_FALSE(w.neck_check.has_value());
  EXPECT_TRUE(warns_resolved(w));
  // A cell apart has no necks and no check.
  resolve::ResolveOptions o;
  o.cells_per_diameter = 24.0;
  EXPECT_FALSE(
      resolve_text(std::string(scene).replace(scene.find("contact_force_N = 35.1"), 22, "spacing_m = 2.1e-3"), o)
          .neck_check.has_value());
}

// A slab bed of 2 x 2 x 4 spheres apart (no contacts) in air: the network's hot and cold layers are held
// at their temperatures, the heat balances, the free particles lie between, and the result has the
// network's k_eff beside.
const char* small_bed =
    "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [2, 2, 4]\nradius_m = 1e-3\nspacing_m = 2.2e-3\n"
    "[solid]\nmaterial = \"glass\"\n[fluid]\ngas = \"air\"\npressure_Pa = 1e7\ntemperature_K = 300\n"
    "[conduction]\nmodel = \"gap_integral\"\n[boundary]\nkind = \"slab\"\naxis = \"z\"\nhot_K = 310\ncold_K = 300\n";

TEST(Resolve, BedHoldsTheNetworksSetsAndBalancesItsHeat) {
  resolve::ResolveOptions o;
  o.cells_per_diameter = 12.0;
  const auto r = resolve_text(small_bed, o);
  ASSERT_TRUE(r.network_k_eff_W_per_mK.has_value());
  // Against an independent method: radical_face's network on the same bed, sets and gas (measured -1.9% of the
  // resolve at 96 cells per diameter, -1.6% at 12), within its documented 5% on spheres apart.
  std::string face = small_bed;
  face.replace(face.find("gap_integral"), 12, "radical_face");
  EXPECT_NEAR(run_text(face).keff.k_eff_W_per_mK / r.k_eff.value, 1.0, 0.05);
  for (const auto& level : r.levels) EXPECT_LT(level.energy_balance, 1e-6);
  ASSERT_EQ(r.particles.size(), 16u);
  for (const auto& p : r.particles) {
    if (p.role == "hot") {
      EXPECT_NEAR(p.resolved_K, 310.0, 1e-9);
    }
    if (p.role == "cold") {
      EXPECT_NEAR(p.resolved_K, 300.0, 1e-9);
    }
    if (p.role == "free") {
      EXPECT_GT(p.resolved_K, 300.0);
      EXPECT_LT(p.resolved_K, 310.0);
    }
  }
  // The two middle layers by symmetry: each free particle of the lower one is as far above 305 K as
  // its mirror image below.
  double lower = 0.0, upper = 0.0;
  for (const auto& p : r.particles)
    if (p.role == "free") (p.position_m[2] < 3e-3 ? lower : upper) += p.resolved_K - 305.0;
  EXPECT_NEAR(lower, -upper, 1e-6);
}

TEST(ResolveCli, WritesJsonTemperaturesAndVtkOrNothing) {
  TempDir dir;
  const auto scene = dir.write("bed.toml", small_bed);
  const auto json = dir.path() / "r.json", temps = dir.path() / "t.csv", vtk = dir.path() / "f.vti";
  Outcome o = run_cli("resolve " + scene.string() + " --cells-per-diameter 8 --levels 2 -q --json " + json.string() +
                          " --temperatures " + temps.string() + " --vtk " + vtk.string(),
                      dir.path() / "err");
  ASSERT_EQ(o.exit_code, 0);
  std::ifstream in(json);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["levels"].size(), 2u);
  EXPECT_GT(j["k_eff_W_per_mK"].get<double>(), 0.0);
  EXPECT_TRUE(j.contains("network"));
  std::ifstream t(temps);
  std::string header;
  std::getline(t, header);
  EXPECT_EQ(header, "particle,x_m,y_m,z_m,radius_m,role,temperature_K,network_temperature_K");
  std::ifstream v(vtk);
  const std::string xml((std::istreambuf_iterator<char>(v)), std::istreambuf_iterator<char>());
  std::string why;
  EXPECT_TRUE(well_formed(xml, why)) << why;
  EXPECT_NE(xml.find("ImageData"), std::string::npos);
  // Too coarse: exit 1, the reason, and no file.
  const auto json2 = dir.path() / "r2.json";
  o = run_cli("resolve " + scene.string() + " --cells-per-diameter 3 -q --json " + json2.string(), dir.path() / "err2");
  EXPECT_EQ(o.exit_code, 1);
  std::ifstream err(dir.path() / "err2");
  const std::string message((std::istreambuf_iterator<char>(err)), std::istreambuf_iterator<char>());
  EXPECT_NE(message.find("fewer than 4 cells across the smallest particle"), std::string::npos) << message;
  EXPECT_FALSE(std::filesystem::exists(json2));
}

}  // namespace
