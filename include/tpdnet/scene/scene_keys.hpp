// The scene's options schema: one table of every plain scene key (section, name, type, unit, default,
// allowed values, doc). The TOML reader reads through it, the JSON echo and `tpdnet keys` print it,
// sweeps and the Python module get and set keys by their dotted names through it.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "tpdnet/scene/scene.hpp"

namespace tpdnet {

// A key's value as read or set: none (an optional key left out), or one of the key types.
using SceneValue = std::variant<std::monostate, bool, long long, double, std::string, std::vector<long long>,
                                std::vector<double>, std::map<std::string, std::string>>;

enum class KeyType { boolean, integer, number, string, integers, numbers, table };
std::string to_string(KeyType type);

struct SceneKeyInfo {
  std::string_view section;        // "fluid"; "" for the top level
  std::string_view name;           // "pressure_Pa"
  KeyType type = KeyType::number;  // what the TOML value (or a Python value) must be
  std::string_view unit;           // SI unit of a number ("" when it has none)
  std::string_view default_value;  // as a person reads it: "0", "required", "(hot_K + cold_K) / 2", ...
  std::string_view allowed;        // names ("steady | transient | explicit") or a range ("(0, 1]")
  std::string_view doc;            // one line
  bool sweepable = false;          // a number `tpdnet sweep` and Model.k_eff may vary on one bed
  std::string dotted() const {
    return section.empty() ? std::string(name) : std::string(section) + "." + std::string(name);
  }
};

// Every key, in the order the reader reads them (a key read later may depend on one read earlier).
const std::vector<SceneKeyInfo>& scene_keys();
// The key named "section.name" (or "name" at the top level); nullptr when there is none.
const SceneKeyInfo* find_scene_key(std::string_view dotted);
// Throws tpdnet::Error naming `dotted` and listing the sections' keys when there is no such key.
const SceneKeyInfo& scene_key(std::string_view dotted);

// The key's value in `scene`, defaults filled in (a default that depends on other keys, such as the
// fluid temperature, is computed); none for an optional key with no default that is left out.
SceneValue scene_value(const Scene& scene, std::string_view dotted);
// Every key's value, in the order of scene_keys().
std::vector<SceneValue> scene_values(const Scene& scene);
// Sets one key with the checks the TOML reader makes of its value; none clears an optional key. Errors
// name "`origin`: [section] name", and leave `scene` unchanged. Relations between keys (hot above cold,
// a liquid needs an amount) are validate_scene's: call it once the keys are set. Saturation and filling
// angle replace each other; setting the gas to vacuum drops the pressure.
void set_scene_value(Scene& scene, std::string_view dotted, const SceneValue& value,
                     const std::string& origin = "scene");

}  // namespace tpdnet
