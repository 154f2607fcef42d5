// tpdnet compare: which model the resolved value can single out, a model that does not apply as a row's
// note, and a refused compare leaves no folder behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "apps/compare.hpp"
#include "base/csv.hpp"
#include "cli_support.hpp"
#include "csv_support.hpp"

namespace tpdnet::test {
namespace {

ModelRow row(const std::string& name, std::optional<double> relative_error) {
  ModelRow r;
  r.model = name;
  if (relative_error) {
    r.k_eff_W_per_mK = 1.0 + *relative_error;
    r.relative_error = *relative_error;
  }
  return r;
}

TEST(Compare, TheEstimateDecidesWhichModelsMayBeClosest) {
  // issue 35's case: a model at -5.7% named closest while the resolve's estimate is +-7.6%. With the reference
  // anywhere in its band, a model at -5.7% may be nearer than one at +2%; one at +20% may not.
  const std::vector<ModelRow> rows = {row("a", -0.057), row("b", 0.02), row("c", 0.20), row("none", std::nullopt)};
  EXPECT_EQ(possibly_closest_models(rows, 0.076), (std::vector<std::string>{"b", "a"}));
  EXPECT_EQ(possibly_closest_models(rows, 0.001), (std::vector<std::string>{"b"}));
  // Distances 0.02 + u and 0.057 - u meet at u = 0.0185: at the edge both may be closest.
  EXPECT_EQ(possibly_closest_models(rows, 0.0186), (std::vector<std::string>{"b", "a"}));
  EXPECT_EQ(possibly_closest_models(rows, 0.0184), (std::vector<std::string>{"b"}));
  EXPECT_TRUE(possibly_closest_models({row("none", std::nullopt)}, 0.1).empty());
}

const char* periodic_apart_sc =
    "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [3, 3, 3]\nradius_m = 1e-3\n"
    "contact_force_N = 1.0\nspacing_m = 2.5e-3\n[solid]\nmaterial = \"ss304\"\n[fluid]\ngas = \"air\"\n"
    "pressure_Pa = 101325\n[boundary]\nkind = \"periodic\"\naxis = \"z\"\n";

TEST(Compare, AModelWithoutAPathIsARowAndTheRestMatchTheirOwnRuns) {
  // Spheres apart in air: vargas2002 has no conducting chain across the period (it would fail a run), so its
  // row says why; radical_face's k_eff is the one `tpdnet run` gives with that model.
  TempDir dir;
  const auto scene = dir.write("sc.toml", periodic_apart_sc);
  const auto out = dir.path() / "cmp";
  const Outcome o = run_cli("compare " + scene.string() + " -o " + out.string() + " --repeats 1", dir.path() / "err");
  ASSERT_EQ(o.exit_code, 0) << slurp(dir.path() / "err");
  std::ifstream csv(out / "compare.csv");
  std::string line;
  std::optional<double> radical_face;
  bool vargas_note = false;
  while (std::getline(csv, line)) {
    const auto f = detail::split_csv_line(line);
    if (f[0] == "radical_face") radical_face = std::stod(f[1]);
    if (f[0] == "vargas2002") vargas_note = f[1].empty() && f[5].find("no chain of conducting") != std::string::npos;
  }
  EXPECT_TRUE(vargas_note) << slurp(out / "compare.csv");
  ASSERT_TRUE(radical_face.has_value());
  std::string own = periodic_apart_sc;
  own += "[conduction]\nmodel = \"radical_face\"\n";
  const Outcome r = run_cli("run " + dir.write("own.toml", own).string() + " --json -", dir.path() / "err2");
  ASSERT_EQ(r.exit_code, 0) << slurp(dir.path() / "err2");
  EXPECT_NEAR(*radical_face / nlohmann::json::parse(r.out)["k_eff_W_per_mK"].get<double>(), 1.0, 1e-9);
  EXPECT_NE(slurp(out / "report.md").find("radical_face"), std::string::npos);
}

TEST(Compare, TheReportSaysWhenTheContactsAreLinks) {
  // A touching sc lattice in vacuum (a/R = 0.05): the resolve is the periodic block with its contacts as links
  // (81 in the block, 192 with the images across its faces), and the report says so beside the resolved value;
  // in vacuum it gives no contrast k_s/k_f.
  TempDir dir;
  const auto scene = dir.write(
      "touching.toml",
      "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [3, 3, 3]\nradius_m = 1e-3\ncontact_force_N = 35.1\n"
      "[solid]\nmaterial = \"ss304\"\n[boundary]\nkind = \"periodic\"\naxis = \"z\"\n");
  const auto out = dir.path() / "cmp";
  const Outcome o = run_cli("compare " + scene.string() + " -o " + out.string() + " --repeats 1 --models radical_face",
                            dir.path() / "err");
  ASSERT_EQ(o.exit_code, 0) << slurp(dir.path() / "err");
  const std::string report = slurp(out / "report.md");
  EXPECT_NE(report.find("Contacts: 192 of 192 necks, narrower than the cells, are links"), std::string::npos) << report;
  EXPECT_EQ(report.find("k_s/k_f"), std::string::npos) << report;
  EXPECT_NE(report.find("in vacuum"), std::string::npos) << report;
}

TEST(Compare, ARefusedCompareLeavesNoFolder) {
  // A gas past the slip regime at the particles' scale: the resolve refuses, and neither the output folder
  // nor the missing folder above it is left behind. (Touching spheres whose necks the grid cannot resolve
  // were the refusal here; their necks are links now.)
  TempDir dir;
  std::string text = periodic_apart_sc;
  text.replace(text.find("pressure_Pa = 101325"), 20, "pressure_Pa = 10");
  const auto scene = dir.write("rarefied.toml", text);
  const Outcome o =
      run_cli("compare " + scene.string() + " -o " + (dir.path() / "new" / "cmp").string(), dir.path() / "err");
  EXPECT_EQ(o.exit_code, 1) << slurp(dir.path() / "err");
  EXPECT_NE(slurp(dir.path() / "err").find("pressure_Pa"), std::string::npos) << slurp(dir.path() / "err");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "new"));
  // A folder that was there before stays, with what it held.
  std::filesystem::create_directory(dir.path() / "mine");
  dir.write("mine/keep.txt", "x");
  const Outcome kept =
      run_cli("compare " + scene.string() + " -o " + (dir.path() / "mine").string(), dir.path() / "err2");
  EXPECT_EQ(kept.exit_code, 1);
  EXPECT_EQ(slurp(dir.path() / "mine" / "keep.txt"), "x");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path() / "mine"), {}), 1);
}

