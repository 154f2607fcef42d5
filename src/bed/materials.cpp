// Material tables: parsing, validation and lookup.
#include "tpdnet/bed/materials.hpp"

#include <algorithm>

#include "base/toml_access.hpp"
#include "bed/material_tables.hpp"

namespace tpdnet {

namespace {

using detail::TableView;

double required_positive(const TableView& t, const char* key) {
  auto x = t.positive_number(key);
  if (!x) throw Error(t.place(key), "missing required key");
  return *x;
}

std::map<std::string, std::string> read_sources(const TableView& t) {
  std::map<std::string, std::string> out;
  if (!t.has("source")) return out;
  if (!t.raw("source").is_table()) throw Error(t.place("source"), "expected a table of strings");
  for (const auto& [key, src] : t.raw("source").as_table()) {
    if (!src.is_string()) throw Error(detail::where(src, t.name() + ".source", key), "expected a string");
    out[key] = src.as_string().str;
  }
  return out;
}

TemperatureTable read_table(const TableView& t, const char* T_key, const char* value_key) {
  TemperatureTable table;
  for (const auto& [key, out] : {std::pair{T_key, &table.T_K}, std::pair{value_key, &table.value}}) {
    if (!t.has(key)) throw Error(t.place(key), "missing required key");
    const auto& v = t.raw(key);
    if (!v.is_array()) throw Error(t.place(key), "expected an array of numbers");
    for (const auto& e : v.as_array()) {
      if (!(e.is_floating() || e.is_integer())) throw Error(t.place(key), "expected an array of numbers");
      const double x = e.is_floating() ? e.as_floating() : static_cast<double>(e.as_integer());
      if (!(x > 0.0)) throw Error(t.place(key), "entries must be positive");
      out->push_back(x);
    }
  }
  if (table.T_K.size() != table.value.size() || table.T_K.empty())
    throw Error(t.place(value_key), std::string("needs as many entries as ") + T_key);
  if (!std::is_sorted(table.T_K.begin(), table.T_K.end()) ||
      std::adjacent_find(table.T_K.begin(), table.T_K.end()) != table.T_K.end())
    throw Error(t.place(T_key), "temperatures must increase strictly");
  return table;
}

Solid parse_solid(const std::string& name, const TableView& t) {
  t.reject_unknown_keys({"description", "density_kg_per_m3", "poisson_ratio", "youngs_modulus_Pa",
                         "conductivity_W_per_mK", "heat_capacity_J_per_kgK", "friction_coefficient", "source"});
  Solid s;
  s.name = name;
  s.description = t.string("description").value_or(name);
  s.density_kg_per_m3 = required_positive(t, "density_kg_per_m3");
  s.youngs_modulus_Pa = required_positive(t, "youngs_modulus_Pa");
  s.conductivity_W_per_mK = required_positive(t, "conductivity_W_per_mK");
  s.heat_capacity_J_per_kgK = required_positive(t, "heat_capacity_J_per_kgK");
  s.poisson_ratio = t.required_number("poisson_ratio");
  if (!(s.poisson_ratio > -1.0 && s.poisson_ratio < 0.5))
    throw Error(t.place("poisson_ratio"), "must lie in (-1, 0.5), got " + TableView::format(s.poisson_ratio));
  s.friction_coefficient = t.non_negative_number("friction_coefficient").value_or(0.0);
  s.sources = read_sources(t);
  return s;
}

Gas parse_gas(const std::string& name, const TableView& t) {
  t.reject_unknown_keys({"molar_mass_kg_per_mol", "molecular_diameter_m", "prandtl", "heat_capacity_ratio",
                         "heat_capacity_J_per_kgK", "accommodation", "conductivity_T_K", "conductivity_W_per_mK",
                         "source"});
  Gas g;
  g.name = name;
  g.molar_mass_kg_per_mol = required_positive(t, "molar_mass_kg_per_mol");
  g.molecular_diameter_m = required_positive(t, "molecular_diameter_m");
  g.prandtl = required_positive(t, "prandtl");
  g.heat_capacity_ratio = required_positive(t, "heat_capacity_ratio");
  if (!(g.heat_capacity_ratio > 1.0)) throw Error(t.place("heat_capacity_ratio"), "must exceed 1");
  g.heat_capacity_J_per_kgK = required_positive(t, "heat_capacity_J_per_kgK");
  if (auto a = t.positive_number("accommodation")) {
    if (*a > 1.0) throw Error(t.place("accommodation"), "must lie in (0, 1]");
    g.accommodation = *a;
  }
  g.conductivity_W_per_mK = read_table(t, "conductivity_T_K", "conductivity_W_per_mK");
  g.sources = read_sources(t);
  return g;
}

Liquid parse_liquid(const std::string& name, const TableView& t) {
  t.reject_unknown_keys(
      {"density_kg_per_m3", "surface_tension_N_per_m", "conductivity_T_K", "conductivity_W_per_mK", "source"});
  Liquid l;
  l.name = name;
  l.density_kg_per_m3 = required_positive(t, "density_kg_per_m3");
  l.surface_tension_N_per_m = required_positive(t, "surface_tension_N_per_m");
  l.conductivity_W_per_mK = read_table(t, "conductivity_T_K", "conductivity_W_per_mK");
  l.sources = read_sources(t);
  return l;
}

template <class Map>
std::vector<std::string> names_of(const Map& m) {
  std::vector<std::string> names;
  for (const auto& [name, v] : m) names.push_back(name);
  return names;
}

template <class Map>
const typename Map::mapped_type& lookup(const Map& m, std::string_view name, const char* kind) {
  auto it = m.find(name);
  if (it == m.end()) {
    throw Error(std::string(kind) + " \"" + std::string(name) + "\"",
                std::string("unknown ") + kind + " (known: " + detail::join(names_of(m)) + ")");
  }
  return it->second;
}

}  // namespace

double TemperatureTable::at(double T, const std::string& what) const {
  if (!(T >= T_K.front() && T <= T_K.back()))
    throw Error(what, "temperature " + TableView::format(T) + " K lies outside the tabulated range [" +
                          TableView::format(T_K.front()) + ", " + TableView::format(T_K.back()) + "] K");
  if (T_K.size() == 1) return value.front();
  const auto hi =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::upper_bound(T_K.begin(), T_K.end(), T) - T_K.begin()));
  const std::size_t k = std::min(hi, T_K.size() - 1);
  const double w = (T - T_K[k - 1]) / (T_K[k] - T_K[k - 1]);
  return value[k - 1] + w * (value[k] - value[k - 1]);
}

