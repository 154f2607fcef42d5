// Material tables: the built-in values of seed Table 1 (glass k corrected), sources, lookup errors, and the
// materials and overrides a scene defines.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "test_support.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/bed/materials.hpp"

namespace tpdnet {
namespace {

TEST(Materials, BuiltinHoldsSeedTableOne) {
  const MaterialLibrary lib = MaterialLibrary::builtin();
  const Solid& steel = lib.solid("ss304");
  EXPECT_EQ(steel.density_kg_per_m3, 7500.0);
  EXPECT_EQ(steel.poisson_ratio, 0.29);
  EXPECT_EQ(steel.youngs_modulus_Pa, 193e9);
  EXPECT_EQ(steel.conductivity_W_per_mK, 15.0);
  EXPECT_EQ(steel.heat_capacity_J_per_kgK, 506.0);
  EXPECT_EQ(steel.friction_coefficient, 0.29);
  const Solid& glass = lib.solid("glass");
  EXPECT_EQ(glass.density_kg_per_m3, 2600.0);
  EXPECT_EQ(glass.youngs_modulus_Pa, 70e9);
  EXPECT_EQ(glass.conductivity_W_per_mK, 1.06);
  // The corrected glass conductivity is the one the seed's own diffusivity implies: k = alpha rho c.
  EXPECT_NEAR(glass.conductivity_W_per_mK, 5.1e-7 * 2600.0 * 800.0, 0.001);
  // Steel's diffusivity in Table 1 is consistent with its k, rho, c to the printed digits.
  EXPECT_NEAR(steel.conductivity_W_per_mK / (steel.density_kg_per_m3 * steel.heat_capacity_J_per_kgK), 3.95e-6,
              0.01e-6);
}

TEST(Materials, CompiledTablesEqualTheDataFilesRead) {
  // The built-in tables are written at build time by src/tools/embed_materials.cpp; reading the data
  // files here with the TOML readers must give every entry and every value back, bit for bit.
  auto read = [](const std::string& name) {
    std::ifstream in(std::string(TPDNET_SOURCE_DIR) + "/data/" + name);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  };
  MaterialLibrary files = MaterialLibrary::from_toml(read("materials.toml"), "materials.toml");
  files.add_toml(read("fluids.toml"), "fluids.toml");
  const MaterialLibrary built = MaterialLibrary::builtin();
  ASSERT_EQ(built.solid_names(), files.solid_names());
  ASSERT_EQ(built.gas_names(), files.gas_names());
  ASSERT_EQ(built.liquid_names(), files.liquid_names());
  for (const auto& name : files.solid_names()) {
    const Solid &a = built.solid(name), &b = files.solid(name);
    EXPECT_EQ(a.description, b.description);
    EXPECT_EQ(a.density_kg_per_m3, b.density_kg_per_m3) << name;
    EXPECT_EQ(a.poisson_ratio, b.poisson_ratio) << name;
    EXPECT_EQ(a.youngs_modulus_Pa, b.youngs_modulus_Pa) << name;
    EXPECT_EQ(a.conductivity_W_per_mK, b.conductivity_W_per_mK) << name;
    EXPECT_EQ(a.heat_capacity_J_per_kgK, b.heat_capacity_J_per_kgK) << name;
    EXPECT_EQ(a.friction_coefficient, b.friction_coefficient) << name;
    EXPECT_EQ(a.sources, b.sources) << name;
  }
  for (const auto& name : files.gas_names()) {
    const Gas &a = built.gas(name), &b = files.gas(name);
    EXPECT_EQ(a.molar_mass_kg_per_mol, b.molar_mass_kg_per_mol) << name;
    EXPECT_EQ(a.molecular_diameter_m, b.molecular_diameter_m) << name;
    EXPECT_EQ(a.prandtl, b.prandtl) << name;
    EXPECT_EQ(a.heat_capacity_ratio, b.heat_capacity_ratio) << name;
    EXPECT_EQ(a.heat_capacity_J_per_kgK, b.heat_capacity_J_per_kgK) << name;
    EXPECT_EQ(a.accommodation, b.accommodation) << name;
    EXPECT_EQ(a.conductivity_W_per_mK.T_K, b.conductivity_W_per_mK.T_K) << name;
    EXPECT_EQ(a.conductivity_W_per_mK.value, b.conductivity_W_per_mK.value) << name;
    EXPECT_EQ(a.sources, b.sources) << name;
  }
  for (const auto& name : files.liquid_names()) {
    const Liquid &a = built.liquid(name), &b = files.liquid(name);
    EXPECT_EQ(a.density_kg_per_m3, b.density_kg_per_m3) << name;
    EXPECT_EQ(a.surface_tension_N_per_m, b.surface_tension_N_per_m) << name;
    EXPECT_EQ(a.conductivity_W_per_mK.T_K, b.conductivity_W_per_mK.T_K) << name;
    EXPECT_EQ(a.conductivity_W_per_mK.value, b.conductivity_W_per_mK.value) << name;
    EXPECT_EQ(a.sources, b.sources) << name;
  }
}

TEST(Materials, EveryValueNamesItsSource) {
  const MaterialLibrary lib = MaterialLibrary::builtin();
  for (const auto& name : lib.solid_names()) {
    const Solid& s = lib.solid(name);
    for (const char* key : {"density_kg_per_m3", "poisson_ratio", "youngs_modulus_Pa", "conductivity_W_per_mK",
                            "heat_capacity_J_per_kgK", "friction_coefficient"}) {
      const auto it = s.sources.find(key);
      ASSERT_NE(it, s.sources.end()) << name << "." << key << " has no source";
      EXPECT_FALSE(it->second.empty());
    }
  }
}

TEST(Materials, UnknownNameListsTheKnownOnes) {
  const MaterialLibrary lib = MaterialLibrary::builtin();
  try {
    lib.solid("unobtainium");
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("unobtainium"), std::string::npos);
    EXPECT_NE(m.find("glass"), std::string::npos);
    EXPECT_NE(m.find("ss304"), std::string::npos);
  }
}

TEST(Materials, BadTablesAreErrorsNamingTheKey) {
  auto message = [](const std::string& text) {
    try {
      MaterialLibrary::from_toml(text, "mats.toml");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string ok_rest =
      "poisson_ratio = 0.3\nyoungs_modulus_Pa = 1e9\nconductivity_W_per_mK = 1.0\nheat_capacity_J_per_kgK = 1.0\n";
  EXPECT_NE(message("[solid.x]\ndensity_kg_per_m3 = -1.0\n" + ok_rest).find("density_kg_per_m3"), std::string::npos);
  EXPECT_NE(message("[solid.x]\ndensity_kg_per_m3 = \"heavy\"\n" + ok_rest).find("expected a number"),
            std::string::npos);
  EXPECT_NE(message("[solid.x]\n" + ok_rest).find("density_kg_per_m3: missing"), std::string::npos);
  EXPECT_NE(message("[solid.x]\ndensity_kg_per_m3 = 1.0\nrho = 3.0\n" + ok_rest).find("unknown key"),
            std::string::npos);
  EXPECT_NE(message("[solid.x\n").find("syntax"), std::string::npos);
}

// A scene may define its own materials (every value with a source) and override one property of a named
// one. In vacuum the sc lattice's k_eff is H/(2r) with H = 2 k a (Hertz), so it scales with k_s exactly.
std::string chain_scene(const std::string& solid) {
  return "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [3, 3, 3]\nradius_m = 1e-3\ncontact_force_N = "
         "1.0\n" +
         solid + "[conduction]\nmodel = \"vargas2002\"\n[boundary]\nkind = \"slab\"\naxis = \"z\"\n";
}

TEST(SceneMaterials, DefinedSolidsAndOverrides) {
  const double glass_H = test::equal_sphere_contact_conductance(1.06, 70e9, 0.25, 1e-3, 1.0);
  const RunResult glass = test::run_text(chain_scene("[solid]\nmaterial = \"glass\"\n"));
  ASSERT_TRUE(glass.ok());
  EXPECT_NEAR(glass.keff.k_eff_W_per_mK, glass_H / 2e-3, 1e-9 * glass_H);
  // Override the conductivity of glass: the same Hertz contacts, twice the conductance.
  const RunResult hot = test::run_text(chain_scene("[solid]\nmaterial = \"glass\"\nconductivity_W_per_mK = 2.12\n"));
  ASSERT_TRUE(hot.ok());
  EXPECT_NEAR(hot.keff.k_eff_W_per_mK, 2.0 * glass.keff.k_eff_W_per_mK, 1e-12);
  // Override the modulus: a = (3 F R* / 4 E*)^(1/3) grows by 8^(1/3) = 2 when E falls 8x.
  const RunResult soft = test::run_text(chain_scene("[solid]\nmaterial = \"glass\"\nyoungs_modulus_Pa = 8.75e9\n"));
  EXPECT_NEAR(soft.keff.k_eff_W_per_mK, 2.0 * glass.keff.k_eff_W_per_mK, 1e-12);
  // A solid of the scene's own.
  const std::string own =
      "[solid]\nmaterial = \"alumina\"\n[solid.alumina]\ndensity_kg_per_m3 = 3900.0\npoisson_ratio = 0.22\n"
      "youngs_modulus_Pa = 370e9\nconductivity_W_per_mK = 30.0\nheat_capacity_J_per_kgK = 880.0\n"
      "[solid.alumina.source]\ndensity_kg_per_m3 = \"user\"\npoisson_ratio = \"user\"\nyoungs_modulus_Pa = \"user\"\n"
      "conductivity_W_per_mK = \"user\"\nheat_capacity_J_per_kgK = \"user\"\n";
  const RunResult alumina = test::run_text(chain_scene(own));
  ASSERT_TRUE(alumina.ok());
  const double H = test::equal_sphere_contact_conductance(30.0, 370e9, 0.22, 1e-3, 1.0);
  EXPECT_NEAR(alumina.keff.k_eff_W_per_mK, H / 2e-3, 1e-9 * H);
}

TEST(SceneMaterials, EveryValueNeedsASourceAndKeysAreChecked) {
  auto message = [](const std::string& solid) {
    try {
      parse_scene(chain_scene(solid), "own.toml", ".");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string no_source =
      "[solid]\nmaterial = \"x\"\n[solid.x]\ndensity_kg_per_m3 = 3900.0\npoisson_ratio = 0.22\n"
      "youngs_modulus_Pa = 370e9\nconductivity_W_per_mK = 30.0\nheat_capacity_J_per_kgK = 880.0\n";
  EXPECT_NE(message(no_source).find("needs a source for every value"), std::string::npos) << message(no_source);
  EXPECT_NE(message("[solid]\nconductivity = 3.0\n").find("unknown key"), std::string::npos);
  EXPECT_NE(message("[solid]\nconductivity_W_per_mK = -3.0\n").find("conductivity_W_per_mK"), std::string::npos);
  EXPECT_NE(message("[solid]\npoisson_ratio = 0.7\n").find("(-1, 0.5)"), std::string::npos);
}

TEST(SceneMaterials, PackingMaterialColumnOverridingTheSceneWarns) {
  test::TempDir dir;
  dir.write("two.csv", "x_m,y_m,z_m,radius_m,material\n0,0,0,0.001,ss304\n0,0,0.002,0.001,ss304\n");
  const RunResult r = test::run_text(
      "[packing]\nsource = \"file\"\npath = \"two.csv\"\ncontact_force_N = 1.0\n[solid]\nmaterial = \"glass\"\n"
      "[boundary]\nkind = \"slab\"\naxis = \"z\"\n",
      dir.path());
  ASSERT_TRUE(r.ok());
  bool warned = false;
  for (const auto& w : r.warnings)
    warned = warned || w.find("material column names \"ss304\" for 2 particles") != std::string::npos;
  EXPECT_TRUE(warned);
}

}  // namespace
}  // namespace tpdnet
