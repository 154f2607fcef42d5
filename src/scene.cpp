// Scene parsing and validation (toml11).
#include "tpdnet/scene.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "embedded_data.hpp"
#include "input_file.hpp"
#include "material_tables.hpp"
#include "solvers/solver_rule.hpp"
#include "toml_access.hpp"
#include "tpdnet/error.hpp"

namespace tpdnet {

namespace {

using detail::TableView;

constexpr double max_t_end_s = 1e12;

// Reads an enumerated string key through `convert`; a bad name is reported at the key's place.
template <class Convert>
auto enum_key(const TableView& t, const std::string& key, Convert convert) -> std::optional<decltype(convert(""))> {
  const auto s = t.string(key);
  if (!s) return std::nullopt;
  try {
    return convert(*s);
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

void parse_dem_bed(const TableView& t, dem::BedSpec& b) {
  const auto gen = enum_key(t, "generator", dem::generator_from_string);
  if (!gen) throw Error(t.place("generator"), "missing required key (bed2d or coaxial3d)");
  b.generator = *gen;
  if (auto seed = t.integer("seed", 0, std::numeric_limits<long long>::max()))
    b.seed = static_cast<std::uint64_t>(*seed);
  if (auto r = t.positive_number("radius_m")) b.radius_m = *r;
  const auto load = t.positive_number("load_kg");
  if (!load) throw Error(t.place("load_kg"), "missing required key (the piston load, in kg)");
  b.load_N = *load * 9.80665;  // standard gravity
  const bool two_d = b.generator == dem::Generator::bed2d;
  for (const char* key : {"per_row", "rows", "removal_fraction", "direction"})
    if (!two_d && t.has(key)) throw Error(t.place(key), "only for generator = \"bed2d\"");
  for (const char* key : {"particles", "cylinder_radius_m", "initial_fraction"})
    if (two_d && t.has(key)) throw Error(t.place(key), "only for generator = \"coaxial3d\"");
  if (auto n = t.integer("per_row", 2, 100000)) b.per_row = static_cast<int>(*n);
  if (auto n = t.integer("rows", 2, 100000)) b.rows = static_cast<int>(*n);
  if (auto f = t.non_negative_number("removal_fraction")) b.removal_fraction = *f;
  if (auto d = enum_key(t, "direction", dem::load_direction_from_string)) b.direction = *d;
  if (auto n = t.integer("particles", 10, 10000000)) b.particles = static_cast<int>(*n);
  if (auto R = t.positive_number("cylinder_radius_m"))
    b.cylinder_radius_m = *R;
  else if (!two_d)
    b.cylinder_radius_m = 22.0 * b.radius_m;  // 11 diameters
  if (auto f = t.positive_number("initial_fraction")) b.initial_fraction = *f;
}

void parse_dem_settings(const TableView& t, dem::DemSettings& d) {
  t.reject_unknown_keys({"restitution", "modulus_scale", "target_overlap_ratio", "local_damping", "relax_local_damping",
                         "viscous_decay_steps", "rattler_decay_steps", "time_step_s", "kinetic_ratio", "force_ratio",
                         "load_ratio", "max_steps", "gravity_m_per_s2", "target_porosity",
                         "target_porosity_tolerance"});
  if (auto x = t.positive_number("target_porosity")) {
    if (!(*x < 1.0)) throw Error(t.place("target_porosity"), "must lie in (0, 1)");
    d.target_porosity = *x;
  }
  if (auto x = t.positive_number("target_porosity_tolerance")) {
    if (!(*x >= 1e-3 && *x <= 0.05)) throw Error(t.place("target_porosity_tolerance"), "must lie in [0.001, 0.05]");
    d.target_porosity_tolerance = *x;
  }
  if (auto e = t.positive_number("restitution")) d.restitution = *e;
  if (auto x = t.positive_number("modulus_scale")) {
    if (*x > 1.0)
      throw Error(t.place("modulus_scale"), "must lie in (0, 1] (a softening), got " + TableView::format(*x));
    d.modulus_scale = *x;
  }
  if (auto x = t.positive_number("target_overlap_ratio")) d.target_overlap_ratio = *x;
  if (auto x = t.non_negative_number("local_damping")) {
    if (*x >= 1.0) throw Error(t.place("local_damping"), "must lie in [0, 1)");
    d.local_damping = *x;
  }
  if (auto x = t.non_negative_number("relax_local_damping")) {
    if (*x >= 1.0) throw Error(t.place("relax_local_damping"), "must lie in [0, 1)");
    d.relax_local_damping = *x;
  }
  if (auto x = t.non_negative_number("viscous_decay_steps")) d.viscous_decay_steps = *x;
  if (auto x = t.non_negative_number("rattler_decay_steps")) d.rattler_decay_steps = *x;
  if (auto x = t.positive_number("time_step_s")) d.time_step_s = *x;
  if (auto x = t.positive_number("kinetic_ratio")) d.stop.kinetic_ratio = *x;
  if (auto x = t.positive_number("force_ratio")) d.stop.force_ratio = *x;
  if (auto x = t.positive_number("load_ratio")) d.stop.load_ratio = *x;
  if (auto n = t.integer("max_steps", 1, 1'000'000'000'000LL)) d.stop.max_steps = *n;
  if (t.has("gravity_m_per_s2")) {
    const auto& v = t.raw("gravity_m_per_s2");
    if (!v.is_array() || v.as_array().size() != 3)
      throw Error(t.place("gravity_m_per_s2"), "expected three numbers [gx, gy, gz] in m/s2");
    for (std::size_t k = 0; k < 3; ++k) {
      const auto& e = v.as_array()[k];
      if (!(e.is_floating() || e.is_integer())) throw Error(t.place("gravity_m_per_s2"), "expected numbers");
      const double g = e.is_floating() ? e.as_floating() : static_cast<double>(e.as_integer());
      if (!std::isfinite(g)) throw Error(t.place("gravity_m_per_s2"), "must be finite");
      d.gravity_m_per_s2[k] = g;
    }
  }
}

SolveMode solve_mode_from_string(std::string_view s) {
  if (s == "steady") return SolveMode::steady;
  if (s == "transient") return SolveMode::transient;
  if (s == "explicit") return SolveMode::explicit_tpd;
  throw Error("mode \"" + std::string(s) + "\"", "unknown solve mode (known: steady, transient, explicit)");
}

// type_materials = { 1 = "ss304", 2 = "glass" }: atom types (positive integers) to solid names (checked
// against the library with the packing's other materials).
TypeMaterials parse_type_materials(const TableView& t) {
  const toml::value& v = t.raw("type_materials");
  if (!v.is_table() || v.as_table().empty())
    throw Error(t.place("type_materials"),
                "expected a table of atom types to solids, e.g. { 1 = \"ss304\", 2 = \"glass\" }");
  TypeMaterials out;
  for (const auto& [key, name] : v.as_table()) {
    long long type = 0;
    const auto [end, ec] = std::from_chars(key.data(), key.data() + key.size(), type);
    if (ec != std::errc() || end != key.data() + key.size() || type < 1)
      throw Error(t.place("type_materials"), "key \"" + key + "\" is not an atom type (a positive integer)");
    if (!name.is_string() || name.as_string().str.empty())
      throw Error(t.place("type_materials"), "type " + key + ": expected the name of a solid");
    out[type] = name.as_string().str;
  }
  return out;
}

void parse_packing(const TableView& t, const std::filesystem::path& base_dir, PackingOptions& p) {
  t.reject_unknown_keys({"source",
                         "lattice",
                         "cells",
                         "radius_m",
                         "contact_force_N",
                         "path",
                         "contacts",
                         "contact_tolerance",
                         "renumber",
                         "format",
                         "pair_id_columns",
                         "pair_force_columns",
                         "timestep",
                         "type_materials",
                         "dem_youngs_modulus_Pa",
                         "dem_poisson_ratio",
                         "generator",
                         "seed",
                         "load_kg",
                         "per_row",
                         "rows",
                         "removal_fraction",
                         "direction",
                         "particles",
                         "cylinder_radius_m",
                         "initial_fraction"});
  p.source = enum_key(t, "source", packing_source_from_string).value_or(PackingSource::lattice);
  p.contact_force_N = t.positive_number("contact_force_N");
  if (auto tol = t.non_negative_number("contact_tolerance")) p.contact_tolerance = *tol;
  if (t.has("renumber")) {
    if (!t.raw("renumber").is_boolean()) throw Error(t.place("renumber"), "expected true or false");
    p.renumber = t.raw("renumber").as_boolean();
  }

  if (p.source == PackingSource::lattice) {
    for (const char* key :
         {"path", "contacts", "format", "timestep", "type_materials", "dem_youngs_modulus_Pa", "dem_poisson_ratio"})
      if (t.has(key)) throw Error(t.place(key), "only for source = \"file\"");
    const auto kind = enum_key(t, "lattice", lattice_kind_from_string);
    if (!kind) throw Error(t.place("lattice"), "missing required key (sc, bcc, fcc or hex2d)");
    p.lattice = *kind;
    const auto cells = t.integer_array("cells");
    if (!cells) throw Error(t.place("cells"), "missing required key");
    const std::size_t want = p.lattice == LatticeKind::hex2d ? 2 : 3;
    if (cells->size() != want)
      throw Error(t.place("cells"), "expected " + std::to_string(want) + " integers for lattice \"" +
                                        to_string(p.lattice) + "\", got " + std::to_string(cells->size()));
    p.cells = {1, 1, 1};
    for (std::size_t d = 0; d < want; ++d) {
      if ((*cells)[d] < 1 || (*cells)[d] > 100000)
        throw Error(t.place("cells"), "each count must lie in [1, 100000], got " + std::to_string((*cells)[d]));
      p.cells[d] = static_cast<int>((*cells)[d]);
    }
    const auto r = t.positive_number("radius_m");
    if (!r) throw Error(t.place("radius_m"), "missing required key");
    p.radius_m = *r;
    if (!p.contact_force_N)
      throw Error(t.place("contact_force_N"),
                  "missing: lattice spheres only touch, so every contact needs a given normal force");
  } else if (p.source == PackingSource::file) {
    for (const char* key : {"lattice", "cells", "radius_m"})
      if (t.has(key)) throw Error(t.place(key), "only for source = \"lattice\"");
    p.format = enum_key(t, "format", packing_format_from_string).value_or(PackingFormat::csv);
    p.path = base_dir / t.required_string("path");
    if (auto c = t.string("contacts")) p.contacts_path = base_dir / *c;
    for (const char* key : {"pair_id_columns", "pair_force_columns", "timestep", "type_materials"})
      if (p.format != PackingFormat::liggghts && t.has(key))
        throw Error(t.place(key), "only for format = \"liggghts\"");
    p.timestep = t.integer("timestep", 0, std::numeric_limits<long long>::max());
    p.dem_youngs_modulus_Pa = t.positive_number("dem_youngs_modulus_Pa");
    if (auto nu = t.number("dem_poisson_ratio")) {
      if (!(*nu >= 0.0 && *nu < 0.5))
        throw Error(t.place("dem_poisson_ratio"), "must lie in [0, 0.5), got " + TableView::format(*nu));
      p.dem_poisson_ratio = nu;
    }
    for (const char* key : {"dem_youngs_modulus_Pa", "dem_poisson_ratio"})
      if (t.has(key) && (p.contacts_path || p.contact_force_N))
        throw Error(t.place(key), std::string("only for forces from the overlaps: this scene gives its forces (") +
                                      (p.contacts_path ? "contacts" : "contact_force_N") + ")");
    if (p.dem_poisson_ratio && !p.dem_youngs_modulus_Pa)
      throw Error(t.place("dem_poisson_ratio"), "goes with dem_youngs_modulus_Pa");
    if (t.has("pair_id_columns") || t.has("pair_force_columns")) {
      // Given columns replace the layout told by the column count; one of the two keys keeps the
      // default (pos id force) of the other.
      PairDumpColumns c;
      if (auto ids = t.integer_array("pair_id_columns")) {
        if (ids->size() != 2) throw Error(t.place("pair_id_columns"), "expected two column numbers (1-based)");
        c.id1 = static_cast<int>((*ids)[0]), c.id2 = static_cast<int>((*ids)[1]);
      }
      if (auto f = t.integer_array("pair_force_columns")) {
        if (f->size() != 1 && f->size() != 3)
          throw Error(t.place("pair_force_columns"), "expected one column (normal force) or three (force vector)");
        c.force.assign(f->begin(), f->end());
      }
      p.pair_columns = c;
    }
    if (t.has("type_materials")) p.type_materials = parse_type_materials(t);
  } else {
    if (t.has("contact_force_N"))
      throw Error(t.place("contact_force_N"), "a DEM packing computes its contact forces; drop this key");
    for (const char* key :
         {"lattice", "cells", "path", "contacts", "format", "timestep", "dem_youngs_modulus_Pa", "dem_poisson_ratio"})
      if (t.has(key)) throw Error(t.place(key), "not for source = \"dem\"");
    parse_dem_bed(t, p.bed);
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

Scene parse_scene(std::string_view toml_text, const std::string& source_name, const std::filesystem::path& base_dir) {
  const toml::value root = detail::parse_toml(toml_text, source_name);
  const TableView top(root, "", source_name);
  top.reject_unknown_keys(
      {"name", "packing", "dem", "solid", "gas", "liquid", "fluid", "conduction", "boundary", "correlations", "solve"});

  Scene scene;
  scene.source = source_name;
  if (const auto g = top.subtable("gas")) scene.materials.gases = detail::read_gases(*g, true);
  if (const auto l = top.subtable("liquid")) scene.materials.liquids = detail::read_liquids(*l, true);
  scene.name = top.string("name").value_or(std::filesystem::path(source_name).stem().string());

  const auto packing = top.subtable("packing");
  if (!packing) throw Error(source_name, "missing required table [packing]");
  parse_packing(*packing, base_dir, scene.packing);
  if (const auto d = top.subtable("dem")) {
    if (scene.packing.source != PackingSource::dem)
      throw Error(d->place("restitution"), "[dem] is only for source = \"dem\"");
    parse_dem_settings(*d, scene.packing.dem);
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
    for (const auto& [key, value] : solid->table().as_table())
      if (!value.is_table() &&
          !std::set<std::string>{"material", "hertz_radius", "density_kg_per_m3", "poisson_ratio", "youngs_modulus_Pa",
                                 "conductivity_W_per_mK", "heat_capacity_J_per_kgK", "friction_coefficient"}
               .count(key))
        throw Error(solid->place(key),
                    "unknown key (known keys: material, hertz_radius, a property of the material to "
                    "override: density_kg_per_m3, poisson_ratio, youngs_modulus_Pa, "
                    "conductivity_W_per_mK, heat_capacity_J_per_kgK, friction_coefficient; or a "
                    "[solid.NAME] table defining a material)");
    scene.materials.solids = detail::read_solids(*solid, true);
    for (const char* key : {"density_kg_per_m3", "poisson_ratio", "youngs_modulus_Pa", "conductivity_W_per_mK",
                            "heat_capacity_J_per_kgK", "friction_coefficient"})
      if (solid->has(key)) {
        const std::string k = key;
        const auto x = k == "poisson_ratio"          ? solid->number(key)
                       : k == "friction_coefficient" ? solid->non_negative_number(key)
                                                     : solid->positive_number(key);
        if (k == "poisson_ratio" && !(*x > -1.0 && *x < 0.5))
          throw Error(solid->place(key), "must lie in (-1, 0.5), got " + TableView::format(*x));
        scene.solid_overrides.emplace_back(key, *x);
      }
    scene.material = solid->string("material").value_or(scene.material);
    scene.models.hertz_radius =
        enum_key(*solid, "hertz_radius", hertz_radius_from_string).value_or(HertzRadius::textbook);
  }

  if (const auto fluid = top.subtable("fluid")) {
    const TableView& f = *fluid;
    moved_to_conduction(f, "gas_model");
    moved_to_conduction(f, "liquid_model");
    f.reject_unknown_keys({"gas", "pressure_Pa", "temperature_K", "accommodation", "kennard", "liquid", "saturation",
                           "filling_angle_deg", "max_filling_angle_deg"});
    FluidOptions& o = scene.fluid;
    o.gas = f.string("gas").value_or("vacuum");
    if (auto p = f.non_negative_number("pressure_Pa")) o.pressure_Pa = *p;
    if (o.gas == "vacuum" && f.has("pressure_Pa") && o.pressure_Pa > 0.0)
      throw Error(f.place("pressure_Pa"), "gas = \"vacuum\" has no pressure; name a gas or drop pressure_Pa");
    if (o.gas != "vacuum" && !f.has("pressure_Pa"))
      throw Error(f.place("pressure_Pa"), "missing: gas \"" + o.gas + "\" needs its pressure (0 means vacuum)");
    o.temperature_K = f.positive_number("temperature_K");
    o.accommodation = f.positive_number("accommodation");
    scene.models.kennard = enum_key(f, "kennard", kennard_form_from_string).value_or(KennardForm::kennard);
    o.liquid = f.string("liquid");
    o.saturation = f.number("saturation");
    o.filling_angle_deg = f.number("filling_angle_deg");
    o.max_filling_angle_deg = f.positive_number("max_filling_angle_deg").value_or(o.max_filling_angle_deg);
  }

  {
    std::unique_ptr<const ConductionModel> model = make_conduction_model("vargas2002");
    std::optional<InteriorModel> interior;
    if (const auto c = top.subtable("conduction")) {
      c->reject_unknown_keys({"model", "interior"});
      if (const auto name = c->string("model")) {
        try {
          model = make_conduction_model(*name);
        } catch (const Error& e) {
          throw Error(c->place("model"), e.what());
        }
      }
      interior = enum_key(*c, "interior", interior_model_from_string);
    }
    const ConductionModelInfo& info = model->info();
    scene.models.conduction = info.name;
    scene.models.interior = interior.value_or(info.default_interior);
  }

  const auto boundary = top.subtable("boundary");
  if (!boundary) throw Error(source_name, "missing required table [boundary]");
  {
    const TableView& b = *boundary;
    b.reject_unknown_keys({"kind", "axis", "hot_K", "cold_K", "R1_m", "R2_m", "layer_tolerance_m", "hot_layer_m",
                           "cold_layer_m", "layer_rule"});
    BoundarySpec& s = scene.boundary;
    s.kind = enum_key(b, "kind", boundary_kind_from_string).value_or(BoundaryKind::slab);
    s.axis = enum_key(b, "axis", axis_from_string).value_or(2);
    s.hot_K = b.positive_number("hot_K").value_or(s.hot_K);
    s.cold_K = b.positive_number("cold_K").value_or(s.cold_K);
    if (auto tol = b.positive_number("layer_tolerance_m")) s.layer_tolerance_m = *tol;
    if (auto h = b.positive_number("hot_layer_m")) s.hot_layer_m = *h;
    if (auto c = b.positive_number("cold_layer_m")) s.cold_layer_m = *c;
    s.layer_rule = enum_key(b, "layer_rule", layer_rule_from_string).value_or(LayerRule::automatic);
    if (s.kind == BoundaryKind::coaxial) {
      const auto r1 = b.positive_number("R1_m");
      const auto r2 = b.positive_number("R2_m");
      if (!r1) throw Error(b.place("R1_m"), "missing: coaxial needs the hot core radius");
      if (!r2) throw Error(b.place("R2_m"), "missing: coaxial needs the cold shell radius");
      s.R1_m = *r1;
      s.R2_m = *r2;
      for (const char* key : {"layer_tolerance_m", "hot_layer_m", "cold_layer_m", "layer_rule"})
        if (b.has(key)) throw Error(b.place(key), "only for kind = \"slab\"");
    } else {
      for (const char* key : {"R1_m", "R2_m"})
        if (b.has(key)) throw Error(b.place(key), "only for kind = \"coaxial\"");
    }
  }

  if (const auto c = top.subtable("correlations")) {
    c->reject_unknown_keys({"zbs_shape_factor", "zbs_flattening", "masamune_alpha", "masamune_film_ratio"});
    scene.correlations.zbs_shape_factor = c->positive_number("zbs_shape_factor").value_or(1.25);
    scene.correlations.zbs_flattening = c->non_negative_number("zbs_flattening").value_or(0.0077);
    scene.correlations.masamune_alpha = c->non_negative_number("masamune_alpha");
    scene.correlations.masamune_film_ratio = c->non_negative_number("masamune_film_ratio");
    if (scene.correlations.masamune_alpha.has_value() != scene.correlations.masamune_film_ratio.has_value())
      throw Error(c->place("masamune_alpha"), "Masamune-Smith needs both masamune_alpha and masamune_film_ratio");
  }

  if (const auto s = top.subtable("solve")) {
    s->reject_unknown_keys({"mode", "solver", "rtol", "atol", "t_end_s", "until_steady", "steady_tol", "output_times_s",
                            "initial_K", "dt_s", "explicit_form", "linear_solver", "max_steps", "probes",
                            "amg_tolerance", "amg_max_iterations", "ordering"});
    SolveOptions& o = scene.solve;
    o.mode = enum_key(*s, "mode", solve_mode_from_string).value_or(SolveMode::steady);
    o.solver = s->string("solver").value_or(o.solver);
    if (const std::string why = unknown_steady_solver(o.solver); !why.empty()) throw Error(s->place("solver"), why);
    if (auto tol = s->positive_number("amg_tolerance")) {
      if (*tol > 1e-8)
        throw Error(s->place("amg_tolerance"),
                    "must not exceed 1e-8 (a relative residual; looser ones leave the "
                    "energy balance above 1e-6, which is a failed solve), got " +
                        TableView::format(*tol));
      o.amg_tolerance = *tol;
    }
    if (auto it = s->integer("amg_max_iterations", 1, 1000000)) o.amg_max_iterations = static_cast<int>(*it);
    o.ordering = s->string("ordering").value_or(o.ordering);
    if (o.ordering != "rcm" && o.ordering != "natural")
      throw Error(s->place("ordering"), "unknown ordering \"" + o.ordering + "\" (known: rcm, natural)");
    o.rtol = s->positive_number("rtol").value_or(o.rtol);
    if (!(o.rtol >= 1e-15 && o.rtol <= 1e-2))
      throw Error(s->place("rtol"),
                  "must lie in [1e-15, 1e-2] (a relative tolerance; looser ones let BDF leave the "
                  "boundary temperatures' range), got " +
                      TableView::format(o.rtol));
    o.atol_K = s->positive_number("atol").value_or(o.atol_K);
    o.t_end_s = s->positive_number("t_end_s").value_or(0.0);
    if (!(o.t_end_s <= max_t_end_s))
      throw Error(s->place("t_end_s"),
                  "must not exceed 1e12 s (about 32 000 years), got " + TableView::format(o.t_end_s));
    if (s->has("until_steady")) {
      if (!s->raw("until_steady").is_boolean()) throw Error(s->place("until_steady"), "expected true or false");
      o.until_steady = s->raw("until_steady").as_boolean();
    }
    o.steady_tol = s->positive_number("steady_tol").value_or(o.steady_tol);
    if (s->has("output_times_s")) {
      const auto& v = s->raw("output_times_s");
      if (!v.is_array()) throw Error(s->place("output_times_s"), "expected an array of times in s");
      for (const auto& e : v.as_array()) {
        if (!(e.is_floating() || e.is_integer())) throw Error(s->place("output_times_s"), "expected numbers");
        const double t = e.is_floating() ? e.as_floating() : static_cast<double>(e.as_integer());
        if (!(t >= 0.0 && std::isfinite(t))) throw Error(s->place("output_times_s"), "times must be finite and >= 0");
        o.output_times_s.push_back(t);
      }
      std::sort(o.output_times_s.begin(), o.output_times_s.end());
    }
    o.initial_K = s->positive_number("initial_K");
    o.dt_s = s->positive_number("dt_s");
    o.explicit_form = s->string("explicit_form").value_or(o.explicit_form);
    if (o.explicit_form != "exponential" && o.explicit_form != "linear")
      throw Error(s->place("explicit_form"), "unknown form \"" + o.explicit_form + "\" (known: exponential, linear)");
    o.linear_solver = s->string("linear_solver").value_or(o.linear_solver);
    if (o.linear_solver != "auto" && o.linear_solver != "klu" && o.linear_solver != "gmres-cholmod" &&
        o.linear_solver != "gmres-amg")
      throw Error(s->place("linear_solver"),
                  "unknown \"" + o.linear_solver + "\" (known: auto, klu, gmres-cholmod, gmres-amg)");
    if (auto m = s->integer("max_steps", 1, 1'000'000'000'000LL)) o.max_steps = static_cast<long>(*m);
    if (auto probes = s->integer_array("probes"))
      for (long long i : *probes) {
        if (i < 0 || i > 2147483647LL) throw Error(s->place("probes"), "particle indices must be >= 0");
        o.probes.push_back(static_cast<int>(i));
      }
    if (o.mode != SolveMode::steady && !(o.t_end_s > 0.0) && !o.until_steady)
      throw Error(s->place("t_end_s"), "missing: a transient or explicit run needs t_end_s or until_steady = true");
    if (o.mode == SolveMode::explicit_tpd && !(o.t_end_s > 0.0))
      throw Error(s->place("t_end_s"), "missing: the explicit mode needs t_end_s (with until_steady, as its limit)");
    if (o.mode == SolveMode::steady)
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
    const auto model = make_conduction_model(s.models.conduction);
    const ConductionModelInfo& info = model->info();
    if (s.fluid.has_gas() && !info.has_gas_path)
      throw Error("[conduction] model",
                  "\"" + info.name + "\" has no gas path (" + info.validity +
                      "): run it in vacuum, or choose a model with a gas path (tpdnet models lists them)");
    if (s.fluid.liquid && !info.has_liquid_path)
      throw Error("[conduction] model",
                  "\"" + info.name + "\" has no liquid path: choose vargas2002 or gap_integral for liquid bridges");
  }
  if (!(s.boundary.hot_K > s.boundary.cold_K))
    throw Error("[boundary] hot_K",
                "hot_K = " + fmt(s.boundary.hot_K) + " must exceed cold_K = " + fmt(s.boundary.cold_K));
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
  if (s.solve.mode == SolveMode::transient && !(s.solve.atol_K > 0.0 && s.solve.atol_K <= 1e-2 * dT))
    throw Error("[solve] atol",
                "must lie in (0, 0.01 (hot_K - cold_K)] = (0, " + fmt(1e-2 * dT) + "] K, got " + fmt(s.solve.atol_K));
  if (s.packing.contact_force_N && !(*s.packing.contact_force_N > 0.0))
    throw Error("[packing] contact_force_N", "must be positive, got " + fmt(*s.packing.contact_force_N));
}

const std::vector<std::string>& sweepable_scene_keys() {
  static const std::vector<std::string> keys{"fluid.pressure_Pa", "fluid.temperature_K",     "fluid.accommodation",
                                             "fluid.saturation",  "fluid.filling_angle_deg", "packing.contact_force_N",
                                             "boundary.hot_K",    "boundary.cold_K"};
  return keys;
}

namespace {
// The field behind a sweepable key; an absent optional field is created.
double* scene_number(Scene& s, std::string_view key) {
  auto opt = [&](std::optional<double>& o) -> double* {
    if (!o) o = 0.0;
    return &*o;
  };
  if (key == "fluid.pressure_Pa") return &s.fluid.pressure_Pa;
  if (key == "fluid.temperature_K") return opt(s.fluid.temperature_K);
  if (key == "fluid.accommodation") return opt(s.fluid.accommodation);
  if (key == "fluid.saturation") return opt(s.fluid.saturation);
  if (key == "fluid.filling_angle_deg") return opt(s.fluid.filling_angle_deg);
  if (key == "packing.contact_force_N") return opt(s.packing.contact_force_N);
  if (key == "boundary.hot_K") return &s.boundary.hot_K;
  if (key == "boundary.cold_K") return &s.boundary.cold_K;
  std::string known;
  for (const auto& k : sweepable_scene_keys()) known += (known.empty() ? "" : ", ") + k;
  throw Error("parameter \"" + std::string(key) + "\"", "not a sweepable scene key (known: " + known + ")");
}
}  // namespace

void set_scene_number(Scene& scene, std::string_view key, double value) {
  if (!std::isfinite(value)) throw Error("parameter \"" + std::string(key) + "\"", "value is not finite");
  if (key == "fluid.pressure_Pa" && scene.fluid.gas == "vacuum")
    throw Error("parameter \"fluid.pressure_Pa\"",
                "the scene's gas is vacuum; name a gas in [fluid] to sweep its pressure");
  if (key == "fluid.saturation") scene.fluid.filling_angle_deg.reset();
  if (key == "fluid.filling_angle_deg") scene.fluid.saturation.reset();
  *scene_number(scene, key) = value;
  validate_scene(scene);
}

Scene load_scene(const std::filesystem::path& path) {
  detail::require_input_file(path, "scene file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string(), "cannot open scene file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(path.string(), "read error");
  return parse_scene(text.str(), path.string(), path.parent_path());
}

std::string_view default_scene_text() { return embedded::default_scene_toml; }

Scene default_scene() {
  Scene scene = parse_scene(embedded::default_scene_toml, "data/scenes/default.toml", "data/scenes");
  scene.packing.embedded = true;  // its packing files are compiled in too
  return scene;
}

}  // namespace tpdnet
