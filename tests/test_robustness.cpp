// Regressions for the fuzzing campaign of issue 11: each reproducer (tests/data/fuzz) ends in a clean
// exit code with a message that names the place, and a failed command leaves no file behind and never
// touches one it did not create.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "base/atomic_file.hpp"
#include "cli_support.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/network/contacts.hpp"
#include "tpdnet/run/sweep.hpp"

namespace tpdnet::test {
namespace {

namespace fs = std::filesystem;

const fs::path fuzz_data = fs::path(TPDNET_SOURCE_DIR) / "tests" / "data" / "fuzz";

// A temp folder holding a copy of the reproducers.
struct Workdir {
  TempDir dir;
  Workdir() {
    for (const auto& e : fs::directory_iterator(fuzz_data)) fs::copy_file(e.path(), dir.path() / e.path().filename());
  }
  fs::path operator/(const std::string& name) const { return dir.path() / name; }
  Outcome run(const std::string& args) const { return run_cli(args, dir.path() / "err.txt"); }
  std::string err() const { return slurp(dir.path() / "err.txt"); }
  // Files in the folder besides the reproducers and the captured stderr.
  std::vector<std::string> extra_files() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir.path())) {
      const std::string name = e.path().filename().string();
      if (name != "err.txt" && !fs::exists(fuzz_data / name)) out.push_back(name);
    }
    return out;
  }
  // hex_vacuum.toml with a [solve] table appended.
  fs::path hex_with(const std::string& name, const std::string& solve) const {
    return dir.write(name, slurp(fuzz_data / "hex_vacuum.toml") + "[solve]\n" + solve);
  }
};

bool all_numbers_finite(const nlohmann::json& j) {
  if (j.is_number_float()) return std::isfinite(j.get<double>());
  for (const auto& v : j)
    if ((v.is_structured() || v.is_number_float()) && !all_numbers_finite(v)) return false;
  return true;
}

TEST(Robustness, FarFlungBedIsSearchedWithoutOverflow) {
  // Item 1: the grid product overflowed and the search wrote out of bounds.
  const Workdir w;
  const Outcome o = w.run("run " + (w / "far_flung.toml").string());
  EXPECT_EQ(o.exit_code, 1) << w.err();  // the far particle is the cold set: not connected
  EXPECT_NE(w.err().find("far_flung.toml: network: the hot and cold sets are not connected"), std::string::npos)
      << w.err();
  // The hashed grid finds exactly the brute-force pairs of a dense cluster plus far outliers.
  Packing p;
  p.material_names = {"glass"};
  for (int i = 0; i < 6; ++i) p.particles.push_back({{0.0, 0.0, 2.0 * i}, 1.0, 0});
  p.particles.push_back({{4194303.5, 4194303.5, 4194303.5}, 1.0, 0});
  p.particles.push_back({{4194303.5, 4194303.5, 4194305.5}, 1.0, 0});
  p.particles.push_back({{-3e9, 1e9, 0.0}, 1.0, 0});
  const auto fast = find_touching_pairs(p, 1e-9), slow = find_touching_pairs_brute_force(p, 1e-9);
  ASSERT_EQ(fast.size(), slow.size());
  EXPECT_EQ(fast.size(), 6u);
  for (std::size_t k = 0; k < fast.size(); ++k) EXPECT_TRUE(fast[k].i == slow[k].i && fast[k].j == slow[k].j);
  // Beyond 2^40 contact distances positions cannot resolve a contact: a clear error, not a crash.
  p.particles.push_back({{1e300, 0.0, 0.0}, 1.0, 0});
  EXPECT_THROW(find_touching_pairs(p, 1e-9), Error);
}

TEST(Robustness, VanishingGasIsRefusedAndEveryCorrelationIsFinite) {
  // Issue 35: exit 4 on a non-finite ZBS: the jump distance overflowed at 1e-300 Pa with accommodation 1e-300.
  const Workdir w;
  const Outcome o = w.run("run " + (w / "rarefied_correlations.toml").string());
  EXPECT_EQ(o.exit_code, 1) << w.err();
  EXPECT_NE(w.err().find("rarefied_correlations.toml: [fluid] pressure_Pa: pressure_Pa = 1e-300 with accommodation "
                         "1e-300 gives a temperature-jump distance beyond any floating-point number"),
            std::string::npos)
      << w.err();
  // The same correlation keys at an ordinary accommodation: every number finite, ZBS towards its vacuum limit.
  std::string scene = slurp(w / "rarefied_correlations.toml");
  scene.replace(scene.find("accommodation = 1e-300"), 22, "accommodation = 0.5");
  const Outcome ok = w.run("run " + w.dir.write("rarefied_ok.toml", scene).string() + " --json -");
  ASSERT_EQ(ok.exit_code, 0) << w.err();
  const auto j = nlohmann::json::parse(ok.out);
  EXPECT_TRUE(all_numbers_finite(j));
  EXPECT_GT(j["correlations"]["zbs_W_per_mK"].get<double>(), 0.0);
}

