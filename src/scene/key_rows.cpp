// The schema rows' helpers that are more than a line (scene/key_rows.hpp).
#include "scene/key_rows.hpp"

namespace tpdnet::detail::keys {

PackingSource packing_source_from_string(std::string_view s) {
  if (s == "lattice") return PackingSource::lattice;
  if (s == "file") return PackingSource::file;
  if (s == "dem") return PackingSource::dem;
  throw Error("source \"" + std::string(s) + "\"", "unknown packing source (known: lattice, file, dem)");
}

PackingFormat packing_format_from_string(std::string_view s) {
  if (s == "csv") return PackingFormat::csv;
  if (s == "liggghts" || s == "lammps") return PackingFormat::liggghts;
  throw Error("format \"" + std::string(s) + "\"", "unknown packing format (known: csv, liggghts)");
}

SolveMode solve_mode_from_string(std::string_view s) {
  if (s == "steady") return SolveMode::steady;
  if (s == "transient") return SolveMode::transient;
  if (s == "explicit") return SolveMode::explicit_tpd;
  throw Error("mode \"" + std::string(s) + "\"", "unknown solve mode (known: steady, transient, explicit)");
}

TypeMaterials parse_type_materials(const TableView& t, const std::string& key) {
  const toml::value& v = t.raw(key);
  if (!v.is_table() || v.as_table().empty())
    throw Error(t.place(key), "expected a table of atom types to solids, e.g. { 1 = \"ss304\", 2 = \"glass\" }");
  TypeMaterials out;
  for (const auto& [type_text, name] : v.as_table()) {
    long long type = 0;
    const auto [end, ec] = std::from_chars(type_text.data(), type_text.data() + type_text.size(), type);
    if (ec != std::errc() || end != type_text.data() + type_text.size() || type < 1)
      throw Error(t.place(key), "key \"" + type_text + "\" is not an atom type (a positive integer)");
    if (!name.is_string() || name.as_string().str.empty())
      throw Error(t.place(key), "type " + type_text + ": expected the name of a solid");
    out[type] = name.as_string().str;
  }
  return out;
}

std::vector<double> number_array(const TableView& t, const std::string& key) {
  const auto& v = t.raw(key);
  if (!v.is_array()) throw Error(t.place(key), "expected an array of numbers");
  std::vector<double> out;
  for (const auto& e : v.as_array()) {
    if (!(e.is_floating() || e.is_integer())) throw Error(t.place(key), "expected numbers");
    const double x = e.is_floating() ? e.as_floating() : static_cast<double>(e.as_integer());
    if (!std::isfinite(x)) throw Error(t.place(key), "must be finite");
    out.push_back(x);
  }
  return out;
}

void in_range(const TableView& t, const std::string& key, double x, bool ok, const std::string& range) {
  if (!ok) throw Error(t.place(key), "must lie in " + range + ", got " + TableView::format(x));
}

void set_override(Scene& s, const std::string& key, double x) {
  for (auto& [k, v] : s.solid_overrides)
    if (k == key) {
      v = x;
      return;
    }
  s.solid_overrides.emplace_back(key, x);
}

SceneValue get_override(const Scene& s, std::string_view key) {
  for (const auto& [k, v] : s.solid_overrides)
    if (k == key) return v;
  return {};
}

void clear_override(Scene& s, std::string_view key) {
  std::erase_if(s.solid_overrides, [&](const auto& kv) { return kv.first == key; });
}

std::string_view conduction_model_choices() {
  static const std::string choices = [] {
    std::string out(auto_conduction_model);
    for (const auto& name : conduction_model_names()) out += " | " + name;
    return out;
  }();
  return choices;
}

}  // namespace tpdnet::detail::keys
