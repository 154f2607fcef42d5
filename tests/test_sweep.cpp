// Sweeps: every point equals the same scene run alone, and the symbolic analysis runs once.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "base/csv.hpp"
#include "csv_support.hpp"
#include "test_support.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/output/sweep_output.hpp"
#include "tpdnet/physics/correlations.hpp"
#include "tpdnet/run/sweep.hpp"

namespace tpdnet::test {
namespace {

const std::string base_text =
    lattice_scene("hex2d", "[12, 14]", 3e-3, 3.0, "y") + "[fluid]\ngas = \"co2\"\npressure_Pa = 100\n";

// `sweep` receives the sweep's result.
void expect_sweep_matches_single_runs(const Scene& base, const std::string& key, const std::vector<double>& values,
                                      SweepResult& sweep, double tolerance = 1e-12) {
  const MaterialLibrary lib = MaterialLibrary::builtin();
  SweepSpec spec{key, SweepSpacing::values, values};
  sweep = run_sweep(base, lib, spec);
  ASSERT_EQ(sweep.rows.size(), values.size());
  EXPECT_EQ(sweep.analyses, static_cast<int>(sweep.threads)) << "one symbolic factorization per thread";
  for (std::size_t k = 0; k < values.size(); ++k) {
    Scene s = base;
    set_scene_number(s, key, values[k]);
    const RunResult single = run_scene(s, lib);
    ASSERT_TRUE(single.ok() && sweep.rows[k].ok);
    EXPECT_NEAR(sweep.rows[k].keff.k_eff_W_per_mK / single.keff.k_eff_W_per_mK, 1.0, tolerance)
        << key << " = " << values[k];
    EXPECT_NEAR(sweep.rows[k].keff.breakdown.gas, single.keff.breakdown.gas, tolerance);
  }
}

void expect_sweep_matches_single_runs(const std::string& text, const std::string& key,
                                      const std::vector<double>& values) {
  SweepResult sweep;
  expect_sweep_matches_single_runs(parse_scene(text, "t.toml", "."), key, values, sweep);
}

TEST(Sweep, PressurePointsEqualSingleRuns) {
  expect_sweep_matches_single_runs(base_text, "fluid.pressure_Pa", parse_sweep_range("1:1e5:7", SweepSpacing::log));
}

TEST(Sweep, ContactForcePointsEqualSingleRuns) {
  expect_sweep_matches_single_runs(base_text, "packing.contact_force_N", {0.5, 3.0, 30.0});
}

TEST(Sweep, SaturationPointsEqualSingleRuns) {
  const std::string wet =
      lattice_scene("sc", "[5, 5, 5]", 3e-3, 3.0, "z") + "[fluid]\nliquid = \"water\"\nsaturation = 0.01\n";
  expect_sweep_matches_single_runs(wet, "fluid.saturation", {0.005, 0.02, 0.05});
}

// 3-D beds of more than 1 000 free nodes sweep with pcg-ic: each point refactorizes and starts CG from
// the Galerkin projection onto the earlier points' solutions, converged to the same relative residual
// (1e-12) as a cold start.
TEST(Sweep, ThreeDimensionalDemBedWarmStartsEqualSingleRuns) {
  // The shipped DEM bed: conductances differ pair by pair, so a new pressure moves the temperatures and
  // the warm-started CG has real work to do.
  const Scene base = load_scene(std::filesystem::path(TPDNET_SOURCE_DIR) / "data/scenes/coaxial3d_ss304_10kg_air.toml");
  SweepResult sweep;
  expect_sweep_matches_single_runs(base, "fluid.pressure_Pa", {10.0, 1000.0, 101325.0}, sweep, 1e-10);
  EXPECT_EQ(sweep.solver, "pcg-ic");
}

// Two threads solve the points from both ends, each warm-started along its own run: every point equals
// the one-thread sweep's, which equals single runs (above). On the shipped DEM bed, where CG has work.
TEST(Sweep, TwoThreadsFromBothEndsEqualOneThread) {
  const Scene base = load_scene(std::filesystem::path(TPDNET_SOURCE_DIR) / "data/scenes/coaxial3d_ss304_10kg_air.toml");
  const MaterialLibrary lib = MaterialLibrary::builtin();
  SweepSpec spec{"fluid.pressure_Pa", SweepSpacing::log, parse_sweep_range("1:101325:12", SweepSpacing::log)};
  spec.threads = 1;
  const SweepResult one = run_sweep(base, lib, spec);
  spec.threads = 2;
  std::vector<std::size_t> reported;
  const SweepResult two = run_sweep(base, lib, spec, [&](std::size_t done, std::size_t total) {
    EXPECT_EQ(total, 12u);
    reported.push_back(done);
  });
  EXPECT_EQ(one.threads, 1u);
  EXPECT_EQ(two.threads, 2u);
  EXPECT_EQ(two.analyses, 2);
  ASSERT_EQ(two.rows.size(), 12u);
  for (std::size_t k = 0; k < 12; ++k) {
    ASSERT_TRUE(one.rows[k].ok && two.rows[k].ok);
    EXPECT_EQ(two.rows[k].value, one.rows[k].value);
    EXPECT_NEAR(two.rows[k].keff.k_eff_W_per_mK / one.rows[k].keff.k_eff_W_per_mK, 1.0, 1e-10) << k;
    EXPECT_LT(two.rows[k].relative_residual, 1e-11);
  }
  EXPECT_EQ(reported, (std::vector<std::size_t>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}));  // in order, once each
}

TEST(Sweep, ThreeDimensionalForcePointsRecomputeContactRadii) {
  // A pressure sweep keeps the Hertz contact radii; a force sweep must not (each point equals a fresh run).
  const std::string text =
      lattice_scene("sc", "[12, 12, 12]", 3e-3, 3.0, "z") + "[fluid]\ngas = \"air\"\npressure_Pa = 1000\n";
  const Scene base = parse_scene(text, "t.toml", ".");
  SweepResult sweep;
  expect_sweep_matches_single_runs(base, "packing.contact_force_N", {0.5, 3.0, 30.0}, sweep);
  EXPECT_EQ(sweep.solver, "pcg-ic");
  expect_sweep_matches_single_runs(base, "fluid.pressure_Pa", {10.0, 1e4, 1e5}, sweep);
}

TEST(Sweep, RangesAndBadKeys) {
  const auto log = parse_sweep_range("1:1e4:5", SweepSpacing::log);
  ASSERT_EQ(log.size(), 5u);
  EXPECT_EQ(log.front(), 1.0);
  EXPECT_NEAR(log[1], 10.0, 1e-12);
  EXPECT_EQ(log.back(), 1e4);
  EXPECT_EQ(parse_sweep_range("0:1:3", SweepSpacing::lin), (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(parse_sweep_range("3,1.5,2e3", SweepSpacing::values), (std::vector<double>{3.0, 1.5, 2e3}));
  EXPECT_THROW(parse_sweep_range("0:10:5", SweepSpacing::log), Error);
  EXPECT_THROW(parse_sweep_range("1:10", SweepSpacing::lin), Error);
  EXPECT_THROW(parse_sweep_range("1,x", SweepSpacing::values), Error);
  const Scene base = parse_scene(base_text, "t.toml", ".");
  const MaterialLibrary lib = MaterialLibrary::builtin();
  EXPECT_THROW(run_sweep(base, lib, SweepSpec{"packing.radius_m", SweepSpacing::values, {1.0}}), Error);
  EXPECT_THROW(run_sweep(base, lib, SweepSpec{"fluid.pressure_Pa", SweepSpacing::values, {10.0, -1.0}}), Error);
}

TEST(Sweep, CsvHasOneRowPerPoint) {
  TempDir dir;
  const Scene base = parse_scene(base_text, "t.toml", ".");
  const SweepResult sweep = run_sweep(base, MaterialLibrary::builtin(),
                                      SweepSpec{"fluid.pressure_Pa", SweepSpacing::log, {1.0, 10.0, 100.0}});
  write_sweep_csv(sweep, dir.path() / "s.csv");
  std::ifstream in(dir.path() / "s.csv");
  std::string header, line;
  std::getline(in, header);
  // The 12 x 14 bed has an interior: its k_eff and standard error follow the set-based value.
  EXPECT_EQ(header.rfind("fluid.pressure_Pa,k_eff_W_per_mK,k_eff_interior_W_per_mK,"
                         "k_eff_interior_standard_error_W_per_mK,contact_fraction,gas_fraction,liquid_fraction",
                         0),
            0u)
      << header;
  EXPECT_NE(header.find("zbs_W_per_mK"), std::string::npos);
  int rows = 0;
  double previous = 0.0;
  while (std::getline(in, line)) {
    ++rows;
    const double k = std::stod(line.substr(line.find(',') + 1));
    EXPECT_GT(k, previous);  // k_eff rises with pressure
    previous = k;
  }
  EXPECT_EQ(rows, 3);
}

TEST(Sweep, CsvCarriesHadleyBesideZbs) {
  // Hadley's correlation (MODELS.md) sits beside ZBS in the table as in the JSON: on an sc bed (porosity 0.476,
  // inside its fit) each row's hadley_W_per_mK is the correlation at that row's conductivities and porosity.
  TempDir dir;
  const Scene base = parse_scene(
      lattice_scene("sc", "[4, 4, 6]", 1e-3, 1.0, "z") + "[fluid]\ngas = \"air\"\npressure_Pa = 100\n", "t.toml", ".");
  const SweepResult sweep =
      run_sweep(base, MaterialLibrary::builtin(), SweepSpec{"fluid.pressure_Pa", SweepSpacing::values, {1e3, 1e5}});
  write_sweep_csv(sweep, dir.path() / "s.csv");
  const CsvTable table = read_csv_table(dir.path() / "s.csv");
  const std::size_t column = table.column("hadley_W_per_mK");
  EXPECT_EQ(table.names.at(column - 1), "zbs_W_per_mK");
  ASSERT_EQ(table.rows.size(), sweep.rows.size());
  for (std::size_t k = 0; k < sweep.rows.size(); ++k) {
    const auto& c = sweep.rows[k].correlations;
    ASSERT_TRUE(c.applicable);
    const auto expected = correlations::hadley_W_per_mK(c.solid_W_per_mK, c.fluid_W_per_mK, c.porosity);
    ASSERT_TRUE(expected.has_value());
    EXPECT_NEAR(table.number(k, "hadley_W_per_mK") / *expected, 1.0, 1e-9);
  }
}

TEST(Sweep, NormalizedColumnsCarryTheBedsOneRatio) {
  // [boundary] normalize: the uniform medium's ratio is the bed's, computed once; each point's k_eff over it.
  std::string text = lattice_scene("sc", "[3, 3, 5]", 1e-3, 1.0, "z") + "[fluid]\ngas = \"air\"\npressure_Pa = 100\n";
  text.insert(text.find("[boundary]\n") + 11, "normalize = true\n");
  TempDir dir;
  const SweepResult sweep = run_sweep(parse_scene(text, "t.toml", "."), MaterialLibrary::builtin(),
                                      SweepSpec{"fluid.pressure_Pa", SweepSpacing::log, {10.0, 1e3, 1e5}});
  write_sweep_csv(sweep, dir.path() / "s.csv");
  detail::CsvReader csv(dir.path() / "s.csv");
  const int k = csv.required_column("k_eff_W_per_mK"), r = csv.required_column("uniform_medium_ratio"),
            n = csv.required_column("k_eff_normalized_W_per_mK");
  int rows = 0;
  while (csv.next()) {
    ++rows;
    EXPECT_NEAR(csv.number(r, "r") / *sweep.uniform_medium_ratio, 1.0, 1e-10);  // 12 digits
    EXPECT_GT(csv.number(r, "r"), 1.0);  // the isothermal end layers reach past their centres
    EXPECT_NEAR(csv.number(n, "n") * csv.number(r, "r") / csv.number(k, "k"), 1.0, 1e-10);
  }
  EXPECT_EQ(rows, 3);
}

}  // namespace
}  // namespace tpdnet::test
