// The interior k_eff: the heat flow over the mean gradient fitted away from the sets and walls is the bed's
// own conductivity, independent of the bed's length where the set-based value is not.
#include <gtest/gtest.h>

#include "csv_support.hpp"
#include "test_support.hpp"
#include "tpdnet/output/sweep_output.hpp"
#include "tpdnet/run/sweep.hpp"

namespace tpdnet::test {
namespace {

std::string slab(const std::string& cells, const std::string& model, const std::string& fluid = "") {
  std::string toml = lattice_scene("sc", cells, 1e-3, 1.0, "z", "ss304", model);
  toml.insert(toml.find("[boundary]"), fluid);
  return toml;
}

TEST(InteriorKeff, TheSeedsChainIsExactInTheInteriorAsBetweenTheSets) {
  // vargas2002 on a touching sc slab in vacuum: one chain per column, k = H / (2r) exactly at any length, so the
  // interior fit (a straight line through the chain's temperatures) gives it too, with no scatter.
  const RunResult r = run_text(slab("[7, 7, 12]", "vargas2002"));
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r.interior_fit.available) << r.interior_fit.note;
  EXPECT_EQ(r.interior_fit.particles, 9u * 8u);  // 3 x 3 columns clear of the sides, 8 layers clear of the sets
  EXPECT_NEAR(r.interior_fit.k_eff_W_per_mK / r.keff.k_eff_W_per_mK, 1.0, 1e-9);
  EXPECT_LT(r.interior_fit.standard_error_W_per_mK, 1e-9 * r.interior_fit.k_eff_W_per_mK);
}

TEST(InteriorKeff, RadicalFacesInteriorValueDoesNotDependOnTheLayerCount) {
  // Issue 36: with the held spheres ideal conductors, radical_face's set-based k_eff of a touching sc slab
  // depends on the slab's length (11 layers +7.2% over the exact H/(2r)); its interior k_eff does not (to 1e-6).
  const std::string air = "[fluid]\ngas = \"air\"\npressure_Pa = 101325\n";
  const RunResult short_slab = run_text(slab("[7, 7, 12]", "radical_face", air));
  const RunResult long_slab = run_text(slab("[7, 7, 40]", "radical_face", air));
  ASSERT_TRUE(short_slab.interior_fit.available && long_slab.interior_fit.available);
  EXPECT_NEAR(short_slab.interior_fit.k_eff_W_per_mK / long_slab.interior_fit.k_eff_W_per_mK, 1.0, 1e-6);
  EXPECT_GT(std::abs(short_slab.keff.k_eff_W_per_mK / long_slab.keff.k_eff_W_per_mK - 1.0), 1e-2);
}

TEST(InteriorKeff, TheSweepTableCarriesItBesideTheSetBasedValue) {
  // Each point's k_eff_interior_W_per_mK is the same scene's run alone.
  TempDir dir;
  const Scene base =
      parse_scene(slab("[7, 7, 12]", "radical_face", "[fluid]\ngas = \"air\"\npressure_Pa = 100\n"), "t.toml", ".");
  const SweepResult sweep =
      run_sweep(base, MaterialLibrary::builtin(), SweepSpec{"fluid.pressure_Pa", SweepSpacing::values, {1e2, 1e5}});
  write_sweep_csv(sweep, dir.path() / "s.csv");
  const CsvTable table = read_csv_table(dir.path() / "s.csv");
  ASSERT_TRUE(table.has("k_eff_interior_W_per_mK"));
  const std::vector<double> pressures_Pa{1e2, 1e5};
  for (std::size_t k = 0; k < pressures_Pa.size(); ++k) {
    Scene alone = base;
    set_scene_number(alone, "fluid.pressure_Pa", pressures_Pa[k]);
    const RunResult r = run_scene(alone, MaterialLibrary::builtin());
    ASSERT_TRUE(r.interior_fit.available);
    EXPECT_NEAR(table.number(k, "k_eff_interior_W_per_mK") / r.interior_fit.k_eff_W_per_mK, 1.0, 1e-9)
        << pressures_Pa[k];
  }
}

TEST(InteriorKeff, AThinBedOrAPeriodicCellHasNone) {
  const RunResult thin = run_text(slab("[7, 7, 4]", "vargas2002"));
  ASSERT_TRUE(thin.ok());
  EXPECT_FALSE(thin.interior_fit.available);
  EXPECT_NE(thin.interior_fit.note.find("too thin"), std::string::npos) << thin.interior_fit.note;
  const RunResult cell = run_text(
      "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [3, 3, 3]\nradius_m = 1e-3\ncontact_force_N = 1.0\n"
      "[solid]\nmaterial = \"ss304\"\n[boundary]\nkind = \"periodic\"\n");
  EXPECT_FALSE(cell.interior_fit.available);
}

}  // namespace
}  // namespace tpdnet::test