TEST(Robustness, AFailedResolvedSolveIsExitThreeWithItsTolerance) {
  // Issue 35: a touching fcc cell in vacuum stopped PFMG-CG after one iteration; the message printed the
  // tolerance as 0.000000 and the command exited 1 (bad input) instead of 3 (the solver failed). That cell now
  // solves (PFMG's breakdown is retried with SMG: ResolveSolver test), so the failure is made: one iteration.
  const Workdir w;
  const fs::path scene = w.dir.write("sc_air.toml",
                                     "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [3, 3, 3]\n"
                                     "radius_m = 1e-3\nspacing_m = 2.2e-3\n[solid]\nmaterial = \"glass\"\n"
                                     "[fluid]\ngas = \"air\"\npressure_Pa = 1e7\n[boundary]\nkind = \"periodic\"\n");
  const Outcome o = w.run("resolve " + scene.string() + " --max-iterations 1 --json " + (w / "r.json").string());
  EXPECT_EQ(o.exit_code, 3) << w.err();
  EXPECT_NE(w.err().find("SMG-CG did not reach the relative residual 1e-10 in 1 iterations"), std::string::npos)
      << w.err();
  EXPECT_NE(w.err().find("after PFMG-CG stopped at a relative residual of"), std::string::npos) << w.err();
  EXPECT_EQ(w.err().find("0.000000"), std::string::npos) << w.err();
  EXPECT_FALSE(fs::exists(w / "r.json"));
}

TEST(Robustness, TheDefaultSceneTemplateRunsAnywhere) {
  // Issue 35: `tpdnet default-scene > mine.toml && tpdnet run mine.toml` failed outside the repository
  // ("../packings/...: cannot open"); its packing is compiled in and now named "embedded:...".
  const Workdir w;
  const Outcome text = w.run("default-scene");
  ASSERT_EQ(text.exit_code, 0);
  const fs::path mine = w.dir.write("mine.toml", text.out);
  const Outcome copy = w.run("run " + mine.string() + " --json -");
  const Outcome builtin = w.run("run --json -");
  ASSERT_EQ(copy.exit_code, 0) << w.err();
  ASSERT_EQ(builtin.exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(copy.out)["k_eff_W_per_mK"], nlohmann::json::parse(builtin.out)["k_eff_W_per_mK"]);
  // The packing compiled in and the contacts from a file (or the reverse) is refused by name.
  std::string mixed = text.out;
  mixed.replace(mixed.find("contacts = \"embedded:"), 21, "contacts = \"");
  const Outcome refused = w.run("run " + w.dir.write("mixed.toml", mixed).string());
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(w.err().find("mixed.toml:13: [packing] contacts: the packing and its contacts are both files compiled"),
            std::string::npos)
      << w.err();
}

TEST(Robustness, BlankLineAfterTimestepIsAnError) {
  // Item 2: SIGSEGV on a blank line after ITEM: TIMESTEP.
  const Workdir w;
  EXPECT_EQ(w.run("run " + (w / "blank_timestep.toml").string()).exit_code, 1);
  EXPECT_NE(w.err().find("blank_timestep.dump:2: blank line: expected the timestep"), std::string::npos) << w.err();
}