TEST(Compare, OverPressureEachModelIsItsOwnRunAndARefusedPressureIsARow) {
  // At 10 Pa the gas is past the resolve's slip range on 1 mm spheres (refused: the row says why) and the
  // model still runs; at 1 atm the resolve gives the reference. Each model's k_eff is `tpdnet run`'s at that
  // pressure, its error the ratio to the resolved row's value.
  TempDir dir;
  const auto scene = dir.write("sc.toml", periodic_apart_sc);
  const auto out = dir.path() / "cmp";
  const Outcome o = run_cli(
      "compare " + scene.string() + " -o " + out.string() + " --pressures 10,101325 --models radical_face --repeats 1",
      dir.path() / "err");
  ASSERT_EQ(o.exit_code, 0) << slurp(dir.path() / "err");
  const CsvTable t = read_csv_table(out / "compare_pressure.csv");
  ASSERT_EQ(t.rows.size(), 4u);  // resolved and radical_face at each pressure
  std::map<std::pair<std::string, std::string>, std::vector<std::string>> at;
  for (const auto& r : t.rows) at[{r[t.column("pressure_Pa")], r[t.column("model")]}] = r;
  const auto& refused = at[{"10", "resolved"}];
  EXPECT_TRUE(refused[t.column("k_eff_W_per_mK")].empty());
  EXPECT_NE(refused[t.column("note")].find("slip regime"), std::string::npos) << refused[t.column("note")];
  const double resolved = std::stod(at[{"101325", "resolved"}][t.column("k_eff_W_per_mK")]);
  for (const char* p : {"10", "101325"}) {
    std::string own = periodic_apart_sc;
    own.replace(own.find("pressure_Pa = 101325"), 20, std::string("pressure_Pa = ") + p);
    own += "[conduction]\nmodel = \"radical_face\"\n";
    const Outcome r = run_cli("run " + dir.write("own.toml", own).string() + " --json -", dir.path() / "err2");
    ASSERT_EQ(r.exit_code, 0) << slurp(dir.path() / "err2");
    const double k = std::stod(at[{p, "radical_face"}][t.column("k_eff_W_per_mK")]);
    EXPECT_NEAR(k / nlohmann::json::parse(r.out)["k_eff_W_per_mK"].get<double>(), 1.0, 1e-9) << p << " Pa";
    if (std::string(p) == "101325")
      EXPECT_NEAR(std::stod(at[{p, "radical_face"}][t.column("relative_error")]), k / resolved - 1.0, 1e-6);
  }
  EXPECT_TRUE(std::filesystem::exists(out / "compare_pressure.png"));
  EXPECT_NE(slurp(out / "report.md").find("refused"), std::string::npos);
  // Refused at every pressure: the compare fails with the refusal and leaves no folder.
  const Outcome all = run_cli("compare " + scene.string() + " -o " + (dir.path() / "none").string() +
                                  " --pressures 10,20 --models radical_face --repeats 1",
                              dir.path() / "err3");
  EXPECT_EQ(all.exit_code, 1);
  EXPECT_NE(slurp(dir.path() / "err3").find("slip regime"), std::string::npos) << slurp(dir.path() / "err3");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "none"));
}

}  // namespace
}  // namespace tpdnet::test
