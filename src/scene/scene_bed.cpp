// Where a scene's packing and contact forces come from: lattice, CSV, LIGGGHTS dump, embedded file, DEM.
#include "scene/scene_bed.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>
#include <tuple>

#include "base/embedded_data.hpp"
#include "base/format.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/input/lammps_dump.hpp"

namespace tpdnet {

namespace {

// [packing] periodic_box_m: the CSV bed lives in the periodic box [0, L) per axis; centres outside it are
// wrapped in (a bed written with its images unwrapped is the same bed).
void apply_periodic_box(Packing& packing, const std::array<double, 3>& length_m, const std::string& source) {
  packing.box.periodic = {true, true, true};
  packing.box.lo_m = {0.0, 0.0, 0.0};
  for (std::size_t d = 0; d < 3; ++d) packing.box.length_m[d] = length_m[d];
  for (auto& particle : packing.particles) packing.box.wrap(particle.position_m);
  double r_max = 0.0;
  for (const auto& particle : packing.particles) r_max = std::max(r_max, particle.radius_m);
  for (std::size_t d = 0; d < 3; ++d) {
    if (!(length_m[d] > 4.0 * r_max))
      throw Error(source + ": [packing] periodic_box_m",
                  std::string("the box along ") + "xyz"[d] + " (" + detail::format_number(length_m[d], "%g") +
                      " m) is not more than two diameters of the largest sphere: a sphere would meet its own image");
  }
}

// The text of an embedded data file named by a path that ends in "packings/NAME".
std::string embedded_text(const std::filesystem::path& path) {
  const std::string wanted = path.lexically_normal().generic_string();
  for (const embedded::EmbeddedFile* f = embedded::files; f->path; ++f) {
    const std::string name = f->path;
    if (wanted.size() >= name.size() && wanted.compare(wanted.size() - name.size(), name.size(), name) == 0)
      return f->text;
  }
  throw Error(path.string(), "not among the files compiled into tpdnet");
}

}  // namespace

namespace {

// The scene's DEM bed settled with `solid`; the DEM's errors in the scene's terms.
dem::GeneratedBed generate_in_scene(const Scene& scene, const Solid& solid, const dem::SettleProgressFn& progress) {
  try {
    return dem::generate_bed(scene.packing.bed, solid, scene.packing.dem, progress);
  } catch (const Error& e) {
    throw error_in_scene(scene, e);
  }
}

// The settled bed whose core porosity is within the tolerance of [dem] target_porosity, found by bisection on
// the settling's friction coefficient in [0, 1]: friction holds a bed looser (frictionless spheres under a
// load pack densest). Each trial is a full settle of the same initial placement.
dem::GeneratedBed settle_to_porosity(const Scene& scene, Solid solid, const dem::SettleProgressFn& progress,
                                     FrictionTrials* trials) {
  const dem::DemSettings& settings = scene.packing.dem;
  const double target = *settings.target_porosity, tol = settings.target_porosity_tolerance;
  const std::string where = scene.source + ": [dem] target_porosity";
  if (scene.packing.bed.generator == dem::Generator::bed2d)
    throw Error(where, "only the coaxial3d and periodic3d generators have a core to measure the porosity in");
  int settles = 0;
  auto trial = [&](double friction) {
    dem::GeneratedBed bed;
    if (auto it = trials ? trials->find(friction) : FrictionTrials::iterator{}; trials && it != trials->end()) {
      bed = it->second;
    } else {
      solid.friction_coefficient = friction;
      bed = generate_in_scene(scene, solid, progress);
      ++settles;
      if (trials) (*trials)[friction] = bed;
    }
    if (!bed.summary.settle.converged)
      throw Error(scene.source + ": [dem]", "a settle of the porosity search (friction " +
                                                detail::format_number(friction, "%.3g") +
                                                ") did not converge within max_steps; raise max_steps");
    if (!bed.summary.core_porosity)
      throw Error(where,
                  "the bed is too small to have a core two diameters from every wall; add particles or widen "
                  "cylinder_radius_m");
    return bed;
  };
  auto done = [&](dem::GeneratedBed bed) {
    bed.summary.target_settles = settles;
    return bed;
  };
  auto porosity = [](const dem::GeneratedBed& b) { return *b.summary.core_porosity; };
  // Friction 1 first (the loosest bed, and the quickest settle); frictionless spheres (the slowest settle)
  // only when the bisection comes down to them.
  dem::GeneratedBed hi = trial(1.0);
  if (std::abs(porosity(hi) - target) <= tol) return done(std::move(hi));
  if (target > porosity(hi))
    throw Error(where, detail::format_number(target, "%.4g") +
                           " is out of reach: friction 1 settles to a core porosity "
                           "of " +
                           detail::format_number(porosity(hi), "%.4g") + ", the loosest this packer makes");
  double f_lo = 0.0, f_hi = 1.0;
  bool lo_known = false;  // porosity(f_lo) <= target is established
  dem::GeneratedBed best = std::move(hi);
  for (int k = 0; k < 10; ++k) {
    const double f = !lo_known && f_hi <= 1.0 / 16.0 ? 0.0 : 0.5 * (f_lo + f_hi);
    dem::GeneratedBed mid = trial(f);
    const double e = porosity(mid);
    if (std::abs(e - target) <= tol) return done(std::move(mid));
    if (f == 0.0 && e > target)
      throw Error(where, detail::format_number(target, "%.4g") +
                             " is out of reach: frictionless spheres settle to a "
                             "core porosity of " +
                             detail::format_number(e, "%.4g") + ", the densest this packer makes");
    if (std::abs(e - target) < std::abs(porosity(best) - target)) best = mid;
    if (e < target)
      f_lo = f, lo_known = true;
    else
      f_hi = f;
  }
  throw Error(where, detail::format_number(target, "%.4g") + " was not reached within " +
                         detail::format_number(tol, "%g") + " in " + std::to_string(settles) +
                         " settles (closest: " + detail::format_number(porosity(best), "%.4g") + " at friction " +
                         detail::format_number(best.summary.friction, "%.3g") +
                         "): the porosity does not follow the friction smoothly here; try another seed or tolerance");
}

}  // namespace

dem::GeneratedBed settle_scene_bed(const Scene& scene, const MaterialLibrary& materials,
                                   const dem::SettleProgressFn& progress, FrictionTrials* trials) {
  // The scene's own materials and [solid] overrides (friction, modulus, density) apply to the settling too.
  const MaterialLibrary library = with_scene_materials(materials, scene);
  const dem::DemSettings& settings = scene.packing.dem;
  dem::GeneratedBed bed = settings.target_porosity
                              ? settle_to_porosity(scene, library.solid(scene.material), progress, trials)
                              : generate_in_scene(scene, library.solid(scene.material), progress);
  const dem::SettleReport& r = bed.summary.settle;
  if (!r.converged)
    throw Error(scene.source + ": [dem]",
                "the bed did not settle within max_steps = " + std::to_string(scene.packing.dem.stop.max_steps) +
                    " (kinetic ratio " + detail::format_number(r.kinetic_ratio, "%.3g") + ", force ratio " +
                    detail::format_number(r.force_ratio, "%.3g") + ", piston " +
                    detail::format_number(r.piston_force_N, "%.5g") + " N of " +
                    detail::format_number(r.load_N, "%.5g") + " N); raise max_steps or loosen the criteria");
  return bed;
}

SceneBed make_scene_bed(const Scene& scene, const MaterialLibrary& materials, const dem::SettleProgressFn& progress) {
  const PackingOptions& p = scene.packing;
  SceneBed out;
  switch (p.source) {
    case PackingSource::lattice:
      out.packing =
          scene.boundary.kind == BoundaryKind::periodic
              ? make_periodic_lattice(p.lattice, p.cells, p.radius_m, scene.material, p.spacing_m.value_or(0.0))
              : make_lattice(p.lattice, p.cells, p.radius_m, scene.material, p.spacing_m.value_or(0.0));
      break;
    case PackingSource::dem: {
      dem::GeneratedBed bed = settle_scene_bed(scene, materials, progress);
      out.packing = std::move(bed.packing);
      out.contact_forces = std::move(bed.contacts);
      out.dem = std::move(bed.summary);
      break;
    }
    case PackingSource::file:
      // A missing file is named by the scene key that gave it and the path it resolved to.
      for (const auto& [key, path, embedded] :
           {std::tuple{"path", std::optional<std::filesystem::path>(p.path), p.embedded},
            std::tuple{"contacts", p.contacts_path, p.contacts_embedded}})
        if (path && !embedded && !std::filesystem::exists(*path))
          throw Error(scene.source + ": [packing] " + key,
                      "no such file: " + path->string() + " (a path is relative to the scene file's folder)");
      if (p.format == PackingFormat::liggghts) {
        if (p.embedded) throw Error(scene.source, "embedded packings are CSV files");
        LammpsAtoms atoms = read_lammps_atom_dump(p.path, scene.material, p.timestep, p.type_materials);
        out.dump = DumpRecord{p.path, p.contacts_path, atoms.timestep, atoms.snapshots, {}, atoms.type_counts};
        if (p.contacts_path) {
          PairDump pairs = read_lammps_pair_dump(*p.contacts_path, atoms, p.pair_columns);
          out.contact_forces = std::move(pairs.forces);
          out.dump->pair_layout = pairs.layout;
        }
        if (p.type_materials.empty() && atoms.type_counts.size() > 1)
          out.warnings.push_back(p.path.string() + ": the atoms are of " + std::to_string(atoms.type_counts.size()) +
                                 " types, all read as [solid] material = \"" + scene.material +
                                 "\": give each type its solid with [packing] type_materials = { 1 = \"...\", ... }");
        out.packing = std::move(atoms.packing);
      } else if (p.embedded || p.contacts_embedded) {
        if (p.contacts_path && p.embedded != p.contacts_embedded)
          throw Error(scene.source + ": [packing] contacts",
                      "the packing and its contacts are both files compiled into tpdnet (\"embedded:...\") or neither");
        out.packing = read_packing_csv_text(embedded_text(p.path), p.path.string(), scene.material);
        if (p.contacts_path)
          out.contact_forces = read_contact_forces_csv_text(embedded_text(*p.contacts_path), p.contacts_path->string(),
                                                            out.packing.size());
      } else {
        out.packing = read_packing_csv(p.path, scene.material);
        if (p.contacts_path) out.contact_forces = read_contact_forces_csv(*p.contacts_path, out.packing.size());
      }
      if (p.periodic_box_m) apply_periodic_box(out.packing, *p.periodic_box_m, scene.source);
      break;
  }
  return out;
}

}  // namespace tpdnet
