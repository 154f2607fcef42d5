// The tpdnet executable end to end: default scene, JSON result contract, exit codes, and no output
// file after a failed run.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_support.hpp"
#include "tpdnet/physics/conduction_model.hpp"

namespace tpdnet::test {
namespace {

TEST(Cli, DefaultSceneJsonToStdout) {
  TempDir dir;
  const Outcome o = run_cli("run --json -", dir.path() / "err");
  ASSERT_EQ(o.exit_code, 0) << slurp(dir.path() / "err");
  const auto j = nlohmann::json::parse(o.out);  // stdout holds the JSON only
  for (const char* key : {"k_eff_W_per_mK", "heat_flow_W", "energy_balance", "particles", "contacts",
                          "pruned_particles", "solver", "relative_residual", "max_biot", "breakdown", "warnings",
                          "scene", "version", "conduction_model", "interior", "near_pairs", "porosity_region"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_GT(j["k_eff_W_per_mK"].get<double>(), 0.0);
  EXPECT_LT(j["energy_balance"].get<double>(), 1e-10);
  // Air at 1 atm: both the contacts and the gas carry heat.
  EXPECT_GT(j["breakdown"]["contact"].get<double>(), 0.0);
  EXPECT_GT(j["breakdown"]["gas"].get<double>(), 0.0);
  EXPECT_NEAR(j["breakdown"]["contact"].get<double>() + j["breakdown"]["gas"].get<double>(), 1.0, 1e-12);
  EXPECT_EQ(j["solver"], "pcg-ic");  // the rule's choice for a 2-D bed of about 1 000 free nodes
  EXPECT_EQ(j["scene"]["packing"]["source"], "file");
  EXPECT_EQ(j["particles"], 1095);
  EXPECT_EQ(j["conduction_model"], "vargas2002");  // auto's choice on a bed one particle deep: the seed's
  EXPECT_EQ(j["scene"]["conduction"]["model"], "auto");
  EXPECT_EQ(j["near_pairs"], 0);
  // The human summary went to stderr.
  EXPECT_NE(slurp(dir.path() / "err").find("k_eff"), std::string::npos);
}

TEST(Cli, ModelsListsEveryConductionModel) {
  TempDir dir;
  const Outcome o = run_cli("models", dir.path() / "err");
  ASSERT_EQ(o.exit_code, 0);
  for (const auto& name : conduction_model_names())  // each model heads its own block
    EXPECT_TRUE(o.out.rfind(name, 0) == 0 || o.out.find("\n" + name) != std::string::npos) << name;
  for (const char* field : {"formula", "paths", "validity", "source", "Cheng, Yu & Zulli", "Batchelor & O'Brien"})
    EXPECT_NE(o.out.find(field), std::string::npos) << field;
}

TEST(Cli, SceneFileWritesJsonAndTemperatures) {
  TempDir dir;
  const auto scene = dir.write("s.toml", lattice_scene("sc", "[3, 3, 5]", 1e-3, 2.0, "z"));
  const auto json = dir.path() / "r.json", temps = dir.path() / "t.csv";
  const Outcome o = run_cli("run " + scene.string() + " --json " + json.string() + " --temperatures " + temps.string(),
                            dir.path() / "err");
  ASSERT_EQ(o.exit_code, 0) << slurp(dir.path() / "err");
  EXPECT_NE(o.out.find("k_eff"), std::string::npos);
  const auto j = nlohmann::json::parse(slurp(json));
  const double H = equal_sphere_contact_conductance(ss304_k, ss304_E, ss304_nu, 1e-3, 2.0);
  EXPECT_NEAR(j["k_eff_W_per_mK"].get<double>() / (H / 2e-3), 1.0, 1e-10);
  // Temperatures: 45 rows; the middle layer of a simple cubic slab sits at the mean temperature.
  std::ifstream in(temps);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "particle,x_m,y_m,z_m,radius_m,role,temperature_K");
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    const auto fields = [&] {
      std::vector<std::string> f;
      std::stringstream ss(line);
      for (std::string s; std::getline(ss, s, ',');) f.push_back(s);
      return f;
    }();
    if (std::stod(fields[3]) == 4e-3) {
      EXPECT_NEAR(std::stod(fields[6]), 305.0, 1e-9);
    }
  }
  EXPECT_EQ(rows, 45);
}

TEST(Cli, BadSceneFailsWithMessageAndWritesNothing) {
  TempDir dir;
  const auto scene = dir.write("bad.toml", lattice_scene("sc", "[3, 3, 5]", -1e-3, 2.0, "z"));
  const auto json = dir.path() / "r.json";
  const Outcome o = run_cli("run " + scene.string() + " --json " + json.string(), dir.path() / "err");
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(slurp(dir.path() / "err").find("radius_m: must be positive"), std::string::npos)
      << slurp(dir.path() / "err");
  EXPECT_FALSE(std::filesystem::exists(json));
  // No temporary file left behind either.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) files += e.path().extension() != ".toml";
  EXPECT_EQ(files, 1);  // only the captured stderr
}

TEST(Cli, UnreadableSceneAndUsageErrors) {
  TempDir dir;
  Outcome o = run_cli("run " + (dir.path() / "missing.toml").string(), dir.path() / "err");
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(slurp(dir.path() / "err").find("cannot open"), std::string::npos);
  o = run_cli("frobnicate", dir.path() / "err");
  EXPECT_EQ(o.exit_code, 2);
  o = run_cli("--help", dir.path() / "err");
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_NE(o.out.find("run"), std::string::npos);
  o = run_cli("run --help", dir.path() / "err");
  EXPECT_EQ(o.exit_code, 0);
  EXPECT_NE(o.out.find("--json"), std::string::npos);
}

TEST(Cli, DisconnectedBedIsAnInputError) {
  TempDir dir;
  dir.write("bed.csv", "x_m,y_m,z_m,radius_m\n0,0,0,1e-3\n0,0,2e-3,1e-3\n0,0,5e-3,1e-3\n0,0,7e-3,1e-3\n");
  const auto scene = dir.write("s.toml",
                               "[packing]\nsource = \"file\"\npath = \"bed.csv\"\ncontact_force_N = 1.0\n"
                               "[boundary]\nkind = \"slab\"\naxis = \"z\"\n");
  const auto json = dir.path() / "r.json";
  const Outcome o = run_cli("run " + scene.string() + " --json " + json.string(), dir.path() / "err");
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(slurp(dir.path() / "err").find("not connected"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(json));
}

TEST(Cli, SweepWritesCsvAndPng) {
  TempDir dir;
  const auto scene = dir.write(
      "s.toml", lattice_scene("hex2d", "[10, 12]", 3e-3, 3.0, "y") + "[fluid]\ngas = \"air\"\npressure_Pa = 1000\n");
  const auto prefix = dir.path() / "p";
  const Outcome o =
      run_cli("sweep " + scene.string() + " --param fluid.pressure_Pa --log 1:1e5:6 --out " + prefix.string(),
              dir.path() / "err");
  ASSERT_EQ(o.exit_code, 0) << slurp(dir.path() / "err");
  EXPECT_NE(o.out.find("1 symbolic analysis"), std::string::npos) << o.out;
  std::ifstream csv(prefix.string() + ".csv");
  int lines = 0;
  for (std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, 7);  // header + 6 points
  const std::string png = slurp(prefix.string() + ".png");
  ASSERT_GT(png.size(), 1000u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  // Piped, no progress line is printed.
  EXPECT_EQ(slurp(dir.path() / "err").find("points\r"), std::string::npos);
}

TEST(Cli, BadSweepWritesNothing) {
  TempDir dir;
  const auto scene = dir.write(
      "s.toml", lattice_scene("hex2d", "[10, 12]", 3e-3, 3.0, "y") + "[fluid]\ngas = \"air\"\npressure_Pa = 1000\n");
  const auto prefix = dir.path() / "p";
  Outcome o = run_cli("sweep " + scene.string() + " --param packing.radius_m --lin 1:2:3 --out " + prefix.string(),
                      dir.path() / "err");
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(slurp(dir.path() / "err").find("not a sweepable scene key"), std::string::npos);
  o = run_cli("sweep " + scene.string() + " --param fluid.pressure_Pa --values 10,-5 --out " + prefix.string(),
              dir.path() / "err");
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(slurp(dir.path() / "err").find("pressure_Pa"), std::string::npos);
  o = run_cli("sweep " + scene.string() + " --param fluid.pressure_Pa --log 1:2:3 --lin 1:2:3 --out " + prefix.string(),
              dir.path() / "err");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(prefix.string() + ".csv"));
  EXPECT_FALSE(std::filesystem::exists(prefix.string() + ".png"));
}

TEST(Cli, SweepTakesAKeysShortNameAndRefusesAnUnknownOneBeforeAnyPoint) {
  // Issue 35: --param pressure_Pa was refused as "sweep pressure_Pa = 1: ..." (as if point 1 failed), while
  // Python took it.
  TempDir dir;
  const auto scene = dir.write("s.toml", lattice_scene("sc", "[3, 3, 4]", 1e-3, 1.0, "z", "glass") +
                                             "[fluid]\ngas = \"air\"\npressure_Pa = 1e5\n");
  const auto prefix = dir.path() / "sw";
  Outcome o =
      run_cli("sweep " + scene.string() + " --param pressure_Pa --values 10,100 --no-plot --out " + prefix.string(),
              dir.path() / "err");
  ASSERT_EQ(o.exit_code, 0) << slurp(dir.path() / "err");
  EXPECT_EQ(slurp(prefix.string() + ".csv").rfind("fluid.pressure_Pa,", 0), 0u);
  o = run_cli("sweep " + scene.string() + " --param pressur --values 10,100 --no-plot --out " + prefix.string() + "2",
              dir.path() / "err");
  EXPECT_EQ(o.exit_code, 1);
  const std::string err = slurp(dir.path() / "err");
  EXPECT_NE(err.find("s.toml: sweep --param: parameter \"pressur\": not a sweepable scene key"), std::string::npos)
      << err;
  EXPECT_EQ(err.find(" = 10"), std::string::npos) << err;
}

TEST(Cli, AMissingPackingFileIsNamedByItsKeyAndResolvedPath) {
  // Issue 35: the error named the path alone, not the scene key that gave it.
  TempDir dir;
  const auto scene = dir.write("s.toml",
                               "[packing]\nsource = \"file\"\npath = \"bed.csv\"\n[solid]\nmaterial = \"glass\"\n"
                               "[boundary]\nkind = \"slab\"\naxis = \"z\"\n");
  const Outcome o = run_cli("run " + scene.string(), dir.path() / "err");
  EXPECT_EQ(o.exit_code, 1);
  const std::string err = slurp(dir.path() / "err");
  EXPECT_NE(err.find("s.toml: [packing] path: no such file: " + (dir.path() / "bed.csv").string()), std::string::npos)
      << err;
}

TEST(Cli, PackWritesTheSettledBedAndItRuns) {
  TempDir dir;
  const auto scene = dir.write("bed.toml", scene_text("small_bed2d"));
  const auto out = dir.path() / "bed.csv";
  const Outcome o = run_cli("pack " + scene.string() + " -o " + out.string(), dir.path() / "err");
  ASSERT_EQ(o.exit_code, 0) << slurp(dir.path() / "err");
  for (const char* f : {"bed.csv", "bed.contacts.csv", "bed.dem.json"})
    EXPECT_TRUE(std::filesystem::exists(dir.path() / f)) << f;
  const auto report = nlohmann::json::parse(slurp(dir.path() / "bed.dem.json"));
  EXPECT_TRUE(report["dem"]["converged"].get<bool>());
  EXPECT_NEAR(report["dem"]["piston_force_N"].get<double>(), 9.80665, 0.01 * 9.80665);
  // The written bed is a packing with forces: `run` reads it without DEM and closes its energy balance.
  const auto run_scene_file = dir.write("run.toml", scene_text("packed_bed_file"));
  const Outcome r = run_cli("run " + run_scene_file.string() + " --json -", dir.path() / "err2");
  ASSERT_EQ(r.exit_code, 0) << slurp(dir.path() / "err2");
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_LT(j["energy_balance"].get<double>(), 1e-10);
  EXPECT_FALSE(j.contains("dem"));  // no settling in this run
  // The packing table pack prints as the way on (issue 35), put in place of the DEM scene's own, runs the bed.
  const auto at = o.out.find("[packing]\n");
  ASSERT_NE(at, std::string::npos) << o.out;
  std::string table;
  std::istringstream lines(o.out.substr(at));
  for (std::string line; std::getline(lines, line) && line.find("(paths") == std::string::npos;)
    table += line.substr(line.find_first_not_of(' ')) + "\n";
  std::string dem_scene = scene_text("small_bed2d");
  const auto packing_begin = dem_scene.find("[packing]"), packing_end = dem_scene.find("[boundary]");
  const std::string printed = dem_scene.replace(packing_begin, packing_end - packing_begin, table);
  const Outcome next = run_cli("run " + dir.write("next.toml", printed).string() + " --json -", dir.path() / "err3");
  ASSERT_EQ(next.exit_code, 0) << printed << slurp(dir.path() / "err3");
  EXPECT_EQ(nlohmann::json::parse(next.out)["particles"], j["particles"]);
  // pack makes the bed alone: a scene without [boundary] packs (and writes the same bed), run still asks for it.
  const std::string unbounded = scene_text("small_bed2d").substr(0, packing_end);
  const auto unbounded_scene = dir.write("unbounded.toml", unbounded);
  const Outcome u =
      run_cli("pack " + unbounded_scene.string() + " -o " + (dir.path() / "u.csv").string(), dir.path() / "err4");
  ASSERT_EQ(u.exit_code, 0) << unbounded << slurp(dir.path() / "err4");
  EXPECT_EQ(slurp(dir.path() / "u.csv"), slurp(out));
  const Outcome refused = run_cli("run " + unbounded_scene.string(), dir.path() / "err5");
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(slurp(dir.path() / "err5").find("missing required table [boundary]"), std::string::npos);
}

TEST(Cli, OnlyTouchingPairsThatConductNothingAreWarnedOf) {
  // Issue 35: radical_face on the shipped 3-D bed in air warned "8 touching pairs carry no force": they were
  // near pairs 2.5-3.8 mm apart whose faces carry no gas, not touching pairs. Those are left out silently.
  TempDir dir;
  const std::string source = TPDNET_SOURCE_DIR;
  std::string bed = slurp(source + "/data/scenes/coaxial3d_ss304_10kg_air.toml");
  for (std::size_t at; (at = bed.find("../packings/")) != std::string::npos;)
    bed.replace(at, 12, source + "/data/packings/");
  bed.replace(bed.find("model = \"vargas2002\""), 20, "model = \"radical_face\"");
  const Outcome o = run_cli("run " + dir.write("bed.toml", bed).string() + " --json -", dir.path() / "err");
  ASSERT_EQ(o.exit_code, 0) << slurp(dir.path() / "err");
  const auto bed_json = nlohmann::json::parse(o.out);  // kept: a loop over a temporary's member would dangle
  ASSERT_TRUE(bed_json["warnings"].is_array());
  for (const auto& w : bed_json["warnings"])
    EXPECT_EQ(w.get<std::string>().find("touching pairs"), std::string::npos) << w;
  // A touching pair the contact file gives no force conducts nothing in vacuum: that one is said.
  dir.write("chain.csv", "x_m,y_m,z_m,radius_m\n0,0,0,0.001\n0,0,0.002,0.001\n0,0,0.004,0.001\n0.002,0,0.002,0.001\n");
  dir.write("chain.contacts.csv", "i,j,force_N\n0,1,1.0\n1,2,1.0\n1,3,0\n");
  const auto chain = dir.write("chain.toml",
                               "[packing]\nsource = \"file\"\npath = \"chain.csv\"\ncontacts = \"chain.contacts.csv\"\n"
                               "[conduction]\nmodel = \"vargas2002\"\n[boundary]\nkind = \"slab\"\naxis = \"z\"\n");
  const Outcome c = run_cli("run " + chain.string() + " --json -", dir.path() / "err2");
  ASSERT_EQ(c.exit_code, 0) << slurp(dir.path() / "err2");
  bool said = false;
  const auto chain_json = nlohmann::json::parse(c.out);
  for (const auto& w : chain_json["warnings"])
    said |= w.get<std::string>().find("1 touching pairs carry no force") != std::string::npos;
  EXPECT_TRUE(said) << c.out;
}

TEST(Cli, PackRejectsBadDemScenes) {
  TempDir dir;
  struct Case {
    std::string packing, expect;
  };
  const Case cases[] = {
      {"source = \"dem\"\ngenerator = \"bed3d\"\nload_kg = 1.0",
       "unknown DEM generator (known: bed2d, coaxial3d, periodic3d)"},
      {"source = \"dem\"\ngenerator = \"bed2d\"", "[packing] load_kg: missing required key"},
      {"source = \"dem\"\ngenerator = \"bed2d\"\nload_kg = 1.0\nremoval_fraction = 0.7", "removal_fraction"},
      {"source = \"dem\"\ngenerator = \"bed2d\"\nload_kg = 1.0\nparticles = 10",
       "only for generator = \"coaxial3d\" or \"periodic3d\""},
      {"source = \"dem\"\ngenerator = \"coaxial3d\"\nload_kg = 1.0\nradius_m = -1.0", "radius_m: must be positive"},
      {"source = \"lattice\"\nlattice = \"sc\"\ncells = [2, 2, 2]\nradius_m = 1e-3\ncontact_force_N = 1.0",
       "tpdnet pack needs source = \"dem\""},
  };
  for (const auto& c : cases) {
    const auto scene =
        dir.write("bad.toml", "[packing]\n" + c.packing + "\n[boundary]\nkind = \"slab\"\naxis = \"y\"\n");
    const auto out = dir.path() / "bed.csv";
    const Outcome o = run_cli("pack " + scene.string() + " -o " + out.string(), dir.path() / "err");
    EXPECT_EQ(o.exit_code, 1) << c.packing;
    EXPECT_NE(slurp(dir.path() / "err").find(c.expect), std::string::npos) << slurp(dir.path() / "err");
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  // A bed that cannot settle in the steps allowed is an input error naming [dem] and the figures reached.
  const auto scene = dir.write("short.toml", scene_text("short_settle"));
  const Outcome o = run_cli("pack " + scene.string() + " -o " + (dir.path() / "b.csv").string(), dir.path() / "err");
  EXPECT_EQ(o.exit_code, 1);
  EXPECT_NE(slurp(dir.path() / "err").find("did not settle within max_steps = 200"), std::string::npos)
      << slurp(dir.path() / "err");
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "b.csv"));
}

TEST(Cli, TwoMpiProcessesGiveTheSameKeff) {
  // The AMG solve over two ranks (mpirun from openmpi-bin, which the install script adds), each holding
  // its part of the network; with --vtk (an output of every edge) both hold all of it. A slab lattice in
  // vacuum and a coaxial one in air (the coaxial radii are summed over the ranks' nodes).
  if (std::system("command -v mpirun >/dev/null 2>&1") != 0) GTEST_SKIP() << "mpirun not installed";
  TempDir dir;
  const std::string amg = "[solve]\nsolver = \"amg\"\namg_tolerance = 1e-12\n";
  const std::string slab = lattice_scene("sc", "[14, 13, 15]", 1e-3, 2.0, "z") + amg;
  std::string coaxial = lattice_scene("sc", "[16, 16, 5]", 1e-3, 2.0, "z");
  coaxial.replace(coaxial.find("kind = \"slab\""), 13, "kind = \"coaxial\"\nR1_m = 0.004\nR2_m = 0.013");
  coaxial += "[fluid]\ngas = \"air\"\npressure_Pa = 1000\n" + amg;
  auto two_ranks = [&](const std::filesystem::path& scene, const std::string& name, const std::string& extra) {
    const std::string cmd = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 2 " +
                            std::string(TPDNET_EXE) + " run " + scene.string() + " --json " +
                            (dir.path() / (name + ".json")).string() + extra + " -q 2>" +
                            (dir.path() / "err2").string();
    EXPECT_EQ(std::system(cmd.c_str()), 0) << slurp(dir.path() / "err2");
    return nlohmann::json::parse(slurp(dir.path() / (name + ".json")));
  };
  for (const auto& [name, text] : {std::pair{"slab", slab}, std::pair{"coaxial", coaxial}}) {
    SCOPED_TRACE(name);
    const auto scene = dir.write(std::string(name) + ".toml", text);
    const Outcome one = run_cli("run " + scene.string() + " --json -", dir.path() / "err1");
    ASSERT_EQ(one.exit_code, 0) << slurp(dir.path() / "err1");
    const auto a = nlohmann::json::parse(one.out);
    const auto parts = two_ranks(scene, name, "");
    const auto whole = two_ranks(scene, std::string(name) + "_whole", " --vtk " + (dir.path() / "bed.vtu").string());
    EXPECT_EQ(parts["solver"], "amg");
    EXPECT_EQ(parts["network"]["distributed_over_ranks"], 2);
    EXPECT_FALSE(whole["network"].contains("distributed_over_ranks"));
    for (const auto& b : {parts, whole}) {
      EXPECT_NEAR(b["k_eff_W_per_mK"].get<double>() / a["k_eff_W_per_mK"].get<double>(), 1.0, 1e-10);
      EXPECT_NEAR(b["heat_flow_W"].get<double>() / a["heat_flow_W"].get<double>(), 1.0, 1e-10);
      EXPECT_LT(b["energy_balance"].get<double>(), 1e-9);
      EXPECT_LT(b["relative_residual"].get<double>(), 1e-11);
      EXPECT_EQ(b["network"]["edges"], a["network"]["edges"]);
    }
  }
}

}  // namespace
}  // namespace tpdnet::test