TEST(Robustness, NoPartialOutputWhenAnyOutputCannotBeWritten) {
  // Item 3: the CSVs used to be written before the JSON path failed.
  const Workdir w;
  const std::string scene = (w / "hex_vacuum.toml").string();
  Outcome o = w.run("run " + scene + " --temperatures " + (w / "t.csv").string() + " --contacts " +
                    (w / "c.csv").string() + " --json " + (w / "nodir" / "o.json").string());
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(w.err().find("nodir does not exist"), std::string::npos) << w.err();
  EXPECT_TRUE(w.extra_files().empty()) << w.extra_files().front();
  // --out on a steady scene is refused before the solve.
  o = w.run("run " + scene + " --temperatures " + (w / "t.csv").string() + " --out " + (w / "od").string());
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(w.err().find("--out writes transient outputs"), std::string::npos) << w.err();
  EXPECT_TRUE(w.extra_files().empty());
  // A transient run writes all of --out together with the CSVs.
  const auto transient =
      w.hex_with("transient.toml", "mode = \"transient\"\nt_end_s = 100.0\noutput_times_s = [0, 50]\n");
  o = w.run("run " + transient.string() + " -q --temperatures " + (w / "t.csv").string() + " --out " +
            (w / "od").string());
  EXPECT_EQ(o.exit_code, 0) << w.err();
  EXPECT_TRUE(fs::exists(w / "t.csv"));
  EXPECT_TRUE(fs::exists(w / "od" / "temperature_0001.vtu"));
  EXPECT_TRUE(fs::exists(w / "od" / "heat_flow.csv"));
}

TEST(Robustness, OutputSetCommitsAllOrNothingAndKeepsOtherFiles) {
  TempDir d;
  const auto keep = d.write("a.csv", "old a\n");
  {
    OutputSet set;
    write_text_atomically(set.add(d.path() / "a.csv"), "new a\n");
    write_text_atomically(set.add(d.path() / "b.csv"), "new b\n");
  }  // not committed: nothing changes, no temporary remains
  EXPECT_EQ(slurp(keep), "old a\n");
  EXPECT_FALSE(fs::exists(d.path() / "b.csv"));
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d.path())) ++files;
  EXPECT_EQ(files, 1);
  {
    OutputSet set;
    write_text_atomically(set.add(d.path() / "a.csv"), "new a\n");
    const auto folder = set.add_folder(d.path() / "out");
    write_text_atomically(folder / "x.txt", "x\n");
    set.commit();
  }
  EXPECT_EQ(slurp(keep), "new a\n");
  EXPECT_EQ(slurp(d.path() / "out" / "x.txt"), "x\n");
  // An input, a folder, a name given twice: refused at declaration.
  OutputSet guarded({d.path() / "a.csv"});
  EXPECT_THROW(guarded.add(d.path() / "a.csv"), Error);
  EXPECT_THROW(guarded.add(d.path() / "out"), Error);
  (void)guarded.add(d.path() / "c.csv");
  EXPECT_THROW(guarded.add(d.path() / "c.csv"), Error);
}

TEST(Robustness, FailedCommandsDeleteNothingTheyDidNotMake) {
  // Item 4: pack -o DIR deleted an existing DIR.contacts.csv and DIR.dem.json; outputs overwrote inputs.
  const Workdir w;
  fs::create_directory(w / "bed.csv");
  w.dir.write("bed.contacts.csv", "keep me\n");
  w.dir.write("bed.dem.json", "keep me too\n");
  const auto dem = w.dir.write("small_dem.toml",
                               slurp(w / "dem_overload.toml")
                                   .replace(slurp(w / "dem_overload.toml").find("load_kg = 1e6"), 13, "load_kg = 1.0"));
  EXPECT_EQ(w.run("pack " + dem.string() + " -o " + (w / "bed.csv").string()).exit_code, 1);
  EXPECT_NE(w.err().find("is a folder"), std::string::npos) << w.err();
  EXPECT_EQ(slurp(w / "bed.contacts.csv"), "keep me\n");
  EXPECT_EQ(slurp(w / "bed.dem.json"), "keep me too\n");
  const std::string scene_text = slurp(w / "hex_vacuum.toml");
  EXPECT_EQ(w.run("run " + (w / "hex_vacuum.toml").string() + " --json " + (w / "hex_vacuum.toml").string()).exit_code,
            1);
  EXPECT_NE(w.err().find("is an input of this command"), std::string::npos) << w.err();
  EXPECT_EQ(w.run("pack " + dem.string() + " -o " + dem.string()).exit_code, 1);
  EXPECT_EQ(slurp(w / "hex_vacuum.toml"), scene_text);
  EXPECT_NE(slurp(dem).find("load_kg = 1.0"), std::string::npos);
  // sweep: a PNG that cannot be written is refused before the solve; the existing CSV stays.
  const auto gas = w.dir.write("air.toml", scene_text + "[fluid]\ngas = \"air\"\npressure_Pa = 100.0\n");
  w.dir.write("p.csv", "old sweep\n");
  fs::create_directory(w / "p.png");
  EXPECT_EQ(
      w.run("sweep " + gas.string() + " --param fluid.pressure_Pa --log 1:1e5:3 --out " + (w / "p").string()).exit_code,
      1);
  EXPECT_EQ(slurp(w / "p.csv"), "old sweep\n");
}

