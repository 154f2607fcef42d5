// The options schema: every key reads back what is set, setting by name makes the same checks (and the
// same scene) as the TOML reader, the JSON echo holds every key, and docs/scenes.md's scene reference names
// exactly the schema's keys.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "tpdnet/base/error.hpp"
#include "tpdnet/output/results.hpp"
#include "tpdnet/scene/scene.hpp"
#include "tpdnet/scene/scene_keys.hpp"

namespace tpdnet {
namespace {

const char* const lattice_scene = R"(
[packing]
source = "lattice"
lattice = "sc"
cells = [3, 3, 3]
radius_m = 1e-3
contact_force_N = 1.0
[boundary]
hot_K = 310.0
cold_K = 300.0
)";

Scene lattice() { return parse_scene(lattice_scene, "lattice.toml", "."); }

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SceneKeys, NamesAreUniqueAndDocumented) {
  std::set<std::string> seen;
  for (const SceneKeyInfo& k : scene_keys()) {
    EXPECT_TRUE(seen.insert(k.dotted()).second) << k.dotted();
    EXPECT_FALSE(k.doc.empty()) << k.dotted();
    EXPECT_FALSE(k.default_value.empty()) << k.dotted();
    EXPECT_EQ(find_scene_key(k.dotted()), &k);
  }
  EXPECT_EQ(find_scene_key("fluid.no_such_key"), nullptr);
}

TEST(SceneKeys, SweepableKeysAreTheSchemasNumbers) {
  const auto& keys = sweepable_scene_keys();
  EXPECT_EQ(keys.size(), 8u);
  for (const auto& k : keys) {
    EXPECT_TRUE(scene_key(k).sweepable);
    EXPECT_EQ(scene_key(k).type, KeyType::number);
  }
}

// Setting every key to the value it reads back leaves the scene as it was (the reader accepts what the
// getter gives), for a lattice, a DEM and a transient scene.
TEST(SceneKeys, EveryValueReadsBackUnchanged) {
  Scene dem = default_scene();
  dem.packing.source = PackingSource::dem;
  dem.packing.bed.generator = dem::Generator::coaxial3d;
  Scene transient = lattice();
  set_scene_value(transient, "solve.mode", std::string("transient"));
  set_scene_value(transient, "solve.t_end_s", 10.0);
  for (const Scene& scene : {lattice(), default_scene(), dem, transient}) {
    const nlohmann::json before = scene_to_json(scene);
    Scene copy = scene;
    int set = 0;
    for (const SceneKeyInfo& k : scene_keys()) {
      const SceneValue v = scene_value(copy, k.dotted());
      if (std::holds_alternative<std::monostate>(v)) continue;
      set_scene_value(copy, k.dotted(), v);
      ++set;
    }
    EXPECT_GT(set, 30);
    EXPECT_EQ(scene_to_json(copy), before);
  }
}

// A key set by name gives the scene the TOML reader gives for the same value.
TEST(SceneKeys, SettingByNameEqualsReadingTheFile) {
  struct Case {
    const char* key;
    SceneValue value;
    const char* toml;
  };
  const Case cases[] = {
      {"fluid.gas", std::string("helium"), "[fluid]\ngas = \"helium\"\npressure_Pa = 0.0\n"},
      {"fluid.kennard", std::string("as-printed"), "[fluid]\nkennard = \"as-printed\"\n"},
      {"solid.conductivity_W_per_mK", 1.5, "[solid]\nconductivity_W_per_mK = 1.5\n"},
      {"boundary.axis", std::string("x"), ""},
      {"conduction.model", std::string("gap_integral"), "[conduction]\nmodel = \"gap_integral\"\n"},
      {"correlations.zbs_flattening", 0.01, "[correlations]\nzbs_flattening = 0.01\n"},
      {"solve.ordering", std::string("natural"), "[solve]\nordering = \"natural\"\n"},
      {"packing.cells", std::vector<long long>{4, 2, 5}, ""},
  };
  for (const Case& c : cases) {
    Scene by_name = lattice();
    set_scene_value(by_name, c.key, c.value);
    std::string text = lattice_scene;
    if (std::string(c.key) == "boundary.axis") text += "axis = \"x\"\n";
    if (std::string(c.key) == "packing.cells")
      text = std::regex_replace(text, std::regex("cells = \\[3, 3, 3\\]"), "cells = [4, 2, 5]");
    text += c.toml;
    const Scene read = parse_scene(text, "lattice.toml", ".");
    EXPECT_EQ(scene_to_json(by_name), scene_to_json(read)) << c.key;
  }
}