MaterialLibrary MaterialLibrary::from_toml(std::string_view text, const std::string& source_name) {
  MaterialLibrary lib;
  lib.add_toml(text, source_name);
  return lib;
}

void MaterialLibrary::add_toml(std::string_view text, const std::string& source_name) {
  const toml::value root = detail::parse_toml(text, source_name);
  const TableView top(root, "", source_name);
  top.reject_unknown_keys({"solid", "gas", "liquid"});
  if (!top.has("solid") && !top.has("gas") && !top.has("liquid"))
    throw Error(source_name, "no [solid.NAME], [gas.NAME] or [liquid.NAME] tables");
  MaterialTables tables;
  if (const auto g = top.subtable("solid")) tables.solids = detail::read_solids(*g, false);
  if (const auto g = top.subtable("gas")) tables.gases = detail::read_gases(*g, false);
  if (const auto g = top.subtable("liquid")) tables.liquids = detail::read_liquids(*g, false);
  add(tables);
}

void MaterialLibrary::add(const MaterialTables& tables) {
  for (const auto& s : tables.solids) solids_[s.name] = s;
  for (const auto& g : tables.gases) gases_[g.name] = g;
  for (const auto& l : tables.liquids) liquids_[l.name] = l;
}

namespace detail {

namespace {

// A scene's own material names where each value comes from.
void check_sources(const TableView& t, const std::map<std::string, std::string>& sources) {
  for (const auto& [key, value] : t.table().as_table()) {
    if (key == "source" || key == "description" || key == "conductivity_T_K") continue;
    if (!sources.count(key))
      throw Error(t.place(key), "a scene's own material needs a source for every value: add " + key +
                                    " = \"...\" to [" + t.name() + ".source] (\"user\" will do)");
  }
}

template <class T, class Parse>
std::vector<T> read_group(const TableView& group, bool require_sources, Parse parse) {
  std::vector<T> out;
  for (const auto& [name, value] : group.table().as_table()) {
    if (!value.is_table() && require_sources) continue;  // a scene's [solid] also holds plain keys
    const auto t = group.subtable(name);
    out.push_back(parse(name, *t));
    if (require_sources) check_sources(*t, out.back().sources);
  }
  return out;
}

}  // namespace

std::vector<Solid> read_solids(const TableView& g, bool require_sources) {
  return read_group<Solid>(g, require_sources, parse_solid);
}
std::vector<Gas> read_gases(const TableView& g, bool require_sources) {
  return read_group<Gas>(g, require_sources, parse_gas);
}
std::vector<Liquid> read_liquids(const TableView& g, bool require_sources) {
  return read_group<Liquid>(g, require_sources, parse_liquid);
}

}  // namespace detail

const Solid& MaterialLibrary::solid(std::string_view name) const { return lookup(solids_, name, "solid"); }
const Gas& MaterialLibrary::gas(std::string_view name) const { return lookup(gases_, name, "gas"); }
const Liquid& MaterialLibrary::liquid(std::string_view name) const { return lookup(liquids_, name, "liquid"); }
bool MaterialLibrary::has_solid(std::string_view name) const { return solids_.find(name) != solids_.end(); }
bool MaterialLibrary::has_gas(std::string_view name) const { return gases_.find(name) != gases_.end(); }
std::vector<std::string> MaterialLibrary::solid_names() const { return names_of(solids_); }
std::vector<std::string> MaterialLibrary::gas_names() const { return names_of(gases_); }
std::vector<std::string> MaterialLibrary::liquid_names() const { return names_of(liquids_); }

}  // namespace tpdnet