TEST(Robustness, ImpossibleResultsAreErrorsOrFailures) {
  // Item 5.
  const Workdir w;
  auto run = [&](const fs::path& scene) { return w.run("run " + scene.string() + " --json -"); };
  EXPECT_EQ(run(w.hex_with("rtol.toml", "mode = \"transient\"\nt_end_s = 100.0\nrtol = 1e3\n")).exit_code, 1);
  EXPECT_NE(w.err().find("[solve] rtol: must lie in [1e-15, 1e-2]"), std::string::npos) << w.err();
  EXPECT_EQ(run(w.hex_with("atol.toml", "mode = \"transient\"\nt_end_s = 100.0\natol = 50.0\n")).exit_code, 1);
  // Not steady yet: no k_eff, a note, and the heat flows of the final state.
  Outcome o = run(w.hex_with("hot_start.toml", "mode = \"transient\"\nt_end_s = 1.0\ninitial_K = 400.0\n"));
  ASSERT_EQ(o.exit_code, 0) << w.err();
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_TRUE(j["k_eff_W_per_mK"].is_null());
  EXPECT_TRUE(j.contains("k_eff_note"));
  EXPECT_FALSE(j["transient"]["final_state_steady"].get<bool>());
  EXPECT_TRUE(all_numbers_finite(j));
  // Overlaps beyond Hertz's range (a CSV and a DEM bed under 1e6 kg): input errors.
  EXPECT_EQ(run(w / "overlapping.toml").exit_code, 1);
  EXPECT_NE(w.err().find("overlap by 1.9 of the smaller radius"), std::string::npos) << w.err();
  EXPECT_EQ(run(w / "dem_overload.toml").exit_code, 1);
  EXPECT_NE(w.err().find("overlap by"), std::string::npos) << w.err();
  // A contact of 1e-300 N: the energy balance fails, so the solve fails (exit 3), with no result.
  o = run(w / "weak_chain.toml");
  EXPECT_EQ(o.exit_code, 3);
  EXPECT_NE(w.err().find("beyond what double precision resolves"), std::string::npos) << w.err();
  EXPECT_TRUE(o.out.empty());
  EXPECT_EQ(run(w.hex_with("amg.toml", "solver = \"amg\"\namg_tolerance = 0.0099\n")).exit_code, 1);
  EXPECT_NE(w.err().find("amg_tolerance: must not exceed 1e-8"), std::string::npos) << w.err();
  // Explicit mode with every particle hot or cold: an input error, not an infinite bound.
  const auto two = w.dir.write("two_layers.toml",
                               "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [2, 2, 2]\n"
                               "radius_m = 1e-3\ncontact_force_N = 1.0\n[boundary]\nkind = \"slab\"\n"
                               "axis = \"z\"\nhot_K = 310\ncold_K = 300\n[solve]\nmode = \"explicit\"\n"
                               "t_end_s = 10.0\n");
  EXPECT_EQ(run(two).exit_code, 1);
  EXPECT_NE(w.err().find("nothing to integrate"), std::string::npos) << w.err();
  EXPECT_EQ(run(w.hex_with("forever.toml", "mode = \"explicit\"\nt_end_s = 1.8e308\n")).exit_code, 1);
  EXPECT_NE(w.err().find("t_end_s: must not exceed 1e12 s"), std::string::npos) << w.err();
}

TEST(Robustness, IntegersAreIntegersWithinTheirRange) {
  // Item 6: max_steps = 1e19 became -9223372036854775808, 0.5 became 0.
  const Workdir w;
  auto exit_of = [&](const std::string& value) {
    return w
        .run("run -q " +
             w.hex_with("ms.toml", "mode = \"transient\"\nt_end_s = 10.0\nmax_steps = " + value + "\n").string())
        .exit_code;
  };
  EXPECT_EQ(exit_of("1e19"), 1);
  EXPECT_NE(w.err().find("max_steps: must lie in [1, 1000000000000]"), std::string::npos) << w.err();
  EXPECT_EQ(exit_of("0.5"), 1);
  EXPECT_NE(w.err().find("expected an integer"), std::string::npos) << w.err();
  EXPECT_EQ(exit_of("1e7"), 0) << w.err();  // a whole number written as a float is that integer
}

