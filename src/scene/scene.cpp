// Scene parsing and validation (toml11).
#include "tpdnet/scene/scene.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "base/embedded_data.hpp"
#include "base/input_file.hpp"
#include "base/toml_access.hpp"
#include "bed/material_tables.hpp"
#include "scene/scene_key_table.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/scene/scene_keys.hpp"

namespace tpdnet {

namespace {

using detail::TableView;

// The keys of [packing] that go with one source or format only, and those required by one (checked
// once every key is read: they are relations between keys, which the schema's readers do not see).
void check_packing_keys(const TableView& t, const std::filesystem::path& base_dir, PackingOptions& p) {
  auto only_for = [&](std::initializer_list<const char*> keys, const char* what) {
    for (const char* key : keys)
      if (t.has(key)) throw Error(t.place(key), what);
  };
  auto required = [&](const char* key, const char* why) {
    if (!t.has(key)) throw Error(t.place(key), why);
  };
  if (p.source == PackingSource::lattice) {
    only_for({"path", "contacts", "format", "timestep", "type_materials", "dem_youngs_modulus_Pa", "dem_poisson_ratio",
              "periodic_box_m"},
             "only for source = \"file\"");
    required("lattice", "missing required key (sc, bcc, fcc or hex2d)");
    required("cells", "missing required key");
    required("radius_m", "missing required key");
    const bool apart = p.spacing_m && *p.spacing_m > 2.0 * p.radius_m * (1.0 + p.contact_tolerance);
    if (!p.contact_force_N && !apart)
      throw Error(t.place("contact_force_N"),
                  "missing: touching lattice spheres need a given normal force for their contacts (or spacing_m "
                  "above 2 radius_m: spheres apart)");
  } else if (p.source == PackingSource::file) {
    only_for({"lattice", "cells", "radius_m"}, "only for source = \"lattice\"");
    required("path", "missing required key");
    // "embedded:packings/NAME.csv" names a file compiled into tpdnet (the default scene's packing), so that
    // `tpdnet default-scene > mine.toml` runs anywhere; the packing and its contacts are both, or neither.
    if (p.contacts_path && p.embedded != p.contacts_embedded)
      throw Error(t.place("contacts"),
                  "the packing and its contacts are both files compiled into tpdnet "
                  "(\"embedded:...\") or neither");
    if (!p.embedded) {
      p.path = base_dir / p.path;
      if (p.contacts_path) p.contacts_path = base_dir / *p.contacts_path;
    }
    if (p.format != PackingFormat::liggghts)
      only_for({"pair_id_columns", "pair_force_columns", "timestep", "type_materials"},
               "only for format = \"liggghts\"");
    else
      only_for({"periodic_box_m"}, "only for format = \"csv\" (a dump declares its box in BOX BOUNDS)");
    for (const char* key : {"dem_youngs_modulus_Pa", "dem_poisson_ratio"})
      if (t.has(key) && (p.contacts_path || p.contact_force_N))
        throw Error(t.place(key), std::string("only for forces from the overlaps: this scene gives its forces (") +
                                      (p.contacts_path ? "contacts" : "contact_force_N") + ")");
    if (p.dem_poisson_ratio && !p.dem_youngs_modulus_Pa)
      throw Error(t.place("dem_poisson_ratio"), "goes with dem_youngs_modulus_Pa");
  } else {
    if (t.has("contact_force_N"))
      throw Error(t.place("contact_force_N"), "a DEM packing computes its contact forces; drop this key");
    only_for({"lattice", "cells", "path", "contacts", "format", "timestep", "dem_youngs_modulus_Pa",
              "dem_poisson_ratio", "periodic_box_m"},
             "not for source = \"dem\"");
    required("generator", "missing required key (bed2d, coaxial3d or periodic3d)");
    const bool two_d = p.bed.generator == dem::Generator::bed2d;
    const bool periodic = p.bed.generator == dem::Generator::periodic3d;
    if (periodic)
      only_for({"load_kg"}, "a periodic3d cell has no piston: its load is [packing] stress_Pa");
    else
      required("load_kg", "missing required key (the piston load, in kg)");
    if (!two_d) only_for({"per_row", "rows", "removal_fraction", "direction"}, "only for generator = \"bed2d\"");
    if (two_d) only_for({"particles", "initial_fraction"}, "only for generator = \"coaxial3d\" or \"periodic3d\"");
    if (two_d || periodic) only_for({"cylinder_radius_m"}, "only for generator = \"coaxial3d\"");
    if (!periodic) only_for({"radius_spread", "box_aspect", "stress_Pa"}, "only for generator = \"periodic3d\"");
    if (!two_d && !t.has("cylinder_radius_m")) p.bed.cylinder_radius_m = 22.0 * p.bed.radius_m;  // 11 diameters
    if (periodic && !t.has("initial_fraction")) p.bed.initial_fraction = 0.25;
  }
}

}  // namespace

MaterialLibrary with_scene_materials(const MaterialLibrary& library, const Scene& scene) {
  MaterialLibrary out = library;
  out.add(scene.materials);
  if (scene.solid_overrides.empty()) return out;
  if (!out.has_solid(scene.material)) out.solid(scene.material);  // throws naming the known solids
  Solid s = out.solid(scene.material);
  for (const auto& [key, value] : scene.solid_overrides) {
    if (key == "density_kg_per_m3")
      s.density_kg_per_m3 = value;
    else if (key == "poisson_ratio")
      s.poisson_ratio = value;
    else if (key == "youngs_modulus_Pa")
      s.youngs_modulus_Pa = value;
    else if (key == "conductivity_W_per_mK")
      s.conductivity_W_per_mK = value;
    else if (key == "heat_capacity_J_per_kgK")
      s.heat_capacity_J_per_kgK = value;
    else if (key == "friction_coefficient")
      s.friction_coefficient = value;
    s.sources[key] = "scene [solid] " + key;
  }
  out.add(s);
  return out;
}

Error error_in_scene(const Scene& scene, const Error& error) {
  const std::string what = error.what();
  auto starts_with = [&](const std::string& prefix) { return !prefix.empty() && what.rfind(prefix, 0) == 0; };
  if (starts_with(scene.source) || starts_with(scene.packing.path.string()) ||
      (scene.packing.contacts_path && starts_with(scene.packing.contacts_path->string())))
    return error;
  // The subjects of the lower layers and the scene sections their options are read from.
  static constexpr std::pair<std::string_view, std::string_view> sections[] = {{"DEM bed: ", "[packing] "},
                                                                               {"DEM settling: ", "[dem] "},
                                                                               {"explicit update: ", "[solve] "},
                                                                               {"implicit integration: ", "[solve] "},
                                                                               {"steady solver: ", "[solve] "}};
  for (const auto& [subject, section] : sections)
    if (what.rfind(subject, 0) == 0) return Error(scene.source, std::string(section) + what.substr(subject.size()));
  return Error(scene.source, what);
}

std::string to_string(PackingSource source) {
  return source == PackingSource::lattice ? "lattice" : source == PackingSource::file ? "file" : "dem";
}
std::string to_string(PackingFormat format) { return format == PackingFormat::csv ? "csv" : "liggghts"; }
std::string to_string(SolveMode mode) {
  return mode == SolveMode::steady ? "steady" : mode == SolveMode::transient ? "transient" : "explicit";
}

Scene parse_scene(std::string_view toml_text, const std::string& source_name, const std::filesystem::path& base_dir,
                  SceneUse use) {
  return detail::parse_scene_table(detail::parse_toml(toml_text, source_name), source_name, base_dir, true, use);
}

Scene detail::parse_scene_table(const toml::value& root, const std::string& source_name,
                                const std::filesystem::path& base_dir, bool located, SceneUse use) {
  if (!root.is_table()) throw Error(source_name, "expected a table of sections");
  const TableView top(root, "", source_name, located);
  top.reject_unknown_keys(
      {"name", "packing", "dem", "solid", "gas", "liquid", "fluid", "conduction", "boundary", "correlations", "solve"});

  Scene scene;
  scene.source = source_name;
  scene.name = std::filesystem::path(source_name).stem().string();
  if (top.has("name")) scene.name = top.required_string("name");
  if (const auto g = top.subtable("gas")) scene.materials.gases = detail::read_gases(*g, true);
  if (const auto l = top.subtable("liquid")) scene.materials.liquids = detail::read_liquids(*l, true);

  const auto packing = top.subtable("packing");
  if (!packing) throw Error(source_name, "missing required table [packing]");
  detail::read_section(*packing, "packing", scene);
  check_packing_keys(*packing, base_dir, scene.packing);
  if (const auto d = top.subtable("dem")) {
    if (scene.packing.source != PackingSource::dem)
      throw Error(d->place("restitution"), "[dem] is only for source = \"dem\"");
    detail::read_section(*d, "dem", scene);
  }

  // The one-value model keys of earlier versions are now [conduction] model.
  auto moved_to_conduction = [](const TableView& t, const char* key) {
    if (!t.has(key)) return;
    std::string names;
    for (const auto& n : conduction_model_names()) names += (names.empty() ? "" : " | ") + n;
    throw Error(t.place(key),
                "this key is gone: the conduction model (solid, gas and liquid paths together) is "
                "chosen by [conduction] model = " +
                    names + " (vargas2002 is the seed's; tpdnet models lists them)");
  };
  if (const auto solid = top.subtable("solid")) {
    moved_to_conduction(*solid, "model");
    // Sub-tables are the scene's own solids; plain keys choose the material or override one property.
    scene.materials.solids = detail::read_solids(*solid, true);
    detail::read_section(*solid, "solid", scene, true);
  }
  if (const auto c = top.subtable("conduction")) detail::read_section(*c, "conduction", scene);
  if (const auto fluid = top.subtable("fluid")) {
    moved_to_conduction(*fluid, "gas_model");
    moved_to_conduction(*fluid, "liquid_model");
    detail::read_section(*fluid, "fluid", scene);
    if (scene.fluid.gas != "vacuum" && !fluid->has("pressure_Pa"))
      throw Error(fluid->place("pressure_Pa"),
                  "missing: gas \"" + scene.fluid.gas + "\" needs its pressure (0 means vacuum)");
  }

  const auto boundary = top.subtable("boundary");
  // A periodic3d bed is a periodic cell: no [boundary] means kind = "periodic" (its defaults are whole).
  const bool periodic_dem =
      scene.packing.source == PackingSource::dem && scene.packing.bed.generator == dem::Generator::periodic3d;
  if (!boundary && use == SceneUse::solve && !periodic_dem)
    throw Error(source_name, "missing required table [boundary]");
  if (periodic_dem && !boundary) scene.boundary.kind = BoundaryKind::periodic;
  if (boundary) {
    const TableView& b = *boundary;
    detail::read_section(b, "boundary", scene);
    if (periodic_dem && scene.boundary.kind != BoundaryKind::periodic)
      throw Error(b.place("kind"),
                  "a periodic3d bed is a periodic cell with no ends for hot and cold sets: set "
                  "kind = \"periodic\" (its bulk k_eff along axis; tpdnet run --tensor for all three)");
    if (scene.boundary.kind == BoundaryKind::coaxial) {
      if (!b.has("R1_m")) throw Error(b.place("R1_m"), "missing: coaxial needs the hot core radius");
      if (!b.has("R2_m")) throw Error(b.place("R2_m"), "missing: coaxial needs the cold shell radius");
      for (const char* key : {"layer_tolerance_m", "hot_layer_m", "cold_layer_m", "layer_rule"})
        if (b.has(key)) throw Error(b.place(key), "only for kind = \"slab\"");
    } else {
      for (const char* key : {"R1_m", "R2_m"})
        if (b.has(key)) throw Error(b.place(key), "only for kind = \"coaxial\"");
    }
  }

  if (const auto c = top.subtable("correlations")) detail::read_section(*c, "correlations", scene);

  if (const auto s = top.subtable("solve")) {
    detail::read_section(*s, "solve", scene);
    if (scene.solve.mode == SolveMode::steady)
      for (const char* key : {"t_end_s", "until_steady", "output_times_s", "dt_s", "initial_K", "probes"})
        if (s->has(key)) throw Error(s->place(key), "only for mode = \"transient\" or \"explicit\"");
  }
  try {
    validate_scene(scene);
  } catch (const Error& e) {
    throw Error(source_name, e.what());
  }
  return scene;
}

void validate_scene(const Scene& s) {
  auto fmt = [](double x) { return TableView::format(x); };
  {
    // "auto" stands for radical_face or vargas2002, which have the same paths: vargas2002's are checked.
    const bool automatic = s.models.conduction == auto_conduction_model;
    const auto model = make_conduction_model(automatic ? std::string("vargas2002") : s.models.conduction);
    const ConductionModelInfo& info = model->info();
    if (s.fluid.has_gas() && !info.has_gas_path)
      throw Error("[conduction] model",
                  "\"" + info.name + "\" has no gas path (" + info.validity +
                      "): run it in vacuum, or choose a model with a gas path (tpdnet models lists them)");
    if (s.models.face_factor_base.has_value() != s.models.face_factor_outside.has_value())
      throw Error(
          s.models.face_factor_base ? "[conduction] face_factor_base" : "[conduction] face_factor_outside",
          "face_factor_base and face_factor_outside go together (C = base + outside * s + outside_squared * s^2, s "
          "the face's share outside the shadows)");
    if (s.models.face_factor_outside_squared && !s.models.face_factor_base)
      throw Error(
          "[conduction] face_factor_outside_squared",
          "goes with face_factor_base and face_factor_outside (C = base + outside * s + outside_squared * s^2)");
    if (s.models.face_factor_base && s.models.face_factor_outside) {
      // C(s) > 0 on [0, 1]: at both ends and at the parabola's vertex when it lies between.
      const double c0 = *s.models.face_factor_base, c1 = *s.models.face_factor_outside,
                   c2 = s.models.face_factor_outside_squared.value_or(0.0);
      const double vertex = c2 > 0.0 ? std::clamp(-c1 / (2.0 * c2), 0.0, 1.0) : 1.0;
      if (!(c0 + c1 + c2 > 0.0) || !(c0 + (c1 + c2 * vertex) * vertex > 0.0))
        throw Error("[conduction] face_factor_outside_squared",
                    "makes the spreading factor C = base + outside * s + outside_squared * s^2 non-positive for a "
                    "share s in [0, 1]");
    }
    if (s.models.face_factor_base && (automatic || info.name != "radical_face"))
      throw Error("[conduction] face_factor_base", "holds radical_face's spreading factor; the model is \"" +
                                                       s.models.conduction +
                                                       "\" (set [conduction] model = \"radical_face\")");
    if (s.fluid.liquid && !info.has_liquid_path)
      throw Error("[conduction] model",
                  "\"" + info.name + "\" has no liquid path: choose vargas2002 or gap_integral for liquid bridges");
  }
  if (!(s.boundary.hot_K > s.boundary.cold_K))
    throw Error("[boundary] hot_K",
                "hot_K = " + fmt(s.boundary.hot_K) + " must exceed cold_K = " + fmt(s.boundary.cold_K));
  if (s.packing.spacing_m) {
    if (s.packing.source != PackingSource::lattice) throw Error("[packing] spacing_m", "only for source = \"lattice\"");
    if (!(*s.packing.spacing_m >= 2.0 * s.packing.radius_m))
      throw Error("[packing] spacing_m", "spacing_m = " + fmt(*s.packing.spacing_m) +
                                             " m must be at least 2 radius_m = " + fmt(2.0 * s.packing.radius_m) +
                                             " m (the spheres would overlap)");
  }
  if (s.boundary.kind == BoundaryKind::periodic && s.solve.mode != SolveMode::steady)
    throw Error("[solve] mode", "a periodic cell is solved steady only (the explicit update has no periodic jump)");
  // A periodic cell: a lattice of the cubic family, or a file bed whose box is periodic on all three axes
  // (checked when the bed is read: a dump whose BOX BOUNDS say pp pp pp, a CSV bed with periodic_box_m).
  const bool periodic_dem =
      s.packing.source == PackingSource::dem && s.packing.bed.generator == dem::Generator::periodic3d;
  if (s.boundary.kind == BoundaryKind::periodic &&
      ((s.packing.source == PackingSource::dem && !periodic_dem) ||
       (s.packing.source == PackingSource::lattice && s.packing.lattice == LatticeKind::hex2d)))
    throw Error("[boundary] kind",
                "periodic needs a lattice of the cubic family ([packing] source = \"lattice\" with lattice = sc, "
                "bcc or fcc), a DEM bed of generator = \"periodic3d\", or a file bed whose box is periodic on all "
                "three axes (a LIGGGHTS/LAMMPS dump with BOX BOUNDS pp pp pp, or a CSV bed with [packing] "
                "periodic_box_m)");

  if (s.boundary.kind == BoundaryKind::coaxial && !(s.boundary.R2_m > s.boundary.R1_m))
    throw Error("[boundary] R2_m", "R2_m = " + fmt(s.boundary.R2_m) + " must exceed R1_m = " + fmt(s.boundary.R1_m));
  const FluidOptions& f = s.fluid;
  if (!(f.pressure_Pa >= 0.0)) throw Error("[fluid] pressure_Pa", "must not be negative, got " + fmt(f.pressure_Pa));
  if (f.accommodation && !(*f.accommodation > 0.0 && *f.accommodation <= 1.0))
    throw Error("[fluid] accommodation", "must lie in (0, 1], got " + fmt(*f.accommodation));
  if (f.temperature_K && !(*f.temperature_K > 0.0))
    throw Error("[fluid] temperature_K", "must be positive, got " + fmt(*f.temperature_K));
  if (!(f.max_filling_angle_deg > 0.0 && f.max_filling_angle_deg < 90.0))
    throw Error("[fluid] max_filling_angle_deg", "must lie in (0, 90), got " + fmt(f.max_filling_angle_deg));
  if (f.saturation && f.filling_angle_deg)
    throw Error("[fluid] saturation", "give either saturation or filling_angle_deg, not both");
  if (f.liquid) {
    if (!f.saturation && !f.filling_angle_deg)
      throw Error("[fluid] liquid", "a liquid needs saturation or filling_angle_deg");
    if (f.saturation && !(*f.saturation > 0.0 && *f.saturation <= 1.0))
      throw Error("[fluid] saturation", "must lie in (0, 1], got " + fmt(*f.saturation));
    if (f.filling_angle_deg && !(*f.filling_angle_deg > 0.0 && *f.filling_angle_deg <= f.max_filling_angle_deg))
      throw Error("[fluid] filling_angle_deg",
                  "must lie in (0, max_filling_angle_deg = " + fmt(f.max_filling_angle_deg) + "] deg, got " +
                      fmt(*f.filling_angle_deg) + " (the pendular bridge model does not hold past that limit)");
  } else if (f.saturation || f.filling_angle_deg) {
    throw Error(f.saturation ? "[fluid] saturation" : "[fluid] filling_angle_deg", "needs [fluid] liquid");
  }
  // atol bounds the error of temperatures that span dT: a tolerance near dT allows any answer.
  const double dT = s.boundary.hot_K - s.boundary.cold_K;
  if (s.solve.mode == SolveMode::transient && !(s.solve.atol_K >= 1e-12 * dT && s.solve.atol_K <= 1e-2 * dT))
    throw Error("[solve] atol", "must lie in [1e-12, 0.01] (hot_K - cold_K) = [" + fmt(1e-12 * dT) + ", " +
                                    fmt(1e-2 * dT) + "] K (below it CVODE's error test cannot pass), got " +
                                    fmt(s.solve.atol_K));
  if (s.correlations.masamune_alpha.has_value() != s.correlations.masamune_film_ratio.has_value())
    throw Error("[correlations] masamune_alpha", "Masamune-Smith needs both masamune_alpha and masamune_film_ratio");
  if (s.solve.mode != SolveMode::steady && !(s.solve.t_end_s > 0.0) && !s.solve.until_steady)
    throw Error("[solve] t_end_s", "missing: a transient or explicit run needs t_end_s or until_steady = true");
  if (s.packing.contact_force_N && !(*s.packing.contact_force_N > 0.0))
    throw Error("[packing] contact_force_N", "must be positive, got " + fmt(*s.packing.contact_force_N));
}

const std::vector<std::string>& sweepable_scene_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> out;
    for (const SceneKeyInfo& k : scene_keys())
      if (k.sweepable) out.push_back(k.dotted());
    return out;
  }();
  return keys;
}

