// Transient and explicit runs from scenes, and their CSV and VTK outputs.
#include <gtest/gtest.h>

#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <vector>

#include "test_support.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/output/transient_output.hpp"

namespace tpdnet::test {
namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

const std::string transient_scene =
    lattice_scene("hex2d", "[8, 10]", 3e-3, 3.0, "y") + "[fluid]\ngas = \"air\"\npressure_Pa = 1e5\n";

TEST(TransientScene, UntilSteadyEndsAtTheSteadyKeff) {
  for (const char* mode : {"transient", "explicit"}) {
    const std::string text = transient_scene + "[solve]\nmode = \"" + mode +
                             "\"\nuntil_steady = true\nsteady_tol = 1e-8\nt_end_s = 1e7\nexplicit_form = \"linear\"\n"
                             "rtol = 1e-10\natol = 1e-10\n";
    const RunResult r = run_text(text);
    ASSERT_TRUE(r.ok()) << r.failure();
    ASSERT_TRUE(r.transient.has_value());
    EXPECT_TRUE(r.transient->series.reached_steady);
    EXPECT_NEAR(r.keff.k_eff_W_per_mK / r.transient->steady_k_eff_W_per_mK, 1.0, 1e-6) << mode;
    ASSERT_TRUE(r.transient->t99_s.has_value());
    EXPECT_GT(*r.transient->t99_s, 0.0);
    EXPECT_LT(*r.transient->t99_s, r.transient->series.t_final_s);
  }
}

TEST(TransientScene, UntilSteadyWithoutEndTimeFollowsOneRuleInBothModes) {
  // Neither mode needs t_end_s with until_steady: both stop by the same limit, 2 ln(1/steady_tol) E/Q,
  // reported, and both reach the steady state well before it.
  std::optional<double> limit;
  for (const char* mode : {"transient", "explicit"}) {
    const RunResult r = run_text(transient_scene + "[solve]\nmode = \"" + mode +
                                 "\"\nuntil_steady = true\nsteady_tol = 1e-6\nexplicit_form = \"linear\"\n");
    ASSERT_TRUE(r.ok()) << mode << ": " << r.failure();
    ASSERT_TRUE(r.transient->t_limit_s.has_value()) << mode;
    EXPECT_TRUE(r.transient->series.reached_steady) << mode;
    EXPECT_LT(r.transient->series.t_final_s, *r.transient->t_limit_s) << mode;
    if (limit) {
      EXPECT_DOUBLE_EQ(*limit, *r.transient->t_limit_s);  // the same network, the same rule
    }
    limit = r.transient->t_limit_s;
  }
  // With t_end_s given there is no chosen limit.
  const RunResult r = run_text(transient_scene + "[solve]\nmode = \"transient\"\nuntil_steady = true\nt_end_s = 1e7\n");
  EXPECT_FALSE(r.transient->t_limit_s.has_value());
}

TEST(TransientScene, OutputsCsvAndWellFormedVtk) {
  TempDir dir;
  const std::string text =
      transient_scene +
      "[solve]\nmode = \"transient\"\nt_end_s = 5000\noutput_times_s = [0, 10, 100, 5000]\nprobes = [0, 40, 79]\n";
  const Scene scene = parse_scene(text, "t.toml", ".");
  const RunResult r = run_scene(scene, MaterialLibrary::builtin());
  ASSERT_TRUE(r.ok()) << r.failure();
  write_transient_outputs(scene, r, dir.path() / "out");
  const auto out = dir.path() / "out";
  for (int k = 0; k < 4; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "temperature_%04d.vtu", k);
    const std::string vtu = slurp(out / name);
    std::string why;
    EXPECT_TRUE(well_formed(vtu, why)) << name << ": " << why;
    EXPECT_NE(vtu.find("NumberOfPoints=\"80\""), std::string::npos);
    // 80 temperatures, each inside [T_cold, T_hot].
    const auto first = vtu.find("Name=\"temperature_K\" format=\"ascii\">");
    std::istringstream values(vtu.substr(vtu.find('>', first) + 1));
    for (int v = 0; v < 80; ++v) {
      double T = 0.0;
      values >> T;
      EXPECT_GE(T, 300.0 - 1e-6);
      EXPECT_LE(T, 310.0 + 1e-6);
    }
  }
  std::string why;
  const std::string pvd = slurp(out / "temperature.pvd");
  EXPECT_TRUE(well_formed(pvd, why)) << why;
  std::size_t datasets = 0;
  for (std::size_t p = pvd.find("<DataSet"); p != std::string::npos; p = pvd.find("<DataSet", p + 1)) ++datasets;
  EXPECT_EQ(datasets, 4u);
  // heat_flow.csv: one row per accepted CVODE step plus t = 0; layers.csv: 4 snapshots x 10 rows.
  std::ifstream hf(out / "heat_flow.csv");
  std::string line;
  std::getline(hf, line);
  EXPECT_EQ(line, "t_s,hot_W,cold_W");
  int rows = 0;
  while (std::getline(hf, line)) ++rows;
  EXPECT_EQ(rows, static_cast<int>(r.transient->series.history.size()));
  // probes.csv: particle 0 is hot (310 K throughout); the others rise monotonically from 300 K.
  std::ifstream pr(out / "probes.csv");
  std::getline(pr, line);
  EXPECT_EQ(line, "t_s,particle_0_K,particle_40_K,particle_79_K");
  double previous = 0.0;
  int probe_rows = 0;
  while (std::getline(pr, line)) {
    std::stringstream ss(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    EXPECT_DOUBLE_EQ(v[1], 310.0);
    EXPECT_GE(v[2], previous - 1e-9);
    previous = v[2];
    ++probe_rows;
  }
  EXPECT_EQ(probe_rows, static_cast<int>(r.transient->series.history.size()));
  EXPECT_GT(previous, 300.0);
  std::ifstream layers(out / "layers.csv");
  std::getline(layers, line);
  EXPECT_EQ(std::count(line.begin(), line.end(), ','), 10);  // 10 rows of the hex2d bed
  rows = 0;
  while (std::getline(layers, line)) ++rows;
  EXPECT_EQ(rows, 4);
}

TEST(TransientScene, PolydisperseWetChainKeepsTheMaximumPrinciple) {
  // A chain of glass spheres alternating 1 mm and 10 mm in radius (capacities 1000x apart), 1 N on every
  // contact, water bridges of 20 deg (H_l >> H_c): stiff. Both CVODE solvers must stay inside
  // [T_cold, T_hot] and end at the steady k_eff; the explicit mode either does too or refuses.
  TempDir dir;
  std::string csv = "x_m,y_m,z_m,radius_m\n", contacts = "i,j,force_N\n";
  double x = 0.0, previous_r = 0.0;
  for (int i = 0; i < 12; ++i) {
    const double r = i % 2 ? 10e-3 : 1e-3;
    if (i > 0) x += previous_r + r;
    csv += num(x) + ",0,0," + num(r) + "\n";
    if (i > 0) contacts += std::to_string(i - 1) + "," + std::to_string(i) + ",1.0\n";
    previous_r = r;
  }
  dir.write("chain.csv", csv);
  dir.write("chain_contacts.csv", contacts);
  const std::string base =
      "[packing]\nsource = \"file\"\npath = \"chain.csv\"\ncontacts = \"chain_contacts.csv\"\n"
      "[solid]\nmaterial = \"glass\"\n[fluid]\nliquid = \"water\"\nfilling_angle_deg = 20\n"
      "[boundary]\nkind = \"slab\"\naxis = \"x\"\nlayer_tolerance_m = 1e-4\n";
  for (const char* solver : {"klu", "gmres-cholmod"}) {
    const std::string text =
        base +
        "[solve]\nmode = \"transient\"\nuntil_steady = true\nt_end_s = 1e8\nsteady_tol = 1e-7\n"
        "rtol = 1e-9\natol = 1e-9\noutput_times_s = [1, 10, 100, 1000, 10000]\nlinear_solver = \"" +
        std::string(solver) + "\"\n";
    const RunResult r = run_text(text, dir.path());
    ASSERT_TRUE(r.ok()) << solver << ": " << r.failure();
    for (const auto& snap : r.transient->series.snapshots)
      for (double th : snap) {
        EXPECT_GE(th, -1e-6) << solver;
        EXPECT_LE(th, 10.0 + 1e-6) << solver;
      }
    EXPECT_NEAR(r.keff.k_eff_W_per_mK / r.transient->steady_k_eff_W_per_mK, 1.0, 1e-5) << solver;
  }
  const std::string explicit_text = base + "[solve]\nmode = \"explicit\"\nt_end_s = 1000\nmax_steps = 1000000\n";
  try {
    const RunResult r = run_text(explicit_text, dir.path());
    for (double th : r.final_rise_K()) {
      EXPECT_GE(th, -1e-12);
      EXPECT_LE(th, 10.0 + 1e-12);
    }
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("max_steps"), std::string::npos) << e.what();
  }
}

TEST(TransientScene, BadSolveKeys) {
  auto error = [](const std::string& solve) {
    try {
      run_text(transient_scene + "[solve]\n" + solve);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("mode = \"transient\"\n").find("needs t_end_s or until_steady"), std::string::npos);
  EXPECT_NE(error("mode = \"explicit\"\nt_end_s = 10\ndt_s = 1e6\n").find("stability bound"), std::string::npos);
  EXPECT_NE(error("mode = \"explicit\"\nt_end_s = 10\nexplicit_form = \"rk4\"\n").find("explicit_form"),
            std::string::npos);
  EXPECT_NE(error("mode = \"explicit\"\nt_end_s = 1e9\nmax_steps = 1000\n").find("max_steps"), std::string::npos);
  EXPECT_NE(error("t_end_s = 10\n").find("only for mode"), std::string::npos);
  EXPECT_NE(error("mode = \"transient\"\nt_end_s = 10\nprobes = [5000]\n").find("does not exist"), std::string::npos);
  EXPECT_NE(error("mode = \"transient\"\nt_end_s = 10\nlinear_solver = \"lu\"\n").find("linear_solver"),
            std::string::npos);
}

}  // namespace
}  // namespace tpdnet::test
