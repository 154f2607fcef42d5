// The options schema: every plain scene key with its reader (the checks of its value alone) and its
// getter. Relations between keys are checked by parse_scene (keys given together) and validate_scene.
#include "tpdnet/scene/scene_keys.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

#include "scene/scene_key_table.hpp"
#include "solvers/solver_rule.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet {

namespace {

using detail::SceneKey;
using detail::TableView;

constexpr double standard_gravity_m_per_s2 = 9.80665;
constexpr double max_t_end_s = 1e12;
constexpr double min_t_end_s = 1e-9;

// Reads an enumerated string key through `convert`; a bad name is reported at the key's place.
template <class Convert>
auto enum_key(const TableView& t, const std::string& key, Convert convert) -> decltype(convert("")) {
  const std::string s = t.required_string(key);
  try {
    return convert(s);
  } catch (const Error& e) {
    throw Error(t.place(key), e.what());
  }
}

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

// type_materials = { 1 = "ss304", 2 = "glass" }: atom types (positive integers) to solid names (checked
// against the library with the packing's other materials).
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

SceneValue optional_number(const std::optional<double>& x) { return x ? SceneValue(*x) : SceneValue(); }
SceneValue optional_string(const std::optional<std::string>& x) { return x ? SceneValue(*x) : SceneValue(); }
bool is_dem(const Scene& s) { return s.packing.source == PackingSource::dem; }
bool is_lattice(const Scene& s) { return s.packing.source == PackingSource::lattice; }
bool is_file(const Scene& s) { return s.packing.source == PackingSource::file; }
bool is_bed2d(const Scene& s) { return is_dem(s) && s.packing.bed.generator == dem::Generator::bed2d; }
bool is_coaxial3d(const Scene& s) { return is_dem(s) && s.packing.bed.generator == dem::Generator::coaxial3d; }
// Of a layer thickness or radius where 0 means "not given".
SceneValue given(double x) { return x > 0.0 ? SceneValue(x) : SceneValue(); }

// A [solid] property override of the scene's material.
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

// "auto | vargas2002 | ...": the registry's names, so that the key's allowed values cannot fall behind it.
std::string_view conduction_model_choices() {
  static const std::string choices = [] {
    std::string out(auto_conduction_model);
    for (const auto& name : conduction_model_names()) out += " | " + name;
    return out;
  }();
  return choices;
}

std::vector<SceneKey> make_table() {
  using K = KeyType;
  using T = const TableView&;
  using N = const std::string&;
  return {
      {{"", "name", K::string, "", "the scene file's stem", "", "the scene's name in results"},
       [](T t, N k, Scene& s) { s.name = t.required_string(k); },
       [](const Scene& s) -> SceneValue { return s.name; }},

      // [packing]: source and format first (later keys' checks depend on them)
      {{"packing", "source", K::string, "", "lattice", "lattice | file | dem", "where the bed comes from"},
       [](T t, N k, Scene& s) { s.packing.source = enum_key(t, k, packing_source_from_string); },
       [](const Scene& s) -> SceneValue { return to_string(s.packing.source); }},
      {{"packing", "format", K::string, "", "csv", "csv | liggghts (or lammps)",
        "file: a packing CSV, or LIGGGHTS/LAMMPS dump custom (text or gzip)"},
       [](T t, N k, Scene& s) { s.packing.format = enum_key(t, k, packing_format_from_string); },
       [](const Scene& s) -> SceneValue {
         return is_file(s) ? SceneValue(to_string(s.packing.format)) : SceneValue();
       }},
      {{"packing", "generator", K::string, "", "required for dem", "bed2d | coaxial3d", "dem: the bed to settle"},
       [](T t, N k, Scene& s) { s.packing.bed.generator = enum_key(t, k, dem::generator_from_string); },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) ? SceneValue(to_string(s.packing.bed.generator)) : SceneValue();
       }},
      {{"packing", "lattice", K::string, "", "required for lattice", "sc | bcc | fcc | hex2d", "lattice: its kind"},
       [](T t, N k, Scene& s) { s.packing.lattice = enum_key(t, k, lattice_kind_from_string); },
       [](const Scene& s) -> SceneValue {
         return is_lattice(s) ? SceneValue(to_string(s.packing.lattice)) : SceneValue();
       }},
      {{"packing", "cells", K::integers, "", "required for lattice", "each in [1, 100000]",
        "sc: particles along x, y, z; bcc/fcc: cubic unit cells; hex2d: [per row, rows]"},
       [](T t, N k, Scene& s) {
         const auto cells = *t.integer_array(k);
         const std::size_t want = s.packing.lattice == LatticeKind::hex2d ? 2 : 3;
         if (cells.size() != want)
           throw Error(t.place(k), "expected " + std::to_string(want) + " integers for lattice \"" +
                                       to_string(s.packing.lattice) + "\", got " + std::to_string(cells.size()));
         std::array<int, 3> out{1, 1, 1};
         for (std::size_t d = 0; d < want; ++d) {
           if (cells[d] < 1 || cells[d] > 100000)
             throw Error(t.place(k), "each count must lie in [1, 100000], got " + std::to_string(cells[d]));
           out[d] = static_cast<int>(cells[d]);
         }
         s.packing.cells = out;
       },
       [](const Scene& s) -> SceneValue {
         if (!is_lattice(s)) return {};
         const auto& c = s.packing.cells;
         if (s.packing.lattice == LatticeKind::hex2d) return std::vector<long long>{c[0], c[1]};
         return std::vector<long long>{c[0], c[1], c[2]};
       }},
      {{"packing", "radius_m", K::number, "m", "lattice: required; dem: 3e-3", "> 0", "lattice and dem: sphere radius"},
       [](T t, N k, Scene& s) { s.packing.radius_m = s.packing.bed.radius_m = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue {
         return is_dem(s)       ? SceneValue(s.packing.bed.radius_m)
                : is_lattice(s) ? SceneValue(s.packing.radius_m)
                                : SceneValue();
       }},
      {{"packing", "spacing_m", K::number, "m", "2 radius_m", ">= 2 radius_m",
        "lattice: nearest-neighbour centre distance (above 2 radius_m the spheres do not touch)"},
       [](T t, N k, Scene& s) { s.packing.spacing_m = *t.positive_number(k); },
       [](const Scene& s) { return optional_number(s.packing.spacing_m); },
       [](Scene& s) { s.packing.spacing_m.reset(); }},
      {{"packing", "contact_force_N", K::number, "N", "lattice: required; file: from the contacts or overlaps", "> 0",
        "one normal force on every contact", true},
       [](T t, N k, Scene& s) { s.packing.contact_force_N = t.positive_number(k); },
       [](const Scene& s) { return optional_number(s.packing.contact_force_N); },
       [](Scene& s) { s.packing.contact_force_N.reset(); }},
      {{"packing", "contact_tolerance", K::number, "", "1e-6", ">= 0", "relative gap still counted as touching"},
       [](T t, N k, Scene& s) { s.packing.contact_tolerance = *t.non_negative_number(k); },
       [](const Scene& s) -> SceneValue { return s.packing.contact_tolerance; }},
      {{"packing", "renumber", K::boolean, "", "true", "true | false",
        "Morton-order the particles for locality (outputs keep input rows)"},
       [](T t, N k, Scene& s) { s.packing.renumber = t.required_boolean(k); },
       [](const Scene& s) -> SceneValue { return s.packing.renumber; }},
      {{"packing", "path", K::string, "", "required for file", "a file (relative to the scene file)",
        "file: the packing CSV or atom dump"},
       [](T t, N k, Scene& s) { s.packing.path = t.required_string(k); },
       [](const Scene& s) -> SceneValue { return is_file(s) ? SceneValue(s.packing.path.string()) : SceneValue(); }},
      {{"packing", "contacts", K::string, "", "none (contacts searched)", "a file (relative to the scene file)",
        "file: i,j,force_N CSV, or a pair dump (compute pair/gran/local)"},
       [](T t, N k, Scene& s) { s.packing.contacts_path = t.required_string(k); },
       [](const Scene& s) -> SceneValue {
         return s.packing.contacts_path ? SceneValue(s.packing.contacts_path->string()) : SceneValue();
       },
       [](Scene& s) { s.packing.contacts_path.reset(); }},
      {{"packing", "pair_id_columns", K::integers, "", "by the column count (12: [7, 8]; 25: [13, 14])",
        "two 1-based columns", "liggghts: the pair dump's particle id columns"},
       [](T t, N k, Scene& s) {
         const auto ids = *t.integer_array(k);
         if (ids.size() != 2 || ids[0] < 1 || ids[1] < 1 || ids[0] > 100000 || ids[1] > 100000)
           throw Error(t.place(k), "expected two column numbers (1-based)");
         PairDumpColumns c = s.packing.pair_columns.value_or(PairDumpColumns{});
         c.id1 = static_cast<int>(ids[0]), c.id2 = static_cast<int>(ids[1]);
         s.packing.pair_columns = c;
       },
       [](const Scene& s) -> SceneValue {
         if (!s.packing.pair_columns) return {};
         return std::vector<long long>{s.packing.pair_columns->id1, s.packing.pair_columns->id2};
       },
       [](Scene& s) { s.packing.pair_columns.reset(); }},
      {{"packing", "pair_force_columns", K::integers, "", "by the column count (12: [10, 11, 12]; 25: [16, 17, 18])",
        "one (normal force) or three (vector) 1-based columns", "liggghts: the pair dump's force columns"},
       [](T t, N k, Scene& s) {
         const auto f = *t.integer_array(k);
         if ((f.size() != 1 && f.size() != 3) ||
             std::any_of(f.begin(), f.end(), [](long long c) { return c < 1 || c > 100000; }))
           throw Error(t.place(k), "expected one column (normal force) or three (force vector)");
         PairDumpColumns c = s.packing.pair_columns.value_or(PairDumpColumns{});
         c.force.assign(f.begin(), f.end());
         s.packing.pair_columns = c;
       },
       [](const Scene& s) -> SceneValue {
         if (!s.packing.pair_columns) return {};
         return std::vector<long long>(s.packing.pair_columns->force.begin(), s.packing.pair_columns->force.end());
       },
       [](Scene& s) { s.packing.pair_columns.reset(); }},
      {{"packing", "timestep", K::integer, "", "the atom dump's last", ">= 0", "liggghts: the snapshot to read"},
       [](T t, N k, Scene& s) { s.packing.timestep = t.integer(k, 0, std::numeric_limits<long long>::max()); },
       [](const Scene& s) -> SceneValue { return s.packing.timestep ? SceneValue(*s.packing.timestep) : SceneValue(); },
       [](Scene& s) { s.packing.timestep.reset(); }},
      {{"packing", "type_materials", K::table, "", "all [solid] material", "{ TYPE = \"SOLID\", ... }",
        "liggghts: the solid of each atom type"},
       [](T t, N k, Scene& s) { s.packing.type_materials = parse_type_materials(t, k); },
       [](const Scene& s) -> SceneValue {
         if (s.packing.type_materials.empty()) return {};
         std::map<std::string, std::string> out;
         for (const auto& [type, name] : s.packing.type_materials) out[std::to_string(type)] = name;
         return out;
       },
       [](Scene& s) { s.packing.type_materials.clear(); }},
      {{"packing", "dem_youngs_modulus_Pa", K::number, "Pa", "the solid's", "> 0",
        "file without forces: the modulus the DEM made the overlaps with"},
       [](T t, N k, Scene& s) { s.packing.dem_youngs_modulus_Pa = t.positive_number(k); },
       [](const Scene& s) { return optional_number(s.packing.dem_youngs_modulus_Pa); },
       [](Scene& s) { s.packing.dem_youngs_modulus_Pa.reset(); }},
      {{"packing", "dem_poisson_ratio", K::number, "", "the solid's", "[0, 0.5)",
        "with dem_youngs_modulus_Pa: the DEM's Poisson ratio"},
       [](T t, N k, Scene& s) {
         const double nu = *t.number(k);
         in_range(t, k, nu, nu >= 0.0 && nu < 0.5, "[0, 0.5)");
         s.packing.dem_poisson_ratio = nu;
       },
       [](const Scene& s) { return optional_number(s.packing.dem_poisson_ratio); },
       [](Scene& s) { s.packing.dem_poisson_ratio.reset(); }},
      {{"packing", "seed", K::integer, "", "1", ">= 0", "dem: random seed of the starting placement"},
       [](T t, N k, Scene& s) {
         s.packing.bed.seed = static_cast<std::uint64_t>(*t.integer(k, 0, std::numeric_limits<long long>::max()));
       },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) ? SceneValue(static_cast<long long>(s.packing.bed.seed)) : SceneValue();
       }},
      {{"packing", "load_kg", K::number, "kg", "required for dem", "> 0", "dem: the piston load (times 9.80665 m/s2)"},
       [](T t, N k, Scene& s) { s.packing.bed.load_N = *t.positive_number(k) * standard_gravity_m_per_s2; },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) ? SceneValue(s.packing.bed.load_N / standard_gravity_m_per_s2) : SceneValue();
       }},
      {{"packing", "per_row", K::integer, "", "32", "[2, 100000]", "bed2d: spheres per row of the start"},
       [](T t, N k, Scene& s) { s.packing.bed.per_row = static_cast<int>(*t.integer(k, 2, 100000)); },
       [](const Scene& s) -> SceneValue {
         return is_bed2d(s) ? SceneValue(static_cast<long long>(s.packing.bed.per_row)) : SceneValue();
       }},
      {{"packing", "rows", K::integer, "", "36", "[2, 100000]", "bed2d: rows of the start"},
       [](T t, N k, Scene& s) { s.packing.bed.rows = static_cast<int>(*t.integer(k, 2, 100000)); },
       [](const Scene& s) -> SceneValue {
         return is_bed2d(s) ? SceneValue(static_cast<long long>(s.packing.bed.rows)) : SceneValue();
       }},
      {{"packing", "removal_fraction", K::number, "", "0.05", ">= 0", "bed2d: removed at random before settling"},
       [](T t, N k, Scene& s) { s.packing.bed.removal_fraction = *t.non_negative_number(k); },
       [](const Scene& s) -> SceneValue {
         return is_bed2d(s) ? SceneValue(s.packing.bed.removal_fraction) : SceneValue();
       }},
      {{"packing", "direction", K::string, "", "parallel", "parallel | perpendicular",
        "bed2d: the load's direction to the heat flow"},
       [](T t, N k, Scene& s) { s.packing.bed.direction = enum_key(t, k, dem::load_direction_from_string); },
       [](const Scene& s) -> SceneValue {
         return is_bed2d(s) ? SceneValue(to_string(s.packing.bed.direction)) : SceneValue();
       }},
      {{"packing", "particles", K::integer, "", "10000", "[10, 10000000]", "coaxial3d: spheres"},
       [](T t, N k, Scene& s) { s.packing.bed.particles = static_cast<int>(*t.integer(k, 10, 10000000)); },
       [](const Scene& s) -> SceneValue {
         return is_coaxial3d(s) ? SceneValue(static_cast<long long>(s.packing.bed.particles)) : SceneValue();
       }},
      {{"packing", "cylinder_radius_m", K::number, "m", "22 radius_m (11 diameters)", "(3, 1e4] radius_m",
        "coaxial3d: the container"},
       [](T t, N k, Scene& s) { s.packing.bed.cylinder_radius_m = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue {
         return is_coaxial3d(s) ? SceneValue(s.packing.bed.cylinder_radius_m) : SceneValue();
       }},
      {{"packing", "initial_fraction", K::number, "", "0.32", "> 0", "coaxial3d: solid fraction of the random start"},
       [](T t, N k, Scene& s) { s.packing.bed.initial_fraction = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue {
         return is_coaxial3d(s) ? SceneValue(s.packing.bed.initial_fraction) : SceneValue();
       }},

      // [dem]: the settling's numerics (source = "dem" only)
      {{"dem", "restitution", K::number, "", "0.5", "> 0", "coefficient of restitution"},
       [](T t, N k, Scene& s) { s.packing.dem.restitution = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue { return is_dem(s) ? SceneValue(s.packing.dem.restitution) : SceneValue(); }},
      {{"dem", "modulus_scale", K::number, "", "from target_overlap_ratio", "(0, 1]",
        "softening of the modulus for the dynamics"},
       [](T t, N k, Scene& s) {
         const double x = *t.positive_number(k);
         if (x > 1.0) throw Error(t.place(k), "must lie in (0, 1] (a softening), got " + TableView::format(x));
         s.packing.dem.modulus_scale = x;
       },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) && s.packing.dem.modulus_scale > 0.0 ? SceneValue(s.packing.dem.modulus_scale) : SceneValue();
       },
       [](Scene& s) { s.packing.dem.modulus_scale = 0.0; }},
      {{"dem", "target_overlap_ratio", K::number, "", "2e-3", "> 0", "overlap / radius at the typical force"},
       [](T t, N k, Scene& s) { s.packing.dem.target_overlap_ratio = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) ? SceneValue(s.packing.dem.target_overlap_ratio) : SceneValue();
       }},
      {{"dem", "local_damping", K::number, "", "0.3", "[0, 1)", "local (Cundall) damping while settling"},
       [](T t, N k, Scene& s) {
         const double x = *t.non_negative_number(k);
         if (x >= 1.0) throw Error(t.place(k), "must lie in [0, 1)");
         s.packing.dem.local_damping = x;
       },
       [](const Scene& s) -> SceneValue { return is_dem(s) ? SceneValue(s.packing.dem.local_damping) : SceneValue(); }},
      {{"dem", "relax_local_damping", K::number, "", "0.7", "[0, 1)", "local damping once compacted"},
       [](T t, N k, Scene& s) {
         const double x = *t.non_negative_number(k);
         if (x >= 1.0) throw Error(t.place(k), "must lie in [0, 1)");
         s.packing.dem.relax_local_damping = x;
       },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) ? SceneValue(s.packing.dem.relax_local_damping) : SceneValue();
       }},
      {{"dem", "viscous_decay_steps", K::number, "", "10000", ">= 0", "steps over which viscous damping decays"},
       [](T t, N k, Scene& s) { s.packing.dem.viscous_decay_steps = *t.non_negative_number(k); },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) ? SceneValue(s.packing.dem.viscous_decay_steps) : SceneValue();
       }},
      {{"dem", "rattler_decay_steps", K::number, "", "2000", ">= 0", "steps over which rattlers are damped"},
       [](T t, N k, Scene& s) { s.packing.dem.rattler_decay_steps = *t.non_negative_number(k); },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) ? SceneValue(s.packing.dem.rattler_decay_steps) : SceneValue();
       }},
      {{"dem", "time_step_s", K::number, "s", "automatic", "> 0", "DEM time step"},
       [](T t, N k, Scene& s) { s.packing.dem.time_step_s = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) && s.packing.dem.time_step_s > 0.0 ? SceneValue(s.packing.dem.time_step_s) : SceneValue();
       },
       [](Scene& s) { s.packing.dem.time_step_s = 0.0; }},
      {{"dem", "kinetic_ratio", K::number, "", "1e-7", "> 0", "stop: kinetic energy ratio"},
       [](T t, N k, Scene& s) { s.packing.dem.stop.kinetic_ratio = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) ? SceneValue(s.packing.dem.stop.kinetic_ratio) : SceneValue();
       }},
      {{"dem", "force_ratio", K::number, "", "1e-3", "> 0", "stop: unbalanced force ratio"},
       [](T t, N k, Scene& s) { s.packing.dem.stop.force_ratio = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) ? SceneValue(s.packing.dem.stop.force_ratio) : SceneValue();
       }},
      {{"dem", "load_ratio", K::number, "", "0.01", "> 0", "stop: load balance ratio"},
       [](T t, N k, Scene& s) { s.packing.dem.stop.load_ratio = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) ? SceneValue(s.packing.dem.stop.load_ratio) : SceneValue();
       }},
      {{"dem", "max_steps", K::integer, "", "the settler's limit", "[1, 1e12]", "stop: step limit"},
       [](T t, N k, Scene& s) { s.packing.dem.stop.max_steps = *t.integer(k, 1, 1'000'000'000'000LL); },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) ? SceneValue(static_cast<long long>(s.packing.dem.stop.max_steps)) : SceneValue();
       }},
      {{"dem", "gravity_m_per_s2", K::numbers, "m/s2", "[0, 0, 0]", "three numbers",
        "gravity (off: the seed's beds are horizontal)"},
       [](T t, N k, Scene& s) {
         const auto g = number_array(t, k);
         if (g.size() != 3) throw Error(t.place(k), "expected three numbers [gx, gy, gz] in m/s2");
         for (std::size_t d = 0; d < 3; ++d) s.packing.dem.gravity_m_per_s2[d] = g[d];
       },
       [](const Scene& s) -> SceneValue {
         if (!is_dem(s)) return {};
         const auto& g = s.packing.dem.gravity_m_per_s2;
         return std::vector<double>{g[0], g[1], g[2]};
       }},
      {{"dem", "target_porosity", K::number, "", "none (the solid's friction)", "(0, 1)",
        "coaxial3d: settle to this core porosity by the friction"},
       [](T t, N k, Scene& s) {
         const double x = *t.positive_number(k);
         if (!(x < 1.0)) throw Error(t.place(k), "must lie in (0, 1)");
         s.packing.dem.target_porosity = x;
       },
       [](const Scene& s) { return is_dem(s) ? optional_number(s.packing.dem.target_porosity) : SceneValue(); },
       [](Scene& s) { s.packing.dem.target_porosity.reset(); }},
      {{"dem", "target_porosity_tolerance", K::number, "", "0.01", "[0.001, 0.05]", "of target_porosity"},
       [](T t, N k, Scene& s) {
         const double x = *t.positive_number(k);
         if (!(x >= 1e-3 && x <= 0.05)) throw Error(t.place(k), "must lie in [0.001, 0.05]");
         s.packing.dem.target_porosity_tolerance = x;
       },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) ? SceneValue(s.packing.dem.target_porosity_tolerance) : SceneValue();
       }},

      // [solid]
      {{"solid", "material", K::string, "", "ss304", "a solid of data/materials.toml or a [solid.NAME]",
        "particles without a material column"},
       [](T t, N k, Scene& s) { s.material = t.required_string(k); },
       [](const Scene& s) -> SceneValue { return s.material; }},
      {{"solid", "hertz_radius", K::string, "", "textbook", "textbook | geometric-mean",
        "R* = r_i r_j / (r_i + r_j), or sqrt(r_i r_j) (the seed's wording)"},
       [](T t, N k, Scene& s) { s.models.hertz_radius = enum_key(t, k, hertz_radius_from_string); },
       [](const Scene& s) -> SceneValue { return to_string(s.models.hertz_radius); }},
      {{"solid", "density_kg_per_m3", K::number, "kg/m3", "the material's", "> 0", "override of the material"},
       [](T t, N k, Scene& s) { set_override(s, k, *t.positive_number(k)); },
       [](const Scene& s) { return get_override(s, "density_kg_per_m3"); },
       [](Scene& s) { clear_override(s, "density_kg_per_m3"); }},
      {{"solid", "poisson_ratio", K::number, "", "the material's", "(-1, 0.5)", "override of the material"},
       [](T t, N k, Scene& s) {
         const double x = *t.number(k);
         in_range(t, k, x, x > -1.0 && x < 0.5, "(-1, 0.5)");
         set_override(s, k, x);
       },
       [](const Scene& s) { return get_override(s, "poisson_ratio"); },
       [](Scene& s) { clear_override(s, "poisson_ratio"); }},
      {{"solid", "youngs_modulus_Pa", K::number, "Pa", "the material's", "> 0", "override of the material"},
       [](T t, N k, Scene& s) { set_override(s, k, *t.positive_number(k)); },
       [](const Scene& s) { return get_override(s, "youngs_modulus_Pa"); },
       [](Scene& s) { clear_override(s, "youngs_modulus_Pa"); }},
      {{"solid", "conductivity_W_per_mK", K::number, "W/(m K)", "the material's", "[1e-6, 1e10]",
        "override of the material"},
       [](T t, N k, Scene& s) {
         // Aerogels conduct 0.01 W/(m K), diamond 2000: beyond these limits the contact and Biot terms
         // leave double precision (k = 1e-300 made max_biot infinite).
         const double x = *t.positive_number(k);
         in_range(t, k, x, x >= 1e-6 && x <= 1e10, "[1e-6, 1e10] W/(m K)");
         set_override(s, k, x);
       },
       [](const Scene& s) { return get_override(s, "conductivity_W_per_mK"); },
       [](Scene& s) { clear_override(s, "conductivity_W_per_mK"); }},
      {{"solid", "heat_capacity_J_per_kgK", K::number, "J/(kg K)", "the material's", "> 0", "override of the material"},
       [](T t, N k, Scene& s) { set_override(s, k, *t.positive_number(k)); },
       [](const Scene& s) { return get_override(s, "heat_capacity_J_per_kgK"); },
       [](Scene& s) { clear_override(s, "heat_capacity_J_per_kgK"); }},
      {{"solid", "friction_coefficient", K::number, "", "the material's", ">= 0", "override of the material"},
       [](T t, N k, Scene& s) { set_override(s, k, *t.non_negative_number(k)); },
       [](const Scene& s) { return get_override(s, "friction_coefficient"); },
       [](Scene& s) { clear_override(s, "friction_coefficient"); }},

      // [conduction]: the model first (it sets the interior's default)
      {{"conduction", "model", K::string, "", "auto", conduction_model_choices(),
        "the conduction model (tpdnet models lists them; auto: radical_face on 3-D beds, vargas2002 on beds one "
        "particle deep); sets interior to the model's default"},
       [](T t, N k, Scene& s) {
         const std::string name = t.required_string(k);
         if (name == auto_conduction_model) {  // both models it stands for have no interior of their own
           s.models.conduction = name;
           s.models.interior = InteriorModel::none;
           return;
         }
         try {
           const auto model = make_conduction_model(name);
           s.models.conduction = model->info().name;
           s.models.interior = model->info().default_interior;
         } catch (const Error& e) {
           throw Error(t.place(k), e.what());
         }
       },
       [](const Scene& s) -> SceneValue { return s.models.conduction; }},
      {{"conduction", "interior", K::string, "", "the model's", "none | cylinder",
        "the particle's own resistance in series"},
       [](T t, N k, Scene& s) { s.models.interior = enum_key(t, k, interior_model_from_string); },
       [](const Scene& s) -> SceneValue { return to_string(s.models.interior); }},
      {{"conduction", "face_factor_base", K::number, "", "the calibrated table", "> 0",
        "radical_face: its spreading factor's C0 held at every k_s/k_f (with face_factor_outside)"},
       [](T t, N k, Scene& s) { s.models.face_factor_base = t.positive_number(k); },
       [](const Scene& s) { return optional_number(s.models.face_factor_base); },
       [](Scene& s) { s.models.face_factor_base.reset(); }},
      {{"conduction", "face_factor_outside", K::number, "", "the calibrated table", ">= 0",
        "radical_face: its C1 (per share of the face outside the shadows), with face_factor_base"},
       [](T t, N k, Scene& s) { s.models.face_factor_outside = t.non_negative_number(k); },
       [](const Scene& s) { return optional_number(s.models.face_factor_outside); },
       [](Scene& s) { s.models.face_factor_outside.reset(); }},

      // [fluid]: the gas before its pressure
      {{"fluid", "gas", K::string, "", "vacuum", "vacuum | a gas of data/fluids.toml or a [gas.NAME]",
        "the stagnant gas (vacuum drops the pressure)"},
       [](T t, N k, Scene& s) {
         s.fluid.gas = t.required_string(k);
         if (s.fluid.gas == "vacuum") s.fluid.pressure_Pa = 0.0;
       },
       [](const Scene& s) -> SceneValue { return s.fluid.gas; }},
      {{"fluid", "pressure_Pa", K::number, "Pa", "required with a gas", ">= 0 (0: vacuum)", "gas pressure", true},
       [](T t, N k, Scene& s) {
         const double p = *t.non_negative_number(k);
         if (s.fluid.gas == "vacuum" && p > 0.0)
           throw Error(t.place(k), "gas = \"vacuum\" has no pressure; name a gas or drop pressure_Pa");
         s.fluid.pressure_Pa = p;
       },
       [](const Scene& s) -> SceneValue { return s.fluid.pressure_Pa; }},
      {{"fluid", "temperature_K", K::number, "K", "(hot_K + cold_K) / 2", "> 0", "fluid properties at this T", true},
       [](T t, N k, Scene& s) { s.fluid.temperature_K = t.positive_number(k); },
       [](const Scene& s) -> SceneValue { return s.fluid_temperature_K(); },
       [](Scene& s) { s.fluid.temperature_K.reset(); }},
      {{"fluid", "accommodation", K::number, "", "the gas's", "(0, 1]", "thermal accommodation (both surfaces)", true},
       [](T t, N k, Scene& s) { s.fluid.accommodation = t.positive_number(k); },
       [](const Scene& s) { return optional_number(s.fluid.accommodation); },
       [](Scene& s) { s.fluid.accommodation.reset(); }},
      {{"fluid", "kennard", K::string, "", "kennard", "kennard | as-printed",
        "jump distance with 2 gamma/(gamma+1), or the seed's printed gamma/(gamma+1)"},
       [](T t, N k, Scene& s) { s.models.kennard = enum_key(t, k, kennard_form_from_string); },
       [](const Scene& s) -> SceneValue { return to_string(s.models.kennard); }},
      {{"fluid", "liquid", K::string, "", "none (a dry bed)", "a liquid of data/fluids.toml or a [liquid.NAME]",
        "liquid bridges at the contacts"},
       [](T t, N k, Scene& s) { s.fluid.liquid = t.required_string(k); },
       [](const Scene& s) { return optional_string(s.fluid.liquid); },
       [](Scene& s) { s.fluid.liquid.reset(); }},
      {{"fluid", "saturation", K::number, "", "none", "(0, 1]", "liquid volume / pore volume", true},
       [](T t, N k, Scene& s) { s.fluid.saturation = t.number(k); },
       [](const Scene& s) { return optional_number(s.fluid.saturation); },
       [](Scene& s) { s.fluid.saturation.reset(); }},
      {{"fluid", "filling_angle_deg", K::number, "deg", "none", "(0, max_filling_angle_deg]",
        "the bridges' half-angle (instead of saturation)", true},
       [](T t, N k, Scene& s) { s.fluid.filling_angle_deg = t.number(k); },
       [](const Scene& s) { return optional_number(s.fluid.filling_angle_deg); },
       [](Scene& s) { s.fluid.filling_angle_deg.reset(); }},
      {{"fluid", "max_filling_angle_deg", K::number, "deg", "45", "(0, 90)",
        "pendular limit: larger angles are refused"},
       [](T t, N k, Scene& s) { s.fluid.max_filling_angle_deg = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue { return s.fluid.max_filling_angle_deg; }},

      // [boundary]
      {{"boundary", "kind", K::string, "", "slab", "slab | coaxial | periodic",
        "the hot and cold sets' geometry (periodic: a sc/bcc/fcc lattice's cells under a mean gradient along axis)"},
       [](T t, N k, Scene& s) { s.boundary.kind = enum_key(t, k, boundary_kind_from_string); },
       [](const Scene& s) -> SceneValue { return to_string(s.boundary.kind); }},
      {{"boundary", "axis", K::string, "", "z", "x | y | z", "heat flows along +axis (hot at the low end)"},
       [](T t, N k, Scene& s) { s.boundary.axis = enum_key(t, k, axis_from_string); },
       [](const Scene& s) -> SceneValue { return std::string(1, "xyz"[s.boundary.axis]); }},
      {{"boundary", "hot_K", K::number, "K", "310", "> 0, above cold_K", "temperature of the hot set", true},
       [](T t, N k, Scene& s) { s.boundary.hot_K = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue { return s.boundary.hot_K; }},
      {{"boundary", "cold_K", K::number, "K", "300", "> 0", "temperature of the cold set", true},
       [](T t, N k, Scene& s) { s.boundary.cold_K = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue { return s.boundary.cold_K; }},
      {{"boundary", "R1_m", K::number, "m", "required for coaxial", "> 0", "coaxial: hot for r < R1_m"},
       [](T t, N k, Scene& s) { s.boundary.R1_m = *t.positive_number(k); },
       [](const Scene& s) { return given(s.boundary.R1_m); },
       [](Scene& s) { s.boundary.R1_m = 0.0; }},
      {{"boundary", "R2_m", K::number, "m", "required for coaxial", "> R1_m", "coaxial: cold for r > R2_m"},
       [](T t, N k, Scene& s) { s.boundary.R2_m = *t.positive_number(k); },
       [](const Scene& s) { return given(s.boundary.R2_m); },
       [](Scene& s) { s.boundary.R2_m = 0.0; }},
      {{"boundary", "layer_tolerance_m", K::number, "m", "half the mean radius (surface rule: one mean diameter)",
        "> 0", "slab: centres this close to the end centre are hot/cold"},
       [](T t, N k, Scene& s) { s.boundary.layer_tolerance_m = *t.positive_number(k); },
       [](const Scene& s) { return given(s.boundary.layer_tolerance_m); },
       [](Scene& s) { s.boundary.layer_tolerance_m = 0.0; }},
      {{"boundary", "hot_layer_m", K::number, "m", "layer_tolerance_m", "> 0", "slab: the hot side's layer"},
       [](T t, N k, Scene& s) { s.boundary.hot_layer_m = *t.positive_number(k); },
       [](const Scene& s) { return given(s.boundary.hot_layer_m); },
       [](Scene& s) { s.boundary.hot_layer_m = 0.0; }},
      {{"boundary", "cold_layer_m", K::number, "m", "layer_tolerance_m", "> 0", "slab: the cold side's layer"},
       [](T t, N k, Scene& s) { s.boundary.cold_layer_m = *t.positive_number(k); },
       [](const Scene& s) { return given(s.boundary.cold_layer_m); },
       [](Scene& s) { s.boundary.cold_layer_m = 0.0; }},
      {{"boundary", "layer_rule", K::string, "", "auto", "auto | plane | surface",
        "slab: layers from the bed's end centre or each column's"},
       [](T t, N k, Scene& s) { s.boundary.layer_rule = enum_key(t, k, layer_rule_from_string); },
       [](const Scene& s) -> SceneValue { return to_string(s.boundary.layer_rule); }},
      {{"boundary", "normalize", K::boolean, "", "false", "true | false",
        "also k_eff divided by what a uniform medium gives between the same sets (3-D beds)"},
       [](T t, N k, Scene& s) { s.boundary.normalize = t.required_boolean(k); },
       [](const Scene& s) -> SceneValue { return s.boundary.normalize; }},

      // [correlations]
      {{"correlations", "zbs_shape_factor", K::number, "", "1.25", "> 0", "ZBS C_f (spheres)"},
       [](T t, N k, Scene& s) { s.correlations.zbs_shape_factor = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue { return s.correlations.zbs_shape_factor; }},
      {{"correlations", "zbs_flattening", K::number, "", "0.0077", ">= 0", "ZBS flattening coefficient"},
       [](T t, N k, Scene& s) { s.correlations.zbs_flattening = *t.non_negative_number(k); },
       [](const Scene& s) -> SceneValue { return s.correlations.zbs_flattening; }},
      {{"correlations", "masamune_alpha", K::number, "", "none", ">= 0", "Masamune-Smith (with masamune_film_ratio)"},
       [](T t, N k, Scene& s) { s.correlations.masamune_alpha = t.non_negative_number(k); },
       [](const Scene& s) { return optional_number(s.correlations.masamune_alpha); },
       [](Scene& s) { s.correlations.masamune_alpha.reset(); }},
      {{"correlations", "masamune_film_ratio", K::number, "", "none", ">= 0", "Masamune-Smith (with masamune_alpha)"},
       [](T t, N k, Scene& s) { s.correlations.masamune_film_ratio = t.non_negative_number(k); },
       [](const Scene& s) { return optional_number(s.correlations.masamune_film_ratio); },
       [](Scene& s) { s.correlations.masamune_film_ratio.reset(); }},

      // [solve]
      {{"solve", "mode", K::string, "", "steady", "steady | transient | explicit",
        "steady solve, CVODE BDF, or the seed's explicit update"},
       [](T t, N k, Scene& s) { s.solve.mode = enum_key(t, k, solve_mode_from_string); },
       [](const Scene& s) -> SceneValue { return to_string(s.solve.mode); }},
      {{"solve", "solver", K::string, "", "auto", "auto | cholmod | amg | pcg-ic", "steady back end (auto: by rule)"},
       [](T t, N k, Scene& s) {
         const std::string name = t.required_string(k);
         if (const std::string why = unknown_steady_solver(name); !why.empty()) throw Error(t.place(k), why);
         s.solve.solver = name;
       },
       [](const Scene& s) -> SceneValue { return s.solve.solver; }},
      {{"solve", "amg_tolerance", K::number, "", "1e-12", "[1e-15, 1e-8]", "amg and pcg-ic relative residual"},
       [](T t, N k, Scene& s) {
         const double tol = *t.positive_number(k);
         if (tol < 1e-15)
           throw Error(t.place(k),
                       "must be at least 1e-15 (double precision cannot reach a smaller relative "
                       "residual), got " +
                           TableView::format(tol));
         if (tol > 1e-8)
           throw Error(t.place(k),
                       "must not exceed 1e-8 (a relative residual; looser ones leave the energy balance above "
                       "1e-6, which is a failed solve), got " +
                           TableView::format(tol));
         s.solve.amg_tolerance = tol;
       },
       [](const Scene& s) -> SceneValue { return s.solve.amg_tolerance; }},
      {{"solve", "amg_max_iterations", K::integer, "", "1000", "[1, 1000000]", "amg and pcg-ic iteration limit"},
       [](T t, N k, Scene& s) { s.solve.amg_max_iterations = static_cast<int>(*t.integer(k, 1, 1000000)); },
       [](const Scene& s) -> SceneValue { return static_cast<long long>(s.solve.amg_max_iterations); }},
      {{"solve", "ordering", K::string, "", "rcm", "rcm | natural", "free-node numbering"},
       [](T t, N k, Scene& s) { s.solve.ordering = enum_key(t, k, free_ordering_from_string); },
       [](const Scene& s) -> SceneValue { return to_string(s.solve.ordering); }},
      {{"solve", "rtol", K::number, "", "1e-6", "[1e-15, 1e-2]", "transient: CVODE relative tolerance"},
       [](T t, N k, Scene& s) {
         const double x = *t.positive_number(k);
         if (!(x >= 1e-15 && x <= 1e-2))
           throw Error(t.place(k),
                       "must lie in [1e-15, 1e-2] (a relative tolerance; looser ones let BDF leave the boundary "
                       "temperatures' range), got " +
                           TableView::format(x));
         s.solve.rtol = x;
       },
       [](const Scene& s) -> SceneValue { return s.solve.rtol; }},
      {{"solve", "atol", K::number, "K", "1e-6", "[1e-12, 0.01] (hot_K - cold_K)",
        "transient: CVODE absolute tolerance"},
       [](T t, N k, Scene& s) { s.solve.atol_K = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue { return s.solve.atol_K; }},
      {{"solve", "t_end_s", K::number, "s", "required unless until_steady (then 2 ln(1/steady_tol) E/Q)",
        "[1e-9, 1e12]",
        "transient and explicit: stop time (with until_steady: the limit; left out, both modes take 2 ln(1/steady_tol) "
        "times the bed's filling time E/Q and report it as t_limit_s)"},
       [](T t, N k, Scene& s) {
         const double x = *t.positive_number(k);
         if (!(x <= max_t_end_s))
           throw Error(t.place(k), "must not exceed 1e12 s (about 32 000 years), got " + TableView::format(x));
         if (!(x >= min_t_end_s))
           throw Error(t.place(k), "must be at least 1e-9 s (CVODE's first step cannot be resolved below it), got " +
                                       TableView::format(x));
         s.solve.t_end_s = x;
       },
       [](const Scene& s) { return given(s.solve.t_end_s); },
       [](Scene& s) { s.solve.t_end_s = 0.0; }},
      {{"solve", "until_steady", K::boolean, "", "false", "true | false",
        "stop when the hot and cold heat flows agree and stop changing"},
       [](T t, N k, Scene& s) { s.solve.until_steady = t.required_boolean(k); },
       [](const Scene& s) -> SceneValue { return s.solve.until_steady; }},
      {{"solve", "steady_tol", K::number, "", "1e-4", "> 0", "of until_steady"},
       [](T t, N k, Scene& s) { s.solve.steady_tol = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue { return s.solve.steady_tol; }},
      {{"solve", "output_times_s", K::numbers, "s", "[]", "each >= 0", "temperature snapshots"},
       [](T t, N k, Scene& s) {
         auto times = number_array(t, k);
         for (double x : times)
           if (!(x >= 0.0)) throw Error(t.place(k), "times must be finite and >= 0");
         std::sort(times.begin(), times.end());
         s.solve.output_times_s = times;
       },
       [](const Scene& s) -> SceneValue { return s.solve.output_times_s; }},
      {{"solve", "initial_K", K::number, "K", "cold_K", "> 0", "uniform initial temperature"},
       [](T t, N k, Scene& s) { s.solve.initial_K = t.positive_number(k); },
       [](const Scene& s) -> SceneValue { return s.solve.initial_K.value_or(s.boundary.cold_K); },
       [](Scene& s) { s.solve.initial_K.reset(); }},
      {{"solve", "dt_s", K::number, "s", "0.9 of the stability bound", "> 0 (above the bound: refused)",
        "explicit: the time step"},
       [](T t, N k, Scene& s) { s.solve.dt_s = t.positive_number(k); },
       [](const Scene& s) { return optional_number(s.solve.dt_s); },
       [](Scene& s) { s.solve.dt_s.reset(); }},
      {{"solve", "explicit_form", K::string, "", "exponential", "exponential | linear",
        "explicit: the seed's eq. 5, or forward Euler"},
       [](T t, N k, Scene& s) { s.solve.explicit_form = enum_key(t, k, explicit_form_from_string); },
       [](const Scene& s) -> SceneValue { return to_string(s.solve.explicit_form); }},
      {{"solve", "linear_solver", K::string, "", "auto", "auto | klu | gmres-cholmod | gmres-amg",
        "transient: CVODE's linear solver"},
       [](T t, N k, Scene& s) { s.solve.linear_solver = enum_key(t, k, transient_linear_solver_from_string); },
       [](const Scene& s) -> SceneValue { return to_string(s.solve.linear_solver); }},
      {{"solve", "max_steps", K::integer, "", "20000000", "[1, 1e12]", "transient and explicit: step limit"},
       [](T t, N k, Scene& s) { s.solve.max_steps = static_cast<long>(*t.integer(k, 1, 1'000'000'000'000LL)); },
       [](const Scene& s) -> SceneValue { return static_cast<long long>(s.solve.max_steps); }},
      {{"solve", "probes", K::integers, "", "[]", "particle rows >= 0", "particles whose temperature is recorded"},
       [](T t, N k, Scene& s) {
         std::vector<int> probes;
         const std::vector<long long> rows = *t.integer_array(k);
         for (long long i : rows) {
           if (i < 0 || i > 2147483647LL) throw Error(t.place(k), "particle indices must be >= 0");
           probes.push_back(static_cast<int>(i));
         }
         s.solve.probes = probes;
       },
       [](const Scene& s) -> SceneValue {
         return std::vector<long long>(s.solve.probes.begin(), s.solve.probes.end());
       }},
  };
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
