// Scene parsing: defaults, and bad input as errors that name the file, line and key.
#include <gtest/gtest.h>

#include "test_support.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/scene/scene.hpp"

namespace tpdnet::test {
namespace {

const std::string good = scene_text("glass_sc3_320K");

std::string error_of(const std::string& text) {
  try {
    run_text(text);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

TEST(Scene, ParsesWithDefaults) {
  const Scene s = parse_scene(good, "t.toml", ".");
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.packing.lattice, LatticeKind::sc);
  EXPECT_EQ(s.boundary.axis, 0);
  EXPECT_EQ(s.boundary.hot_K, 320.0);
  EXPECT_EQ(s.boundary.cold_K, 300.0);  // an integer is accepted for a float key
  EXPECT_EQ(s.fluid.gas, "vacuum");
  EXPECT_EQ(s.models.hertz_radius, HertzRadius::textbook);
  EXPECT_EQ(s.solve.solver, "auto");
  EXPECT_EQ(s.solve.ordering, FreeOrdering::rcm);
}

TEST(Scene, DefaultSceneParses) {
  const Scene s = default_scene();
  EXPECT_EQ(s.packing.source, PackingSource::file);
  EXPECT_TRUE(s.packing.embedded);
  EXPECT_EQ(s.material, "ss304");
  EXPECT_EQ(s.fluid.gas, "air");
}

TEST(Scene, EmbeddedDefaultPackingIsTheShippedFile) {
  // The default scene's compiled-in packing must be the file in data/packings (rebuild after regenerating).
  const Scene embedded = default_scene();
  const Scene from_disk = load_scene(std::filesystem::path(TPDNET_SOURCE_DIR) / "data/scenes/default.toml");
  const MaterialLibrary lib = MaterialLibrary::builtin();
  const RunResult a = run_scene(embedded, lib), b = run_scene(from_disk, lib);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a.packing->size(), b.packing->size());
  EXPECT_EQ(a.contacts->size(), b.contacts->size());
  EXPECT_EQ(a.keff.k_eff_W_per_mK, b.keff.k_eff_W_per_mK);
}

TEST(Scene, BadInputNamesFileLineAndKey) {
  struct Case {
    std::string from, to, expect;
  };
  const Case cases[] = {
      {"radius_m = 1e-3", "", "[packing] radius_m: missing"},
      {"radius_m = 1e-3", "radius_m = -1e-3", "t.toml:6: [packing] radius_m: must be positive"},
      {"radius_m = 1e-3", "radius_m = nan", "[packing] radius_m: must be a finite number"},
      {"radius_m = 1e-3", "radius_m = \"big\"", "[packing] radius_m: expected a number, got string"},
      {"radius_m = 1e-3", "radius = 1e-3", "[packing] radius: unknown key"},
      {"cells = [3, 3, 3]", "cells = [3, 3]", "[packing] cells: expected 3 integers"},
      {"cells = [3, 3, 3]", "cells = [3, 0, 3]", "[packing] cells: each count"},
      {"lattice = \"sc\"", "lattice = \"hcp\"", "[packing] lattice: lattice \"hcp\": unknown lattice"},
      {"contact_force_N = 1.0", "", "[packing] contact_force_N: missing"},
      {"axis = \"x\"", "axis = \"w\"", "[boundary] axis"},
      {"hot_K = 320.0", "hot_K = 290.0", "hot_K = 290 must exceed cold_K = 300"},
      {"kind = \"slab\"", "kind = \"coaxial\"", "[boundary] R1_m: missing"},
      {"material = \"glass\"", "material = \"unobtainium\"",
       "[solid] material: unknown solid \"unobtainium\" (known: glass, ss304)"},
      {"[solid]", "[fluid]\ngas = \"xenon\"\npressure_Pa = 1e5\n[solid]",
       "[fluid] gas: gas \"xenon\": unknown gas (known: air, argon, co2, helium, hydrogen, nitrogen)"},
      {"[solid]", "[fluid]\ngas = \"air\"\n[solid]", "[fluid] pressure_Pa: missing"},
      {"[solid]", "[fluid]\ngas = \"air\"\npressure_Pa = -5.0\n[solid]", "[fluid] pressure_Pa: must not be negative"},
      {"[solid]", "[fluid]\ngas = \"argon\"\npressure_Pa = 1e5\n[solid]",
       "[fluid] accommodation: no accommodation coefficient"},
      {"[solid]", "[fluid]\nliquid = \"mercury\"\nsaturation = 0.05\n[solid]",
       "unknown liquid (known: ethanol, glycerin, water)"},
      {"[solid]", "[fluid]\nliquid = \"water\"\nsaturation = 1.5\n[solid]", "[fluid] saturation: must lie in (0, 1]"},
      {"[solid]", "[fluid]\nliquid = \"water\"\nsaturation = 0.05\nfilling_angle_deg = 10.0\n[solid]",
       "either saturation or filling_angle_deg"},
      {"[solid]", "[fluid]\nliquid = \"water\"\nfilling_angle_deg = 60.0\n[solid]", "pendular"},
      {"[solid]", "[fluid]\nsaturation = 0.05\n[solid]", "needs [fluid] liquid"},
      {"[solid]", "[fluid]\nliquid = \"water\"\n[solid]", "needs saturation or filling_angle_deg"},
      {"name = \"t\"", "name = \"t\"\nmystery = 1", "mystery: unknown key"},
      {"[boundary]", "[boundary\n", "TOML syntax error"},
  };
  for (const Case& c : cases) {
    const std::string m = error_of(replace(good, c.from, c.to));
    EXPECT_NE(m.find(c.expect), std::string::npos) << "expected \"" << c.expect << "\" in: " << m;
  }
}

TEST(Scene, LowerLayerErrorsComeBackInTheScenesTerms) {
  Scene scene = default_scene();
  scene.source = "bed.toml";
  auto said = [&](const Error& e) { return std::string(error_in_scene(scene, e).what()); };
  EXPECT_EQ(said(Error("DEM bed", "initial_fraction: random placement works up to 0.33, got 0.5")),
            "bed.toml: [packing] initial_fraction: random placement works up to 0.33, got 0.5");
  EXPECT_EQ(said(Error("DEM settling", "restitution: must lie in [0.05, 1], got 2")),
            "bed.toml: [dem] restitution: must lie in [0.05, 1], got 2");
  EXPECT_EQ(said(Error("explicit update", "dt_s = 10 s exceeds the stability bound 1 s")),
            "bed.toml: [solve] dt_s = 10 s exceeds the stability bound 1 s");
  EXPECT_EQ(said(Error("steady solver", "solver \"mumps\": unknown")), "bed.toml: [solve] solver \"mumps\": unknown");
  // Anything else gets the file in front; a message that names the file already stays as it is.
  EXPECT_EQ(said(Error("contact 3", "radius too large")), "bed.toml: contact 3: radius too large");
  EXPECT_EQ(said(Error("bed.toml:4", "bad")), "bed.toml:4: bad");
}

TEST(Scene, APeriodicCsvBedIsThePeriodicLattice) {
  // Issue 36: a CSV bed with [packing] periodic_box_m is a periodic cell. The 4^3 sc lattice written as CSV (a
  // column shifted by one period: it is wrapped back) gives the periodic lattice's k_eff to 1e-10 with the seed's
  // chain in vacuum and radical_face's periodic faces in air.
  TempDir dir;
  std::string csv = "x_m,y_m,z_m,radius_m\n";
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i)
        csv += num(1e-3 + 2e-3 * i + (i == 0 ? 8e-3 : 0.0)) + "," + num(1e-3 + 2e-3 * j) + "," + num(1e-3 + 2e-3 * k) +
               ",0.001\n";
  dir.write("bed.csv", csv);
  for (const auto& [model, fluid] : std::vector<std::pair<std::string, std::string>>{
           {"vargas2002", ""}, {"radical_face", "[fluid]\ngas = \"air\"\npressure_Pa = 101325\n"}}) {
    const std::string common = "[solid]\nmaterial = \"glass\"\n[conduction]\nmodel = \"" + model + "\"\n" + fluid +
                               "[boundary]\nkind = \"periodic\"\naxis = \"z\"\n";
    const RunResult from_csv = run_text(common +
                                            "[packing]\nsource = \"file\"\npath = \"bed.csv\"\ncontact_force_N = 1.0\n"
                                            "periodic_box_m = [0.008, 0.008, 0.008]\n",
                                        dir.path());
    const RunResult lattice = run_text(common +
                                       "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [4, 4, 4]\n"
                                       "radius_m = 1e-3\ncontact_force_N = 1.0\n");
    ASSERT_TRUE(from_csv.ok() && lattice.ok()) << model;
    EXPECT_EQ(from_csv.contacts->size(), lattice.contacts->size()) << model;
    EXPECT_NEAR(from_csv.keff.k_eff_W_per_mK / lattice.keff.k_eff_W_per_mK, 1.0, 1e-10) << model;
  }
  // Refused: a box a sphere meets its own image in, the key on a dump or a DEM bed, and a CSV bed without it.
  auto refused = [&](const std::string& packing, const std::string& needle) {
    try {
      run_text("[boundary]\nkind = \"periodic\"\n[packing]\n" + packing, dir.path());
      ADD_FAILURE() << packing;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  refused("source = \"file\"\npath = \"bed.csv\"\ncontact_force_N = 1.0\nperiodic_box_m = [0.008, 0.008, 0.003]\n",
          "a sphere would meet its own image");
  refused("source = \"file\"\nformat = \"liggghts\"\npath = \"bed.csv\"\nperiodic_box_m = [1, 1, 1]\n",
          "only for format = \"csv\"");
  refused("source = \"dem\"\ngenerator = \"bed2d\"\nload_kg = 1.0\nperiodic_box_m = [1, 1, 1]\n",
          "not for source = \"dem\"");
  refused("source = \"file\"\npath = \"bed.csv\"\ncontact_force_N = 1.0\n", "periodic_box_m");
}

TEST(Scene, FilePacking) {
  TempDir dir;
  const auto path = dir.write("s.toml", "[packing]\nsource = \"file\"\npath = \"nope.csv\"\n[boundary]\n");
  const Scene s = load_scene(path);
  EXPECT_EQ(s.packing.path, dir.path() / "nope.csv");
  try {
    run_scene(s, MaterialLibrary::builtin());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("[packing] path: no such file: " + (dir.path() / "nope.csv").string()),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(load_scene(dir.path() / "absent.toml"), Error);
}

}  // namespace
}  // namespace tpdnet::test