TEST(SceneKeys, SettingChecksLikeTheReaderAndKeepsTheSceneOnError) {
  Scene s = lattice();
  const nlohmann::json before = scene_to_json(s);
  EXPECT_EQ(message_of([&] { set_scene_value(s, "fluid.pressure_Pa", -1.0, "python"); }),
            "python: [fluid] pressure_Pa: must not be negative, got -1");
  EXPECT_EQ(message_of([&] { set_scene_value(s, "fluid.pressure_Pa", std::string("high"), "python"); }),
            "python: [fluid] pressure_Pa: expected a number, got string");
  EXPECT_EQ(message_of([&] { set_scene_value(s, "solve.rtol", 0.5); }).rfind("scene: [solve] rtol: must lie in", 0),
            0u);
  // Relations between keys are checked by validate_scene (a key at a time could not reach every valid scene).
  Scene cold = s;
  set_scene_value(cold, "boundary.hot_K", 290.0);
  EXPECT_EQ(message_of([&] { validate_scene(cold); }), "[boundary] hot_K: hot_K = 290 must exceed cold_K = 300");
  EXPECT_NE(
      message_of([&] { set_scene_value(s, "fluid.presure_Pa", 1.0); }).find("known: fluid.gas, fluid.pressure_Pa"),
      std::string::npos);
  EXPECT_NE(message_of([&] { set_scene_value(s, "boundary.hot_K", SceneValue{}); }).find("cannot be left out"),
            std::string::npos);
  EXPECT_EQ(scene_to_json(s), before);  // every refused value left the scene as it was
}

TEST(SceneKeys, SaturationAndFillingAngleReplaceEachOther) {
  Scene s = lattice();
  set_scene_value(s, "fluid.liquid", std::string("water"));
  EXPECT_NE(message_of([&] { validate_scene(s); }).find("a liquid needs saturation or filling_angle_deg"),
            std::string::npos);
  set_scene_value(s, "fluid.filling_angle_deg", 20.0);
  validate_scene(s);
  set_scene_value(s, "fluid.saturation", 0.1);
  EXPECT_TRUE(std::holds_alternative<std::monostate>(scene_value(s, "fluid.filling_angle_deg")));
  EXPECT_EQ(std::get<double>(scene_value(s, "fluid.saturation")), 0.1);
  validate_scene(s);
  set_scene_value(s, "fluid.liquid", SceneValue{});
  EXPECT_NE(message_of([&] { validate_scene(s); }).find("needs [fluid] liquid"), std::string::npos);
}

TEST(SceneKeys, EchoHoldsEveryKey) {
  const nlohmann::json j = scene_to_json(default_scene());
  for (const SceneKeyInfo& k : scene_keys()) {
    const nlohmann::json& section = k.section.empty() ? j : j.at(std::string(k.section));
    EXPECT_TRUE(section.contains(std::string(k.name))) << k.dotted();
  }
  EXPECT_EQ(j["fluid"]["temperature_K"], 305.0);  // a default that depends on other keys, filled in
  EXPECT_TRUE(j["fluid"]["liquid"].is_null());    // left out
}

// docs/scenes.md's annotated block is the scene reference: every schema key is named there, and every
// `key =` there is a schema key.
TEST(SceneKeys, DocsReferenceMatchesTheSchema) {
  std::ifstream in(std::string(TPDNET_SOURCE_DIR) + "/docs/scenes.md");
  ASSERT_TRUE(in);
  std::stringstream text;
  text << in.rdbuf();
  const std::string readme = text.str();
  const auto begin = readme.find("# Scene files");
  ASSERT_NE(begin, std::string::npos);
  const auto block_begin = readme.find("```toml", begin);
  const auto block_end = readme.find("```", block_begin + 7);
  const std::string block = readme.substr(block_begin, block_end - block_begin);
  std::set<std::string> written;
  const std::regex key_eq(R"((?:^|[^A-Za-z0-9_])([A-Za-z][A-Za-z0-9_]*) = )");
  for (auto it = std::sregex_iterator(block.begin(), block.end(), key_eq); it != std::sregex_iterator(); ++it)
    written.insert((*it)[1]);
  std::set<std::string> names;
  for (const SceneKeyInfo& k : scene_keys()) {
    names.insert(std::string(k.name));
    const std::regex word("\\b" + std::string(k.name) + "\\b");
    EXPECT_TRUE(std::regex_search(block, word)) << k.dotted() << " is missing from docs/scenes.md's scene reference";
  }
  for (const auto& w : written)
    EXPECT_TRUE(names.count(w)) << "docs/scenes.md's scene reference has \"" << w << " =\", not a key";
}

}  // namespace
}  // namespace tpdnet
