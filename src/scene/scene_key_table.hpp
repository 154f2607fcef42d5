// The options schema's rows with their readers and getters (private to the scene layer): the scene
// reader reads each section through read_section.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "base/toml_access.hpp"
#include "tpdnet/scene/scene_keys.hpp"

namespace tpdnet::detail {

struct SceneKey {
  SceneKeyInfo info;
  // Reads the key from `table` (which has it) into `scene`, with every check of the value alone; errors
  // name table.place(key).
  void (*read)(const TableView& table, const std::string& key, Scene& scene) = nullptr;
  SceneValue (*get)(const Scene& scene) = nullptr;
  void (*clear)(Scene& scene) = nullptr;  // optional keys only: back to "left out"
};

const std::vector<SceneKey>& scene_key_table();

// The names of a section's keys, in the schema's order.
std::vector<std::string> section_key_names(std::string_view section);

// Reads the keys of `section` that `table` has, in the schema's order. Any other key is an error listing
// the section's keys, except sub-tables when `subtables_allowed` ([solid.NAME] materials).
void read_section(const TableView& table, std::string_view section, Scene& scene, bool subtables_allowed = false);

// parse_scene on TOML already parsed, or built in memory (`located` false: places name `source_name`).
Scene parse_scene_table(const toml::value& root, const std::string& source_name, const std::filesystem::path& base_dir,
                        bool located, SceneUse use = SceneUse::solve);

}  // namespace tpdnet::detail
