// The resolved solve's temperature jump (shared g / k_g at every solid-gas surface) against exact answers:
// concentric spheres at every orientation, a thin gap between them (the parallel faces' k_g / (1 + M/l)),
// the first-order change of a uniform medium, -(solid fraction) g / r, for any arrangement, and a dilute
// cell against the equivalent sphere without the jump; and that the jump is the network's own M / 2.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_support.hpp"
#include "tpdnet/resolve/resolve.hpp"
#include "tpdnet/run/run.hpp"

namespace {

using namespace tpdnet;
using namespace tpdnet::test;

constexpr double air_k_300K = 0.0262;  // data/fluids.toml at 300 K

// A sphere of radius r1 held hot inside a solid shell beyond r2 held cold, gas of k_g = 1 between, the jump g
// at both walls; solids of 1e6 k_g (isothermal). Heat flow per kelvin, exactly (Kennard's jump on both walls):
// Q = 4 pi k_g / (1/r1 - 1/r2 + g/r1^2 + g/r2^2).
struct Concentric {
  double r1, r2, g;
  double exact() const { return 4.0 * std::numbers::pi / (1.0 / r1 - 1.0 / r2 + g / (r1 * r1) + g / (r2 * r2)); }
  resolve::ResolveResult solve(double cells_per_diameter) const {
    resolve::Geometry geometry;
    geometry.spheres.push_back({{0.0, 0.0, 0.0}, r1, 1e6, -1, +1});
    geometry.shell = {{0.0, 0.0, 0.0}, r2, 1e6, -1};
    geometry.fluid_conductivity_W_per_mK = 1.0;
    geometry.wall_jump_m = g;
    geometry.domain.lo = {-r2, -r2, -r2};
    geometry.domain.hi = {r2, r2, r2};
    geometry.mean_diameter_m = 2.0 * r1;
    resolve::ResolveOptions o;
    o.cells_per_diameter = cells_per_diameter;
    return resolve::resolve_geometry(geometry, 1.0, 0.0, 1.0, o);  // k_eff = Q per kelvin
  }
};

TEST(ResolveJump, ConcentricSpheresGiveTheExactHeatFlowAtEveryOrientation) {
  // The jump lowers Q by 33% (g = r1 / 5) and 71% (g = r1); the 1 / |n_a| weight of each crossing makes the
  // staircase converge to it (first order). Measured at 64 cells per diameter: +0.08% +- 0.47% and +0.15% +- 0.70%.
  for (const double g_over_r1 : {0.2, 1.0}) {
    const Concentric c{0.5, 1.0, 0.5 * g_over_r1};
    const auto r = c.solve(64.0);
    const std::string what = "g/r1 " + num(g_over_r1);
    EXPECT_TRUE(r.k_eff.asymptotic) << what << ": " << r.k_eff.not_asymptotic;
    EXPECT_NEAR(r.k_eff.value / c.exact(), 1.0, 0.01) << what;
    EXPECT_GE(r.k_eff.error_estimate, std::abs(r.k_eff.value - c.exact())) << what;
    const double without_jump = Concentric{c.r1, c.r2, 0.0}.exact();
    EXPECT_GT(std::abs(r.k_eff.value - without_jump), 10.0 * r.k_eff.error_estimate) << what;
  }
}

TEST(ResolveJump, AThinGapBetweenConcentricSpheresIsTheParallelFacesRarefiedGap) {
  // r2 = 1.2 r1: a gap l = r1 / 5 between nearly parallel faces, M = 2 g = 5 l. The exact Q is the parallel
  // faces' k_g / (1 + M / l) over the mean area 4 pi r1 r2 but for the walls' unequal areas, which add
  // g (l / (r1 r2))^2 to the sum in its denominator (-1.4% here). Measured at 96 cells per diameter (5.8 cells
  // across the gap): -0.08% +- 1.3%, the finest level -1.1%.
  const Concentric c{0.5, 0.6, 0.25};
  const double parallel = 4.0 * std::numbers::pi * c.r1 * c.r2 / (c.r2 - c.r1) / (1.0 + 2.0 * c.g / (c.r2 - c.r1));
  EXPECT_NEAR(c.exact() / parallel, 1.0 - 0.0137, 1e-3);
  const auto r = c.solve(96.0);
  EXPECT_NEAR(r.k_eff.value / c.exact(), 1.0, 0.02);
  EXPECT_GE(r.k_eff.error_estimate, std::abs(r.k_eff.value - c.exact()));
  EXPECT_NEAR(r.levels.back().k_eff_W_per_mK / c.exact(), 1.0, 0.02);
}

std::string cell_scene(const std::string& kind, double spacing_m, double k_solid, double pressure_Pa) {
  return "[packing]\nsource = \"lattice\"\nlattice = \"" + kind +
         "\"\ncells = [3, 3, 3]\nradius_m = 0.5e-3\nspacing_m = " + num(spacing_m) +
         "\n[solid]\nmaterial = \"glass\"\nconductivity_W_per_mK = " + num(k_solid) +
         "\n[fluid]\ngas = \"air\"\npressure_Pa = " + num(pressure_Pa) +
         "\ntemperature_K = 300\n[boundary]\nkind = \"periodic\"\n";
}

resolve::ResolveResult resolve_text(const std::string& toml, const resolve::ResolveOptions& options) {
  return resolve::resolve_scene(parse_scene(toml, "test.toml", "."), MaterialLibrary::builtin(), options);
}

TEST(ResolveJump, AUniformMediumLosesTheSolidFractionTimesGOverR) {
  // k_s = k_f: the field without the jump is uniform, so to first order in g / r the jump's interface
  // resistance lowers k_eff by its energy in that field, (g / V) * integral of n_z^2 over the surfaces =
  // c g / r for any arrangement of spheres of radius r (solid fraction c). At 1e5 Pa g / r = 2.5e-4. Measured
  // at 48 cells per diameter: sc -0.3%, fcc -0.4% of it. A weight 1 / |n_a| on every crossing would give 3 times it.
  for (const std::string kind : {"sc", "fcc"}) {
    resolve::ResolveOptions o;
    o.cells_per_diameter = 48.0;
    const double spacing = 1.1e-3, r = 0.5e-3;
    const auto res = resolve_text(cell_scene(kind, spacing, air_k_300K, 1e5), o);
    const double edge = kind == "sc" ? spacing : std::sqrt(2.0) * spacing, per_cell = kind == "sc" ? 1.0 : 4.0;
    const double c = per_cell * 4.0 / 3.0 * std::numbers::pi * r * r * r / (edge * edge * edge);
    const double first_order = -c * res.wall_jump_m / r;
    EXPECT_NEAR(res.wall_jump_m / r, 2.5e-4, 0.1e-4);
    EXPECT_NEAR((res.k_eff.value / air_k_300K - 1.0) / first_order, 1.0, 0.01) << kind;
  }
}

TEST(ResolveJump, ADiluteCellIsTheEquivalentSphereWithoutTheJump) {
  // A sphere with the interface resistance g / k_g seen from outside through its dipole, the only term of a
  // dilute cell: a sphere of k_s / (1 + g k_s / (r k_g)) without it (the l = 1 case of k_s / (1 + l g k_s /
  // (r k_g)) for a surface harmonic of degree l). sc at c = 0.125, k_s / k_g = 10, g / r = 0.1 (254 Pa): the
  // equivalent k_s / k_g = 5. Measured at 64 cells per diameter: +0.13% (estimates +-0.24% and +-0.05%).
  resolve::ResolveOptions o;
  o.cells_per_diameter = 64.0;
  const double spacing = 1.6119919e-3, r = 0.5e-3, k_s = 10.0 * air_k_300K;
  const auto with_jump = resolve_text(cell_scene("sc", spacing, k_s, 254.0), o);
  EXPECT_NEAR(with_jump.wall_jump_m / r, 0.1, 0.001);
  const double equivalent = k_s / (1.0 + with_jump.wall_jump_m * k_s / (r * air_k_300K));
  o.temperature_jump = false;
  const auto without = resolve_text(cell_scene("sc", spacing, equivalent, 1e7), o);
  EXPECT_NEAR(with_jump.k_eff.value / without.k_eff.value, 1.0, 0.005);
  EXPECT_LE(std::abs(with_jump.k_eff.value - without.k_eff.value),
            with_jump.k_eff.error_estimate + without.k_eff.error_estimate);
  // The jump matters here: the sphere of k_s itself conducts 6% more.
  const auto plain = resolve_text(cell_scene("sc", spacing, k_s, 1e7), o);
  EXPECT_GT(plain.k_eff.value / with_jump.k_eff.value, 1.04);
}

TEST(ResolveJump, TheJumpIsTheNetworksAndVanishesInADenseGas) {
  // The bed's jump is the network's M over its two walls; at 10 MPa (g / r = 2.5e-6) it changes a cell of
  // spheres 0.1 mm apart at k_s / k_g = 100 by -1.1e-5 (Kushch's continuum values hold); --no-temperature-jump
  // drops it and says so.
  const std::string bed =
      "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [2, 2, 4]\nradius_m = 1e-3\nspacing_m = 2.2e-3\n"
      "[solid]\nmaterial = \"glass\"\n[fluid]\ngas = \"air\"\npressure_Pa = 1000\ntemperature_K = 300\n"
      "[conduction]\nmodel = \"gap_integral\"\n[boundary]\nkind = \"slab\"\naxis = \"z\"\nhot_K = 310\ncold_K = 300\n";
  resolve::ResolveOptions o;
  o.cells_per_diameter = 12.0;
  o.levels = 2;
  const Scene scene = parse_scene(bed, "bed.toml", ".");
  const auto r = resolve::resolve_scene(scene, MaterialLibrary::builtin(), o);
  const RunResult net = run_scene(scene, MaterialLibrary::builtin());
  EXPECT_GT(net.fluid.jump_distance_m, 0.0);
  EXPECT_DOUBLE_EQ(r.wall_jump_m, 0.5 * net.fluid.jump_distance_m);

  resolve::ResolveOptions cell;
  cell.cells_per_diameter = 32.0;
  const auto dense = resolve_text(cell_scene("sc", 1.1e-3, 100.0 * air_k_300K, 1e7), cell);
  cell.temperature_jump = false;
  const auto continuum = resolve_text(cell_scene("sc", 1.1e-3, 100.0 * air_k_300K, 1e7), cell);
  EXPECT_EQ(continuum.wall_jump_m, 0.0);
  EXPECT_GT(dense.wall_jump_m, 0.0);
  EXPECT_NEAR(dense.k_eff.value / continuum.k_eff.value, 1.0, 1e-4);
  EXPECT_LT(dense.k_eff.value, continuum.k_eff.value);
  bool said = false;
  for (const auto& w : continuum.warnings) said = said || w.find("--no-temperature-jump") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(ResolveJump, PastTheSlipRegimeAtTheParticlesScaleTheSceneIsRefused) {
  // M/d = 0.025 at 1 kPa (warned of), 0.25 at 100 Pa: refused, naming the key and the pressure it holds from.
  // (At 10 Pa the continuum-with-jump gas gave 0.0172 W/(m K) on this cell against the network's 0.0091: the
  // insulated spheres' pore conduction, not a vanishing gas.)
  resolve::ResolveOptions o;
  o.cells_per_diameter = 24.0;
  o.levels = 2;
  const auto warned = resolve_text(cell_scene("sc", 1.1e-3, 100.0 * air_k_300K, 1e3), o);
  bool said = false;
  for (const auto& w : warned.warnings) said = said || w.find("rarefied at the particles' scale") != std::string::npos;
  EXPECT_TRUE(said);
  try {
    resolve_text(cell_scene("sc", 1.1e-3, 100.0 * air_k_300K, 100.0), o);
    FAIL() << "no refusal at M/d = 0.25";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("[fluid] pressure_Pa"), std::string::npos) << what;
    EXPECT_NE(what.find("slip regime"), std::string::npos) << what;
    EXPECT_NE(what.find("from pressure_Pa = 254"), std::string::npos) << what;
  }
}

}  // namespace
