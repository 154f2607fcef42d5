// The options schema: every plain scene key with its reader (the checks of its value alone) and its
// getter. Relations between keys are checked by parse_scene (keys given together) and validate_scene.
#include "tpdnet/scene/scene_keys.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "scene/key_rows.hpp"
#include "scene/scene_key_table.hpp"
#include "solvers/solver_rule.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet {

namespace {

using detail::SceneKey;
using detail::TableView;

std::vector<SceneKey> make_table() {
  std::vector<SceneKey> table;
  for (auto* section : {&detail::keys::top_level_keys, &detail::keys::packing_bed_keys,
                        &detail::keys::packing_file_keys, &detail::keys::packing_dem_keys, &detail::keys::dem_keys,
                        &detail::keys::solid_keys, &detail::keys::conduction_keys, &detail::keys::fluid_keys,
                        &detail::keys::boundary_keys, &detail::keys::correlations_keys, &detail::keys::solve_keys}) {
    std::vector<SceneKey> rows = section();
    table.insert(table.end(), std::make_move_iterator(rows.begin()), std::make_move_iterator(rows.end()));
  }
  return table;
}

// A SceneValue as a TOML value, for reading it through the key's reader.
toml::value to_toml(const SceneValue& v) {
  return std::visit(
      [](const auto& x) -> toml::value {
        using X = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<X, std::monostate>) {
          return toml::value();
        } else if constexpr (std::is_same_v<X, long long>) {
          return toml::value(static_cast<toml::integer>(x));
        } else if constexpr (std::is_same_v<X, std::vector<long long>>) {
          toml::array a;
          for (long long e : x) a.emplace_back(static_cast<toml::integer>(e));
          return toml::value(a);
        } else if constexpr (std::is_same_v<X, std::vector<double>>) {
          toml::array a(x.begin(), x.end());
          return toml::value(a);
        } else if constexpr (std::is_same_v<X, std::map<std::string, std::string>>) {
          toml::table t;
          for (const auto& [k, e] : x) t.emplace(k, e);
          return toml::value(t);
        } else {
          return toml::value(x);
        }
      },
      v);
}

}  // namespace

std::string to_string(KeyType type) {
  switch (type) {
    case KeyType::boolean:
      return "boolean";
    case KeyType::integer:
      return "integer";
    case KeyType::number:
      return "number";
    case KeyType::string:
      return "string";
    case KeyType::integers:
      return "integers";
    case KeyType::numbers:
      return "numbers";
    case KeyType::table:
      return "table";
  }
  return "?";
}

namespace detail {

const std::vector<SceneKey>& scene_key_table() {
  static const std::vector<SceneKey> table = make_table();
  return table;
}

std::vector<std::string> section_key_names(std::string_view section) {
  std::vector<std::string> names;
  for (const SceneKey& k : scene_key_table())
    if (k.info.section == section) names.emplace_back(k.info.name);
  return names;
}

void read_section(const TableView& table, std::string_view section, Scene& scene, bool subtables_allowed) {
  const std::vector<std::string> known = section_key_names(section);
  for (const auto& [key, value] : table.table().as_table()) {
    if (subtables_allowed && value.is_table()) continue;
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      throw Error(table.place(key), "unknown key (known keys: " + join(known) +
                                        (subtables_allowed ? "; or a [" + std::string(section) + ".NAME] table" : "") +
                                        ")");
    }
  }
  for (const SceneKey& k : scene_key_table()) {
    const std::string name(k.info.name);
    if (k.info.section == section && table.has(name)) k.read(table, name, scene);
  }
}

}  // namespace detail

const std::vector<SceneKeyInfo>& scene_keys() {
  static const std::vector<SceneKeyInfo> keys = [] {
    std::vector<SceneKeyInfo> out;
    for (const auto& k : detail::scene_key_table()) out.push_back(k.info);
    return out;
  }();
  return keys;
}

namespace {
const SceneKey* find_key(std::string_view dotted) {
  for (const SceneKey& k : detail::scene_key_table())
    if (k.info.dotted() == dotted) return &k;
  return nullptr;
}
const SceneKey& key_or_throw(std::string_view dotted) {
  if (const SceneKey* k = find_key(dotted)) return *k;
  const auto dot = dotted.find('.');
  const std::string_view section = dot == std::string_view::npos ? std::string_view() : dotted.substr(0, dot);
  std::vector<std::string> in_section;
  for (const SceneKey& k : detail::scene_key_table())
    if (k.info.section == section) in_section.push_back(k.info.dotted());
  const std::string known = detail::join(in_section);
  throw Error("key \"" + std::string(dotted) + "\"",
              known.empty() ? "no such scene key (sections: packing, dem, solid, conduction, fluid, boundary, "
                              "correlations, solve; tpdnet keys lists them)"
                            : "no such scene key (known: " + known + ")");
}
// scene_keys() holds the table's infos in the table's order.
const SceneKeyInfo& info_of(const SceneKey& key) {
  return scene_keys()[static_cast<std::size_t>(&key - detail::scene_key_table().data())];
}
}  // namespace

const SceneKeyInfo* find_scene_key(std::string_view dotted) {
  const SceneKey* k = find_key(dotted);
  return k ? &info_of(*k) : nullptr;
}

const SceneKeyInfo& scene_key(std::string_view dotted) { return info_of(key_or_throw(dotted)); }

SceneValue scene_value(const Scene& scene, std::string_view dotted) { return key_or_throw(dotted).get(scene); }

std::vector<SceneValue> scene_values(const Scene& scene) {
  std::vector<SceneValue> values;
  for (const SceneKey& k : detail::scene_key_table()) values.push_back(k.get(scene));
  return values;
}

void set_scene_value(Scene& scene, std::string_view dotted, const SceneValue& value, const std::string& origin) {
  const SceneKey& key = key_or_throw(dotted);
  const std::string name(key.info.name);
  const std::string place =
      origin + ": " + (key.info.section.empty() ? name : "[" + std::string(key.info.section) + "] " + name);
  Scene next = scene;  // so that a refused value leaves `scene` as it was
  if (std::holds_alternative<std::monostate>(value)) {
    if (!key.clear)
      throw Error(place, "cannot be left out (its default is " + std::string(key.info.default_value) + ")");
    key.clear(next);
  } else {
    const toml::value table(toml::table{{name, to_toml(value)}});
    const TableView view(table, std::string(key.info.section), origin, false);
    key.read(view, name, next);
    if (dotted == "fluid.saturation") next.fluid.filling_angle_deg.reset();
    if (dotted == "fluid.filling_angle_deg") next.fluid.saturation.reset();
  }
  scene = std::move(next);
}

}  // namespace tpdnet