std::string sweepable_key_named(std::string_view name) {
  for (const auto& k : sweepable_scene_keys())
    if (k == name) return k;
  std::string found;
  for (const auto& k : sweepable_scene_keys())
    if (std::string_view(k).substr(k.find('.') + 1) == name) {
      if (!found.empty())
        found.clear();  // not unique: name the section
      else
        found = k;
    }
  if (!found.empty()) return found;
  throw Error("parameter \"" + std::string(name) + "\"",
              "not a sweepable scene key (known: " + detail::join(sweepable_scene_keys()) + ")");
}

void set_scene_number(Scene& scene, std::string_view key, double value) {
  const SceneKeyInfo* info = find_scene_key(key);
  if (!info || !info->sweepable) {
    throw Error("parameter \"" + std::string(key) + "\"",
                "not a sweepable scene key (known: " + detail::join(sweepable_scene_keys()) + ")");
  }
  if (!std::isfinite(value)) throw Error("parameter \"" + std::string(key) + "\"", "value is not finite");
  if (key == "fluid.pressure_Pa" && scene.fluid.gas == "vacuum")
    throw Error("parameter \"fluid.pressure_Pa\"",
                "the scene's gas is vacuum; name a gas in [fluid] to sweep its pressure");
  set_scene_value(scene, key, value, "parameter \"" + std::string(key) + "\"");
  validate_scene(scene);
}

Scene load_scene(const std::filesystem::path& path, SceneUse use) {
  detail::require_input_file(path, "scene file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string(), "cannot open scene file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(path.string(), "read error");
  return parse_scene(text.str(), path.string(), path.parent_path(), use);
}

std::string_view default_scene_text() { return embedded::default_scene_toml; }

Scene default_scene() { return parse_scene(embedded::default_scene_toml, "data/scenes/default.toml", "data/scenes"); }

}  // namespace tpdnet