TEST(Robustness, UntilSteadyWithoutEndTimeReachesSteadyState) {
  // Item 7: CVODE failed at t = 0 with h = 2.5e135 when given an output time of 1e300.
  const Workdir w;
  const Outcome o =
      w.run("run --json - " + w.hex_with("us.toml", "mode = \"transient\"\nuntil_steady = true\n").string());
  ASSERT_EQ(o.exit_code, 0) << w.err();
  const auto j = nlohmann::json::parse(o.out);
  EXPECT_TRUE(j["transient"]["reached_steady"].get<bool>());
  EXPECT_NEAR(j["k_eff_W_per_mK"].get<double>() / j["transient"]["steady_k_eff_W_per_mK"].get<double>(), 1.0, 1e-3);
}

TEST(Robustness, SweepsSpaceInLogSpaceAndWriteNothingWhenEveryPointFails) {
  // Item 8.
  const auto v = parse_sweep_range("1e-300:1e300:5", SweepSpacing::log);
  ASSERT_EQ(v.size(), 5u);
  for (std::size_t k = 0; k < v.size(); ++k)
    EXPECT_NEAR(std::log10(v[k]), -300.0 + 150.0 * static_cast<double>(k), 1e-9);
  const auto lin = parse_sweep_range("-1e308:1e308:3", SweepSpacing::lin);
  EXPECT_EQ(lin[1], 0.0);
  const Workdir w;
  // AMG limited to one iteration: every point fails.
  const auto scene = w.dir.write("fail.toml",
                                 "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [12, 12, 12]\n"
                                 "radius_m = 1e-3\ncontact_force_N = 1.0\n[fluid]\ngas = \"air\"\n"
                                 "pressure_Pa = 100.0\n[boundary]\nkind = \"slab\"\naxis = \"z\"\nhot_K = 310\n"
                                 "cold_K = 300\n[solve]\nsolver = \"amg\"\namg_max_iterations = 1\n");
  const Outcome o = w.run("sweep " + scene.string() + " --param fluid.pressure_Pa --log 1:1e5:3 --no-plot --out " +
                          (w / "s").string());
  EXPECT_EQ(o.exit_code, 3);
  EXPECT_NE(w.err().find("every one of the 3 sweep points failed"), std::string::npos) << w.err();
  EXPECT_EQ(o.out.find("k_eff"), std::string::npos);
  EXPECT_FALSE(fs::exists(w / "s.csv"));
}

TEST(Robustness, MessagesNameTheFile) {
  // Item 10.
  const Workdir w;
  EXPECT_EQ(w.run("run /dev/zero").exit_code, 1);
  EXPECT_NE(w.err().find("/dev/zero: is not a regular file"), std::string::npos) << w.err();
  EXPECT_EQ(w.run("run " + w.dir.path().string()).exit_code, 1);
  EXPECT_NE(w.err().find("is a folder, not a scene file"), std::string::npos) << w.err();
  // A contact listed twice names the contact file; the bed-too-thin error names the scene.
  w.dir.write("twice.contacts.csv", "i,j,force_N\n0,1,1.0\n1,0,1.0\n1,2,1.0\n2,3,1.0\n3,4,1.0\n4,5,1.0\n");
  const auto twice =
      w.dir.write("twice.toml",
                  slurp(w / "weak_chain.toml")
                      .replace(slurp(w / "weak_chain.toml").find("weak_chain.contacts.csv"), 23, "twice.contacts.csv"));
  EXPECT_EQ(w.run("run " + twice.string()).exit_code, 1);
  EXPECT_NE(w.err().find("twice.contacts.csv: the pair of particles 0 and 1 is listed twice"), std::string::npos)
      << w.err();
  const auto thin = w.dir.write("thin.toml",
                                "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [3, 3, 1]\n"
                                "radius_m = 1e-3\ncontact_force_N = 1.0\n[boundary]\nkind = \"slab\"\n"
                                "axis = \"z\"\nhot_K = 310\ncold_K = 300\n");
  EXPECT_EQ(w.run("run " + thin.string()).exit_code, 1);
  EXPECT_NE(w.err().find("thin.toml: boundary: the bed is too thin"), std::string::npos) << w.err();
  EXPECT_EQ(w.err().find("0.000000"), std::string::npos) << w.err();  // numbers print with %g
}

}  // namespace
}  // namespace tpdnet::test
