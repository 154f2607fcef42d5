// Helpers of the options schema's rows and the functions that make each section's rows (private to
// the scene layer): each keys_*.cpp holds one or a few sections, scene_keys.cpp joins them in order.
#pragma once

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene_key_table.hpp"
#include "solvers/solver_rule.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet::detail::keys {

inline constexpr double standard_gravity_m_per_s2 = 9.80665;
inline constexpr double max_t_end_s = 1e12;
inline constexpr double min_t_end_s = 1e-9;

// Reads an enumerated string key through `convert`; a bad name is reported at the key's place.
template <class Convert>
inline auto enum_key(const TableView& t, const std::string& key, Convert convert) -> decltype(convert("")) {
  const std::string s = t.required_string(key);
  try {
    return convert(s);
  } catch (const Error& e) {
    throw Error(t.place(key), e.what());
  }
}

PackingSource packing_source_from_string(std::string_view s);

PackingFormat packing_format_from_string(std::string_view s);

SolveMode solve_mode_from_string(std::string_view s);

// type_materials = { 1 = "ss304", 2 = "glass" }: atom types (positive integers) to solid names (checked
// against the library with the packing's other materials).
TypeMaterials parse_type_materials(const TableView& t, const std::string& key);

std::vector<double> number_array(const TableView& t, const std::string& key);

void in_range(const TableView& t, const std::string& key, double x, bool ok, const std::string& range);

inline SceneValue optional_number(const std::optional<double>& x) { return x ? SceneValue(*x) : SceneValue(); }
inline SceneValue optional_string(const std::optional<std::string>& x) { return x ? SceneValue(*x) : SceneValue(); }
inline bool is_dem(const Scene& s) { return s.packing.source == PackingSource::dem; }
inline bool is_lattice(const Scene& s) { return s.packing.source == PackingSource::lattice; }
inline bool is_file(const Scene& s) { return s.packing.source == PackingSource::file; }
inline bool is_bed2d(const Scene& s) { return is_dem(s) && s.packing.bed.generator == dem::Generator::bed2d; }
inline bool is_coaxial3d(const Scene& s) { return is_dem(s) && s.packing.bed.generator == dem::Generator::coaxial3d; }
inline bool is_periodic3d(const Scene& s) { return is_dem(s) && s.packing.bed.generator == dem::Generator::periodic3d; }
// Of a layer thickness or radius where 0 means "not given".
inline SceneValue given(double x) { return x > 0.0 ? SceneValue(x) : SceneValue(); }

// A [solid] property override of the scene's material.
void set_override(Scene& s, const std::string& key, double x);
SceneValue get_override(const Scene& s, std::string_view key);
void clear_override(Scene& s, std::string_view key);

// "auto | vargas2002 | ...": the registry's names, so that the key's allowed values cannot fall behind it.
std::string_view conduction_model_choices();

// Each section's rows, in the order the reader reads them.
std::vector<SceneKey> top_level_keys();
std::vector<SceneKey> packing_bed_keys();
std::vector<SceneKey> packing_file_keys();
std::vector<SceneKey> packing_dem_keys();
std::vector<SceneKey> dem_keys();
std::vector<SceneKey> solid_keys();
std::vector<SceneKey> conduction_keys();
std::vector<SceneKey> fluid_keys();
std::vector<SceneKey> boundary_keys();
std::vector<SceneKey> correlations_keys();
std::vector<SceneKey> solve_keys();

}  // namespace tpdnet::detail::keys
