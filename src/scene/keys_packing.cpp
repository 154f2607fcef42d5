// The [packing] keys: the bed's source, a lattice, a packing file or dump, and a DEM bed's generator.
// Rows of the options schema (scene/key_rows.hpp); scene_keys.cpp joins them in reading order.
#include <cmath>

#include "scene/key_rows.hpp"

namespace tpdnet::detail::keys {

std::vector<SceneKey> top_level_keys() {
  using K = KeyType;
  using T = const TableView&;
  using N = const std::string&;
  return {
      {{"", "name", K::string, "", "the scene file's stem", "", "the scene's name in results"},
       [](T t, N k, Scene& s) { s.name = t.required_string(k); },
       [](const Scene& s) -> SceneValue { return s.name; }},
  };
}

std::vector<SceneKey> packing_bed_keys() {
  using K = KeyType;
  using T = const TableView&;
  using N = const std::string&;
  return {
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
      {{"packing", "generator", K::string, "", "required for dem", "bed2d | coaxial3d | periodic3d",
        "dem: the bed to settle (periodic3d: a periodic cell, [boundary] kind = \"periodic\")"},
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
  };
}

std::vector<SceneKey> packing_file_keys() {
  using K = KeyType;
  using T = const TableView&;
  using N = const std::string&;
  return {
      {{"packing", "path", K::string, "", "required for file", "a file (relative to the scene file)",
        "file: the packing CSV or atom dump"},
       [](T t, N k, Scene& s) {
         auto [path, embedded] = strip_embedded_prefix(t.required_string(k));
         s.packing.path = path;
         s.packing.embedded = embedded;
       },
       [](const Scene& s) -> SceneValue {
         if (!is_file(s)) return {};
         return (s.packing.embedded ? std::string(embedded_prefix) : std::string()) + s.packing.path.string();
       }},
      {{"packing", "contacts", K::string, "", "none (contacts searched)", "a file (relative to the scene file)",
        "file: i,j,force_N CSV, or a pair dump (compute pair/gran/local)"},
       [](T t, N k, Scene& s) {
         auto [path, embedded] = strip_embedded_prefix(t.required_string(k));
         s.packing.contacts_path = path;
         s.packing.contacts_embedded = embedded;
       },
       [](const Scene& s) -> SceneValue {
         if (!s.packing.contacts_path) return {};
         return (s.packing.contacts_embedded ? std::string(embedded_prefix) : std::string()) +
                s.packing.contacts_path->string();
       },
       [](Scene& s) {
         s.packing.contacts_path.reset();
         s.packing.contacts_embedded = false;
       }},
      {{"packing", "periodic_box_m", K::numbers, "m", "none (a bounded bed)", "three numbers > 0",
        "csv: the bed is periodic in the box [0, Lx) x [0, Ly) x [0, Lz) (centres wrapped into it)"},
       [](T t, N k, Scene& s) {
         const auto L = number_array(t, k);
         if (L.size() != 3) throw Error(t.place(k), "expected three lengths [Lx, Ly, Lz] in m");
         for (double x : L)
           if (!(x > 0.0) || !std::isfinite(x)) throw Error(t.place(k), "each length must be positive and finite");
         s.packing.periodic_box_m = std::array<double, 3>{L[0], L[1], L[2]};
       },
       [](const Scene& s) -> SceneValue {
         if (!s.packing.periodic_box_m) return {};
         const auto& L = *s.packing.periodic_box_m;
         return std::vector<double>{L[0], L[1], L[2]};
       },
       [](Scene& s) { s.packing.periodic_box_m.reset(); }},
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
  };
}

std::vector<SceneKey> packing_dem_keys() {
  using K = KeyType;
  using T = const TableView&;
  using N = const std::string&;
  return {
      {{"packing", "seed", K::integer, "", "1", ">= 0", "dem: random seed of the starting placement"},
       [](T t, N k, Scene& s) {
         s.packing.bed.seed = static_cast<std::uint64_t>(*t.integer(k, 0, std::numeric_limits<long long>::max()));
       },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) ? SceneValue(static_cast<long long>(s.packing.bed.seed)) : SceneValue();
       }},
      {{"packing", "load_kg", K::number, "kg", "required for bed2d, coaxial3d", "> 0",
        "bed2d, coaxial3d: the piston load (times 9.80665 m/s2)"},
       [](T t, N k, Scene& s) { s.packing.bed.load_N = *t.positive_number(k) * standard_gravity_m_per_s2; },
       [](const Scene& s) -> SceneValue {
         return is_dem(s) && !is_periodic3d(s) ? SceneValue(s.packing.bed.load_N / standard_gravity_m_per_s2)
                                               : SceneValue();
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
      {{"packing", "particles", K::integer, "", "10000", "[10, 10000000]", "coaxial3d, periodic3d: spheres"},
       [](T t, N k, Scene& s) { s.packing.bed.particles = static_cast<int>(*t.integer(k, 10, 10000000)); },
       [](const Scene& s) -> SceneValue {
         return is_coaxial3d(s) || is_periodic3d(s) ? SceneValue(static_cast<long long>(s.packing.bed.particles))
                                                    : SceneValue();
       }},
      {{"packing", "cylinder_radius_m", K::number, "m", "22 radius_m (11 diameters)", "(3, 1e4] radius_m",
        "coaxial3d: the container"},
       [](T t, N k, Scene& s) { s.packing.bed.cylinder_radius_m = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue {
         return is_coaxial3d(s) ? SceneValue(s.packing.bed.cylinder_radius_m) : SceneValue();
       }},
      {{"packing", "initial_fraction", K::number, "", "0.32 (periodic3d: 0.25)", "> 0",
        "coaxial3d, periodic3d: solid fraction of the random start"},
       [](T t, N k, Scene& s) { s.packing.bed.initial_fraction = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue {
         return is_coaxial3d(s) || is_periodic3d(s) ? SceneValue(s.packing.bed.initial_fraction) : SceneValue();
       }},
      {{"packing", "radius_spread", K::number, "", "0 (one radius)", "[0, 0.5]",
        "periodic3d: radii uniform in radius_m (1 -+ radius_spread)"},
       [](T t, N k, Scene& s) {
         const double x = *t.non_negative_number(k);
         in_range(t, k, x, x <= 0.5, "[0, 0.5]");
         s.packing.bed.radius_spread = x;
       },
       [](const Scene& s) -> SceneValue {
         return is_periodic3d(s) ? SceneValue(s.packing.bed.radius_spread) : SceneValue();
       }},
      {{"packing", "box_aspect", K::numbers, "", "[1, 1, 1] (a cube)", "three numbers in [0.25, 4]",
        "periodic3d: the cell's edges in this ratio"},
       [](T t, N k, Scene& s) {
         const auto a = number_array(t, k);
         if (a.size() != 3) throw Error(t.place(k), "expected three numbers [ax, ay, az]");
         for (std::size_t d = 0; d < 3; ++d) {
           in_range(t, k, a[d], a[d] >= 0.25 && a[d] <= 4.0, "three numbers in [0.25, 4]");
           s.packing.bed.box_aspect[d] = a[d];
         }
       },
       [](const Scene& s) -> SceneValue {
         if (!is_periodic3d(s)) return {};
         const auto& a = s.packing.bed.box_aspect;
         return std::vector<double>{a[0], a[1], a[2]};
       }},
      {{"packing", "stress_Pa", K::number, "Pa", "1e4", "> 0",
        "periodic3d: the isotropic mean stress the cell is compressed to"},
       [](T t, N k, Scene& s) { s.packing.bed.stress_Pa = *t.positive_number(k); },
       [](const Scene& s) -> SceneValue {
         return is_periodic3d(s) ? SceneValue(s.packing.bed.stress_Pa) : SceneValue();
       }},
  };
}

}  // namespace tpdnet::detail::keys
