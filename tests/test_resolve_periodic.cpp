// The resolved solve of a bed's periodic cell (issue 36): a random DEM cell at k_s = k_f gives k_f (the
// continuum gas) and loses the exact first-order share of the temperature jump; an sc lattice written as a
// periodic file bed, shifted against the grid, matches Kushch's multipole values (Micromechanics of
// Composites, Elsevier 2013, Table 3.1; data/reference/kushch2013.csv) with an estimate that covers its error.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "scene/scene_bed.hpp"
#include "test_support.hpp"
#include "tpdnet/resolve/resolve.hpp"

namespace tpdnet::test {
namespace {

constexpr double air_k_300K = 0.0262;  // data/fluids.toml at 300 K

std::string dem_cell(double pressure_Pa) {
  return "[packing]\nsource = \"dem\"\ngenerator = \"periodic3d\"\nparticles = 200\nradius_m = 1e-3\n"
         "radius_spread = 0.2\nseed = 5\n[solid]\nmaterial = \"glass\"\nconductivity_W_per_mK = 0.0262\n"
         "[fluid]\ngas = \"air\"\npressure_Pa = " +
         num(pressure_Pa) + "\ntemperature_K = 300\n[boundary]\nkind = \"periodic\"\naxis = \"x\"\n";
}

TEST(ResolvePeriodic, ARandomCellAtKsEqualKfGivesKfAndTheJumpsExactShare) {
  resolve::ResolveOptions o;
  o.cells_per_diameter = 8.0;
  o.levels = 2;
  o.omit_necks = true;  // Hertz radii of micrometres; at k_s = k_f they change nothing
  o.temperature_jump = false;
  const Scene continuum = parse_scene(dem_cell(1e7), "cell.toml", ".");
  const auto r = resolve::resolve_scene(continuum, MaterialLibrary::builtin(), o);
  for (const auto& level : r.levels) {
    EXPECT_NEAR(level.k_eff_W_per_mK / air_k_300K, 1.0, 1e-8);
    EXPECT_LT(level.energy_balance, 1e-7);
  }
  // With the jump at 1e5 Pa (g = 1.27e-7 m): to first order in g / r, -(g / V) * sum of 4 pi r_i^2 / 3 over the
  // spheres (the uniform field's energy in the interface resistance), here -7.167e-5. Measured at 16 cells
  // per diameter: -7.163e-5, levels -7.161e-5, -7.162e-5, -7.163e-5.
  o.temperature_jump = true;
  o.cells_per_diameter = 16.0;
  const Scene rarefied = parse_scene(dem_cell(1e5), "cell.toml", ".");
  const auto j = resolve::resolve_scene(rarefied, MaterialLibrary::builtin(), o);
  const dem::GeneratedBed bed = settle_scene_bed(rarefied, MaterialLibrary::builtin());
  double surface = 0.0;
  for (const auto& p : bed.packing.particles) surface += 4.0 * std::numbers::pi * p.radius_m * p.radius_m / 3.0;
  const Vec3& L = bed.packing.box.length_m;
  const double first_order = -j.wall_jump_m * surface / (L[0] * L[1] * L[2]);
  EXPECT_NEAR(first_order, -7.2e-5, 0.5e-5);
  EXPECT_NEAR((j.k_eff.value / air_k_300K - 1.0) / first_order, 1.0, 0.02);
}

TEST(ResolvePeriodic, AShiftedScLatticeAsAFileBedMatchesKushch) {
  // 27 spheres (c = 0.5) written as a CSV bed with periodic_box_m, their centres at (0.3, 0.6, 0.45) of a
  // lattice cell from the grid's origin: nothing of the unit cell's mirror planes. Measured at 24 cells per
  // diameter (32, 48 and 72 cells a side): -0.30% +- 1.2% at k_s/k_f = 10, -0.04% +- 2.5% at 1000 (not
  // asymptotic: the finest level with the guess).
  TempDir dir;
  const double r = 0.5e-3, a = r * std::cbrt(4.0 * std::numbers::pi / (3.0 * 0.5));
  std::ofstream csv(dir.path() / "sc.csv");
  csv << "x_m,y_m,z_m,radius_m\n";
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        csv << num((i + 0.3) * a) << "," << num((j + 0.6) * a) << "," << num((k + 0.45) * a) << "," << num(r) << "\n";
  csv.close();
  for (const double alpha : {10.0, 1000.0}) {
    const std::string text = "[packing]\nsource = \"file\"\npath = \"sc.csv\"\nperiodic_box_m = [" + num(3 * a) + ", " +
                             num(3 * a) + ", " + num(3 * a) +
                             "]\n[solid]\nmaterial = \"glass\"\nconductivity_W_per_mK = " + num(alpha * air_k_300K) +
                             "\n[fluid]\ngas = \"air\"\npressure_Pa = 1e7\ntemperature_K = 300\n[boundary]\nkind = "
                             "\"periodic\"\n";
    const Scene scene = parse_scene(text, (dir.path() / "sc.toml").string(), dir.path());
    resolve::ResolveOptions o;
    o.cells_per_diameter = 24.0;
    const auto res = resolve::resolve_scene(scene, MaterialLibrary::builtin(), o);
    const double exact = kushch_k_over_km("sc", 0.5, alpha), value = res.k_eff.value / air_k_300K;
    EXPECT_NEAR(value / exact, 1.0, 0.005) << alpha;
    EXPECT_GE(res.k_eff.error_estimate / air_k_300K, std::abs(value - exact)) << alpha;
    EXPECT_TRUE(res.network_k_eff_W_per_mK.has_value());
    for (const auto& level : res.levels) EXPECT_LT(level.energy_balance, 1e-6) << alpha;
  }
}

TEST(ResolvePeriodic, ANearlyTouchingLatticeInAGasFindsItsFilmsAtAnyShift) {
  // Steel spheres 1e-4 R apart in air at 1 atm (k_s/k_f 573): most of the heat crosses where the gap is thinner
  // than a cell. The sc lattice as a periodic file bed, one level of 16 cells per diameter, with its contacts on
  // the cell's faces (centres at 0.5 of a lattice cell) and off them (0.3, 0.6, 0.45), against the graded
  // unit cell (0.29862 +- 0.001 W/(m K)). Measured: 0.29290 and 0.29069 (-1.9%, -2.7%; 0.8% apart). The faces'
  // centre lines alone (--centre-line-films) gave 0.2518 and 0.2913 (15% apart); before, the wrap faces missed
  // the images that end just below the cell's low faces (0.2061 on the faces).
  TempDir dir;
  const double r = 1e-3, spacing = 2.0 * r * (1.0 + 1e-4);
  auto resolved = [&](const std::string& packing, const resolve::ResolveOptions& o) {
    const std::string text = packing +
                             "[solid]\nmaterial = \"ss304\"\n[fluid]\ngas = \"air\"\npressure_Pa = 101325\n"
                             "temperature_K = 300\n[boundary]\nkind = \"periodic\"\n";
    const Scene scene = parse_scene(text, (dir.path() / "s.toml").string(), dir.path());
    return resolve::resolve_scene(scene, MaterialLibrary::builtin(), o);
  };
  const auto cell =
      resolved("[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [3, 3, 3]\nradius_m = " + num(r) +
                   "\nspacing_m = " + num(spacing) + "\n",
               resolve::ResolveOptions{});
  EXPECT_LT(cell.k_eff.error_estimate, 0.005 * cell.k_eff.value);
  std::vector<double> bed_values;
  for (const Vec3 shift : {Vec3{0.5, 0.5, 0.5}, Vec3{0.3, 0.6, 0.45}}) {
    std::ofstream csv(dir.path() / "sc.csv");
    csv << "x_m,y_m,z_m,radius_m\n";
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k)
          csv << num((i + shift[0]) * spacing) << "," << num((j + shift[1]) * spacing) << ","
              << num((k + shift[2]) * spacing) << "," << num(r) << "\n";
    csv.close();
    resolve::ResolveOptions o;
    o.cells_per_diameter = 16.0;
    o.levels = 1;
    const std::string L = num(3.0 * spacing);
    const auto bed = resolved(
        "[packing]\nsource = \"file\"\npath = \"sc.csv\"\nperiodic_box_m = [" + L + ", " + L + ", " + L + "]\n", o);
    bed_values.push_back(bed.k_eff.value);
    EXPECT_NEAR(bed.k_eff.value / cell.k_eff.value, 1.0, 0.03) << shift[0];
  }
  EXPECT_NEAR(bed_values[0] / bed_values[1], 1.0, 0.015);
}

}  // namespace
}  // namespace tpdnet::test
