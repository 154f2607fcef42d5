// The steady k_eff pipeline for one scene, and its re-use across the points of a sweep.
#include "tpdnet/run/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "base/format.hpp"
#include "network/renumber.hpp"
#include "scene/scene_bed.hpp"
#include "solvers/parallel.hpp"
#include "solvers/solver_rule.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/network/bed_network.hpp"
#include "tpdnet/physics/correlations.hpp"
#include "tpdnet/physics/liquid_models.hpp"
#include "tpdnet/run/uniform_medium.hpp"
#include "tpdnet/tessellation/face_pairs.hpp"

namespace tpdnet {

namespace {

// The scene's conduction model, with radical_face's factor held where the scene holds it.
std::unique_ptr<const ConductionModel> scene_conduction_model(const ModelChoice& m, int dimension) {
  if (m.face_factor_base && m.face_factor_outside)
    return make_radical_face_model(*m.face_factor_base, *m.face_factor_outside,
                                   m.face_factor_outside_squared.value_or(0.0));
  return make_conduction_model(conduction_model_for(m.conduction, dimension));
}

class Stopwatch {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

std::string fmt(const char* format, double x) { return detail::format_number(x, format); }

// A steady solution whose hot and cold heat flows disagree by more than this is a solver failure.
constexpr double max_energy_balance = 1e-6;

// Runs `f`; an input error comes back in the scene's terms (error_in_scene), so every message says
// where the problem is.
template <class F>
auto in_scene(const Scene& scene, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Error& e) {
    throw error_in_scene(scene, e);
  }
}

// Forces from overlaps that no gravity could explain: the median contact force above the weight of the
// whole bed (a DEM run with a softened modulus read at the real one makes every force far too large).
std::optional<std::string> implausible_overlap_forces(const Packing& packing, const std::vector<const Solid*>& solids,
                                                      const std::vector<Contact>& contacts, bool modulus_given) {
  std::vector<double> f;
  for (const Contact& c : contacts)
    if (c.force_N > 0.0) f.push_back(c.force_N);
  if (f.size() < 10) return std::nullopt;
  std::nth_element(f.begin(), f.begin() + static_cast<std::ptrdiff_t>(f.size() / 2), f.end());
  const double median_N = f[f.size() / 2];
  double weight_N = 0.0;
  for (const Particle& p : packing.particles)
    weight_N +=
        solids[static_cast<std::size_t>(p.material)]->density_kg_per_m3 * sphere_volume_m3(p.radius_m) * 9.80665;
  if (!(median_N > weight_N)) return std::nullopt;
  return "the median contact force from the overlaps, " + detail::format_number(median_N, "%.3g") +
         " N, exceeds the weight of the whole bed, " + detail::format_number(weight_N, "%.3g") + " N" +
         (modulus_given ? " (with [packing] dem_youngs_modulus_Pa): is that the modulus the overlaps were made with?"
                        : ": were the overlaps made with a softened modulus? give it as [packing] "
                          "dem_youngs_modulus_Pa (forces scale with it)");
}

// Diffusion keeps every temperature between the lowest and highest of the boundary and initial values;
// a solution that leaves that range by more than the tolerances allow is a numerical failure.
// `start` is the uniform initial state as T - T_cold (TimeSpan::initial_rise_K).
void check_maximum_principle(const Scene& scene, double start, TransientResult& series) {
  if (!series.ok()) return;
  const double dT = scene.boundary.hot_K - scene.boundary.cold_K;
  const double lo = std::min(0.0, start), hi = std::max(dT, start);
  const double slack = 1e-3 * dT + 10.0 * scene.solve.atol_K;
  auto check = [&](const std::vector<double>& rise_K, double t_s) {
    for (double x : rise_K)
      if (!(x >= lo - slack && x <= hi + slack)) {
        series.status = SolveStatus::failed;
        series.message = "at t = " + fmt("%g", t_s) + " s a temperature of " + fmt("%.6g", scene.boundary.cold_K + x) +
                         " K lies outside [" + fmt("%.6g", scene.boundary.cold_K + lo) + ", " +
                         fmt("%.6g", scene.boundary.cold_K + hi) +
                         "] K, the range of the boundary and initial temperatures: the integration is not accurate "
                         "(tighten rtol/atol, or shorten dt_s)";
        return false;
      }
    return true;
  };
  for (std::size_t k = 0; k < series.snapshots.size(); ++k)
    if (!check(series.snapshots[k], series.snapshot_times_s[k])) return;
  check(series.final_rise_K, series.t_final_s);
}

std::vector<const Solid*> resolve_solids(const Packing& packing, const MaterialLibrary& materials, const Scene& scene) {
  std::vector<const Solid*> solids;
  for (const auto& name : packing.material_names) {
    if (!materials.has_solid(name)) {
      const std::string known = detail::join(materials.solid_names());
      bool typed = false;
      for (const auto& [type, solid] : scene.packing.type_materials) typed = typed || solid == name;
      const std::string where = typed                    ? scene.source + ": [packing] type_materials"
                                : name == scene.material ? scene.source + ": [solid] material"
                                                         : scene.packing.path.string() + ": material column";
      throw Error(where, "unknown solid \"" + name + "\" (known: " + known + ")");
    }
    solids.push_back(&materials.solid(name));
  }
  return solids;
}

// Bounding box volume of the spheres minus their volume, and the mean radius.
struct BedVolumes {
  double void_m3 = 0.0;
  double mean_radius_m = 0.0;
};

BedVolumes bed_volumes(const Packing& packing) {
  double spheres = 0.0, r_sum = 0.0;
  for (const auto& p : packing.particles) {
    spheres += sphere_volume_m3(p.radius_m);
    r_sum += p.radius_m;
  }
  return {sphere_bounding_box(packing).volume() - spheres, r_sum / static_cast<double>(packing.size())};
}

// Fraction of pairs of bridges on one particle that overlap: contacts whose directions are theta apart
// merge when 2 phi > theta (DESIGN.md 3.3).
double merged_bridge_fraction(const Packing& packing, const std::vector<Contact>& contacts, double phi) {
  std::vector<std::vector<Vec3>> dirs(packing.size());
  for (const auto& c : contacts) {
    const auto& a = packing.particles[static_cast<std::size_t>(c.i)].position_m;
    const auto& b = packing.particles[static_cast<std::size_t>(c.j)].position_m;
    Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double n = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (double& x : u) x /= n;
    dirs[static_cast<std::size_t>(c.i)].push_back(u);
    dirs[static_cast<std::size_t>(c.j)].push_back({-u[0], -u[1], -u[2]});
  }
  double pairs = 0.0, merged = 0.0;
  const double cos_limit = std::cos(2.0 * phi);
  for (const auto& d : dirs)
    for (std::size_t p = 0; p < d.size(); ++p)
      for (std::size_t q = p + 1; q < d.size(); ++q) {
        pairs += 1.0;
        merged += (d[p][0] * d[q][0] + d[p][1] * d[q][1] + d[p][2] * d[q][2]) > cos_limit;
      }
  return pairs > 0.0 ? merged / pairs : 0.0;
}

// An Error from evaluating [fluid] `key`, named by the scene and the key.
template <class F>
auto at_fluid_key(const Scene& scene, const std::string& key, F&& compute) -> decltype(compute()) {
  try {
    return compute();
  } catch (const Error& e) {
    throw Error(scene.source + ": [fluid] " + key, e.what());
  }
}

}  // namespace

std::unique_ptr<SteadyProblem> make_steady_problem(const Scene& scene, const Network& network,
                                                   const std::string& solver, int dimension) {
  IterativeOptions iterative;
  iterative.tolerance = scene.solve.amg_tolerance;
  iterative.max_iterations = scene.solve.amg_max_iterations;
  iterative.strong_threshold = dimension == 2 ? 0.25 : 0.5;
  return std::make_unique<SteadyProblem>(network, solver, FactorReuse{true, 1e-14, 30}, iterative,
                                         scene.solve.ordering);
}

FluidReport scene_gas(const Scene& scene, const MaterialLibrary& materials) {
  FluidReport report;
  const FluidOptions& f = scene.fluid;
  const double T = scene.fluid_temperature_K();
  report.gas = f.gas;
  report.pressure_Pa = f.pressure_Pa;
  report.temperature_K = T;
  auto at_key = [&](const std::string& key, auto&& compute) -> decltype(auto) {
    return at_fluid_key(scene, key, compute);
  };
  if (f.gas != "vacuum") {
    const Gas& g = at_key("gas", [&]() -> const Gas& { return materials.gas(f.gas); });
    const double acc = f.accommodation.value_or(g.accommodation);
    if (!(acc > 0.0))
      throw Error(scene.source + ": [fluid] accommodation",
                  "no accommodation coefficient is on record for " + f.gas + "; set one in (0, 1]");
    report.accommodation = acc;
    report.gas_conductivity_W_per_mK =
        at_key("temperature_K", [&] { return g.conductivity_W_per_mK.at(T, f.gas + " conductivity"); });
    if (f.has_gas()) {
      report.mean_free_path_m = gas::mean_free_path_m(T, f.pressure_Pa, g.molecular_diameter_m);
      report.jump_distance_m = gas::temperature_jump_distance_m(scene.models.kennard, acc, acc, g.heat_capacity_ratio,
                                                                g.prandtl, report.mean_free_path_m);
      // At a vanishing pressure with a vanishing accommodation M overflows: no finite jump is left to report
      // (the gas conducts nothing either way); the user is told which keys did it instead of a bad number.
      if (!std::isfinite(report.jump_distance_m))
        throw Error(scene.source + ": [fluid] pressure_Pa",
                    "pressure_Pa = " + fmt("%.3g", f.pressure_Pa) + " with accommodation " + fmt("%.3g", acc) +
                        " gives a temperature-jump distance beyond any floating-point number (mean free path " +
                        fmt("%.3g", report.mean_free_path_m) +
                        " m): the gas conducts nothing there; use gas = \"vacuum\" for that limit");
    }
  }
  return report;
}

namespace {

// Evaluates the scene's gas and liquid for the conductance models. Nothing is computed for vacuum or a
// dry bed.
ConductanceOptions resolve_fluid(const Scene& scene, const MaterialLibrary& materials, const Packing& packing,
                                 const std::vector<Contact>& contacts, FluidReport& report,
                                 std::vector<std::string>& warnings) {
  ConductanceOptions options;
  options.interior = scene.models.interior;
  options.hertz_radius = scene.models.hertz_radius;
  const FluidOptions& f = scene.fluid;
  const double T = scene.fluid_temperature_K();
  report = scene_gas(scene, materials);
  if (f.has_gas()) options.gas = GasPath{report.gas_conductivity_W_per_mK, report.jump_distance_m};
  auto at_key = [&](const std::string& key, auto&& compute) -> decltype(auto) {
    return at_fluid_key(scene, key, compute);
  };
  if (f.liquid) {
    const Liquid& l = at_key("liquid", [&]() -> const Liquid& { return materials.liquid(*f.liquid); });
    report.liquid = *f.liquid;
    report.liquid_conductivity_W_per_mK =
        at_key("temperature_K", [&] { return l.conductivity_W_per_mK.at(T, *f.liquid + " conductivity"); });
    const BedVolumes v = bed_volumes(packing);
    const double max_phi = f.max_filling_angle_deg * std::numbers::pi / 180.0;
    const double n_contacts = static_cast<double>(contacts.size());
    double phi = 0.0;
    if (f.filling_angle_deg) {
      phi = *f.filling_angle_deg * std::numbers::pi / 180.0;
      report.saturation = liquid::saturation_from_filling_angle(phi, v.mean_radius_m, n_contacts, v.void_m3);
    } else {
      phi = at_key("saturation", [&] {
        return liquid::filling_angle_from_saturation(*f.saturation, v.mean_radius_m, n_contacts, v.void_m3, max_phi);
      });
      report.saturation = *f.saturation;
    }
    report.filling_angle_deg = phi * 180.0 / std::numbers::pi;
    report.merged_bridge_fraction = merged_bridge_fraction(packing, contacts, phi);
    if (report.merged_bridge_fraction > 0.0)
      warnings.push_back(fmt("%.3g", 100.0 * report.merged_bridge_fraction) +
                         "% of neighbouring bridge pairs overlap at filling angle " +
                         fmt("%.3g", report.filling_angle_deg) +
                         " deg: the bed is past the pendular regime there, and the bridge model over-counts liquid");
    options.liquid = LiquidPath{report.liquid_conductivity_W_per_mK, phi};
  }
  return options;
}

bool same_topology(const Network& net, const std::vector<std::pair<int, int>>& edges) {
  if (net.edges.size() != edges.size()) return false;
  for (std::size_t k = 0; k < edges.size(); ++k)
    if (net.edges[k].i != edges[k].first || net.edges[k].j != edges[k].second) return false;
  return true;
}

}  // namespace

Packing make_scene_packing(const Scene& scene, const MaterialLibrary& materials) {
  return make_scene_bed(scene, with_scene_materials(materials, scene)).packing;
}

namespace {
MaterialLibrary scene_library(const MaterialLibrary& materials, const Scene& scene) {
  try {
    return with_scene_materials(materials, scene);
  } catch (const Error& e) {
    throw Error(scene.source + ": [solid] material", e.what());
  }
}
}  // namespace

SceneRunner::SceneRunner(const Scene& base, const MaterialLibrary& materials, const dem::SettleProgressFn& progress,
                         std::size_t expected_solves)
    : materials_(scene_library(materials, base)), expected_solves_(expected_solves) {
  Stopwatch clock;
  if (base.packing.source == PackingSource::dem && !materials_.has_solid(base.material))
    resolve_solids(Packing{{}, {base.material}, {}}, materials_, base);  // throws naming [solid] material
  // The bed first: as arguments of one call, the lap could be taken before the bed is read.
  SceneBed bed = make_scene_bed(base, materials_, progress);
  const double bed_s = clock.lap();
  set_up(base, std::move(bed), bed_s);
}

SceneRunner::SceneRunner(const Scene& base, const MaterialLibrary& materials, Packing packing,
                         std::optional<std::vector<ContactForce>> contact_forces, std::size_t expected_solves)
    : materials_(scene_library(materials, base)), expected_solves_(expected_solves) {
  Stopwatch clock;
  validate_packing(packing, base.source + ": the given packing");
  if (contact_forces) validate_contact_forces(*contact_forces, packing.size(), base.source + ": the given contacts");
  SceneBed bed;
  bed.packing = std::move(packing);
  bed.contact_forces = std::move(contact_forces);
  set_up(base, std::move(bed), clock.lap());
}

void SceneRunner::set_up(const Scene& base, SceneBed bed, double bed_s) {
  Stopwatch clock;
  bed_.dem = bed.dem;
  bed_.dump = bed.dump;
  bed_.contact_file = std::move(bed.contact_forces);
  // Renumber along a Morton curve for locality: before the contact search when contacts are searched;
  // after reading them when they come from a file (so that its errors name the file's own indices).
  std::vector<int> order;
  const bool renumber = base.packing.renumber && bed.packing.size() > 1;
  if (renumber && !bed_.contact_file) {
    order = morton_order(bed.packing);
    bed.packing = reorder_packing(bed.packing, order);
  }
  auto packing = std::make_shared<Packing>(std::move(bed.packing));
  solids_ = resolve_solids(*packing, materials_, base);
  bed_.warnings.insert(bed_.warnings.end(), bed.warnings.begin(), bed.warnings.end());
  for (const auto& name : packing->material_names)
    if (name != base.material && base.packing.type_materials.empty()) {
      std::size_t n = 0;
      const int m = static_cast<int>(&name - packing->material_names.data());
      for (const auto& p : packing->particles) n += p.material == m;
      bed_.warnings.push_back("the packing's material column names \"" + name + "\" for " + std::to_string(n) +
                              " particles: there it overrides the scene's [solid] material = \"" + base.material +
                              "\"");
    }
  bed_.times.packing_s = bed_s + clock.lap();

  ForceSource forces;
  forces.uniform_force_N = base.packing.contact_force_N;
  forces.hertz_radius = base.models.hertz_radius;
  forces.file = bed_.contact_file;
  forces.overlap_youngs_modulus_Pa = base.packing.dem_youngs_modulus_Pa;
  forces.overlap_poisson_ratio = base.packing.dem_poisson_ratio;
  forces.file_name = base.packing.source == PackingSource::dem ? base.source + ": the settled DEM bed's contacts"
                     : base.packing.contacts_path              ? base.packing.contacts_path->string()
                                                               : "contact file";
  std::vector<Contact> contacts =
      in_scene(base, [&] { return make_contacts(*packing, solids_, forces, base.packing.contact_tolerance); });
  check_overlaps(*packing, contacts, order, base.source + ": packing");
  if (!forces.file && !forces.uniform_force_N) {
    if (auto w =
            implausible_overlap_forces(*packing, solids_, contacts, base.packing.dem_youngs_modulus_Pa.has_value()))
      bed_.warnings.push_back(*w);
  }
  if (renumber && bed_.contact_file) {
    order = morton_order(*packing);
    packing = std::make_shared<Packing>(reorder_packing(*packing, order));
    contacts = reorder_contacts(contacts, order);
    bed_.contact_file = reorder_contact_forces(*bed_.contact_file, order);
  }
  bed_.packing = packing;
  if (!order.empty()) bed_.input_index = std::make_shared<const std::vector<int>>(std::move(order));
  bed_.contacts = std::make_shared<const std::vector<Contact>>(std::move(contacts));
  bed_.contacts_force_N = base.packing.contact_force_N;
  bed_.boundary = in_scene(base, [&] { return assign_boundary(*bed_.packing, base.boundary); });
  if (base.boundary.kind == BoundaryKind::coaxial) mark_set_layers(bed_.boundary, *bed_.contacts);
  if (base.boundary.kind == BoundaryKind::slab)
    for (const auto& [name, cover] :
         {std::pair{"hot", bed_.boundary.summary.hot_coverage}, std::pair{"cold", bed_.boundary.summary.cold_coverage}})
      if (cover < min_layer_coverage)
        bed_.warnings.push_back(std::string("the ") + name + " set covers " +
                                detail::format_number(100.0 * cover, "%.0f") +
                                "% of the bed's footprint seen along the slab axis: k_eff assumes the heat enters "
                                "and leaves over the whole cross-section (widen the layer: [boundary] " +
                                name + "_layer_m, or layer_rule = \"surface\")");
  bed_.times.contacts_s = clock.lap();
  bed_.dimension = bed_dimension(*bed_.packing);
  bed_.porosity = bed_porosity(*bed_.packing, base.boundary, bed_.boundary, bed_.dimension);
  if (bed_.porosity.empty_cross_section > 0.1)
    bed_.warnings.push_back(
        "the slab's region is the bed's bounding box, but " +
        detail::format_number(100.0 * bed_.porosity.empty_cross_section, "%.0f") +
        "% of its cross-section normal to the axis lies outside the spheres' convex hull: the bed does not fill a "
        "box (a cylinder leaves its corners, 21%), so its porosity (" +
        detail::format_number(bed_.porosity.porosity, "%.3f") +
        ") and the k_eff over the box's cross-section are of a region the bed does not fill (k_eff too low); "
        "for a cylindrical bed use [boundary] kind = \"coaxial\", or cut the bed to a box");
  model_ = scene_conduction_model(base.models, bed_.dimension);
  // Near neighbours apart carry gas in the models that reach them (never in vacuum).
  std::vector<Contact> near;
  if (model_->info().uses_faces && base.fluid.gas != "vacuum") {
    if (bed_.dimension != 3)
      throw Error(base.source + ": [conduction] model",
                  "\"" + model_->info().name +
                      "\" works on the faces of a 3-D bed's tessellation; this bed is one "
                      "particle deep (choose another model for 2-D beds)");
    tessellation::FacePairs fp = in_scene(base, [&] {
      return tessellation::face_pairs(*bed_.packing, *bed_.contacts, tessellation::bed_region(*bed_.packing));
    });
    near = std::move(fp.apart);
    bed_.faces = std::make_shared<const std::vector<FaceShape>>(std::move(fp.faces));
  } else if (model_->info().has_near_pairs && base.fluid.gas != "vacuum") {
    const ConductionModel& model = *model_;
    near = find_near_pairs(*bed_.packing, *bed_.contacts,
                           [&](double ri, double rj) { return model.near_cutoff_gap_m(ri, rj); });
  }
  // A face model's sets conduct as if isothermal (as the resolve holds them), in vacuum as in a gas: their
  // contacts carry no resistance of the held sphere's own. A periodic cell's pinned particle is no set.
  if (model_->info().uses_faces && bed_.boundary.periodic_axis < 0) {
    bed_.held.resize(bed_.boundary.role.size());
    for (std::size_t i = 0; i < bed_.held.size(); ++i) bed_.held[i] = bed_.boundary.role[i] != NodeRole::free;
  }
  bed_.near = std::make_shared<const std::vector<Contact>>(std::move(near));
  // The faces' geometry work once for all the solves a sweep or a Python Model expects (a single run does
  // without: it would only cost the memory).
  if (bed_.faces && expected_solves_ > 1) {
    bed_.face_nodes = face_quadrature(*model_, *bed_.packing, *bed_.contacts, *bed_.near, *bed_.faces);
    if (!bed_.face_nodes)  // the face models all keep points: none means over the budget
      bed_.warnings.push_back(
          "the faces' quadrature points would take more than " + std::to_string(face_quadrature_budget_bytes >> 20) +
          " MiB on this bed, so they are not kept between solves: each point of the sweep (or query of the "
          "Model) integrates every face again, as a single run does");
  }
  bed_.times.near_pairs_s = clock.lap();
  if (base.boundary.normalize) {  // a property of the bed and its sets: once for every point of a sweep
    const KnownFaces known = bed_.faces ? KnownFaces{bed_.near.get(), bed_.faces.get()} : KnownFaces{};
    bed_.uniform_medium_ratio = in_scene(
        base, [&] { return uniform_medium_ratio(*bed_.packing, *bed_.contacts, base.boundary, bed_.boundary, known); });
    bed_.times.uniform_medium_s = clock.lap();
  }
}

std::unique_ptr<SceneRunner> SceneRunner::sibling(const Scene& base) const {
  std::unique_ptr<SceneRunner> s(new SceneRunner());
  s->materials_ = materials_;
  s->solids_ = resolve_solids(*bed_.packing, s->materials_, base);  // into its own library
  s->model_ = scene_conduction_model(base.models, bed_.dimension);
  s->bed_ = bed_;
  s->expected_solves_ = expected_solves_;
  s->setup_reported_ = true;  // the set-up's times belong to this runner's results
  return s;
}

std::shared_ptr<const std::vector<Contact>> SceneRunner::contacts_for(const Scene& scene) {
  if (scene.packing.contact_force_N == bed_.contacts_force_N) return bed_.contacts;
  if (!scene.packing.contact_force_N || !bed_.contacts_force_N)
    throw Error("sweep", "packing.contact_force_N can only vary when the scene sets it");
  auto changed = std::make_shared<std::vector<Contact>>(*bed_.contacts);
  for (Contact& c : *changed) c.force_N = *scene.packing.contact_force_N;
  return changed;
}

NetworkPart SceneRunner::network_part(const Scene& scene) const {
  if (!distribute_network_ || scene.solve.mode != SolveMode::steady || parallel::size() < 2) return {};
  // The rule's choice for the most free nodes the bed can have (pruning only removes some): AMG beyond a
  // size, so no AMG here means none after pruning either.
  const std::size_t free_at_most =
      bed_.packing->size() - bed_.boundary.summary.hot_count - bed_.boundary.summary.cold_count;
  const SolverChoice likely = choose_steady_solver(scene.solve.solver, bed_.dimension, free_at_most, expected_solves_);
  return likely.solver == "amg" ? NetworkPart{parallel::size(), parallel::rank()} : NetworkPart{};
}

Network SceneRunner::network_for(const std::shared_ptr<const std::vector<Contact>>& pairs,
                                 const ContactConductances& conductances, const Scene& scene, NetworkPart part) {
  // The nodes, roles and edges depend only on which pairs conduct: when that set is the last network's
  // (the points of a sweep, a model's changes), its structure is kept and only the weights are refilled.
  std::vector<unsigned char> conducting(conductances.per_contact.size());
  for (std::size_t k = 0; k < conducting.size(); ++k) conducting[k] = conductances.per_contact[k].total_W_per_K() > 0.0;
  if (network_ && pairs == network_pairs_ && conducting == network_conducting_ && part == network_part_) {
    Network net = *network_;
    for (NetworkEdge& e : net.edges) e.H = conductances.per_contact[static_cast<std::size_t>(e.contact)];
    net.hot_K = scene.boundary.hot_K;
    net.cold_K = scene.boundary.cold_K;
    return net;
  }
  Network net = build_network(*bed_.packing, solids_, *pairs, conductances, bed_.boundary, scene.boundary.hot_K,
                              scene.boundary.cold_K, part);
  // The copy kept for the next solve is the size of the network itself (135 MB of a 1e6 bed's 1.05 GB
  // peak): a single run does without it.
  if (expected_solves_ > 1) {
    network_ = net;
    network_part_ = part;
    network_pairs_ = pairs;
    network_conducting_ = std::move(conducting);
  }
  return net;
}

RunResult SceneRunner::solve(const Scene& scene, const std::shared_ptr<const std::vector<Contact>>& contacts,
                             bool with_fluid) {
  Stopwatch clock;
  RunResult out;
  out.packing = bed_.packing;
  out.input_index = bed_.input_index;
  out.dem = bed_.dem;
  out.dump = bed_.dump;
  out.boundary = bed_.boundary.summary;
  out.contacts = contacts;
  out.conduction_model = model_->info().name;
  out.warnings = bed_.warnings;
  out.interior = scene.models.interior;
  out.porosity = bed_.porosity;
  out.uniform_medium_ratio = bed_.uniform_medium_ratio;
  ConductanceOptions options = resolve_fluid(scene, materials_, *bed_.packing, *contacts, out.fluid, out.warnings);
  if (!with_fluid) {
    options.gas.reset();
    options.liquid.reset();
  }
  options.model = model_.get();
  options.bed.porosity = bed_.porosity.porosity;
  options.input_row = bed_.input_index.get();
  // The pairs: the contacts, then the near pairs when a gas is on.
  std::shared_ptr<const std::vector<Contact>> pairs = contacts;
  out.near_pairs = std::make_shared<const std::vector<Contact>>();
  if (options.gas && !bed_.near->empty()) {
    out.near_pairs = bed_.near;
    if (pairs_cache_.first != contacts) {
      auto joined = std::make_shared<std::vector<Contact>>(*contacts);
      joined->insert(joined->end(), bed_.near->begin(), bed_.near->end());
      pairs_cache_ = {contacts, std::move(joined)};
    }
    pairs = pairs_cache_.second;
  }
  options.touching_pairs = contacts->size();
  if (options.gas) options.faces = bed_.faces.get();
  if (options.gas && bed_.face_nodes) {
    options.face_nodes = bed_.face_nodes.get();
    face_columns_.resize(bed_.face_nodes->size());  // this runner's own: a sibling on another thread has its own
    options.face_columns = &face_columns_;
  }
  if (!bed_.held.empty()) options.held = &bed_.held;
  if (options.gas && bed_.packing->material_names.size() == 1) {
    const std::string note =
        model_->validity_warning(solids_.front()->conductivity_W_per_mK / options.gas->conductivity_W_per_mK);
    if (!note.empty()) out.warnings.push_back(note);
  }
  const bool same_radii = pairs == radii_pairs_ && options.hertz_radius == radii_law_;
  if (same_radii) options.contact_radius_m = &radii_m_;
  out.conductances = in_scene(scene, [&] { return compute_conductances(*bed_.packing, solids_, *pairs, options); });
  if (!same_radii && expected_solves_ > 1) {  // kept for the next solve (none in a single run)
    radii_pairs_ = pairs;
    radii_law_ = options.hertz_radius;
    radii_m_ = out.conductances.contact_radius_m;
  }
  out.max_biot = out.conductances.max_biot;
  if (out.max_biot > 0.1 && options.interior == InteriorModel::none && !model_->info().resolves_interior)
    out.warnings.push_back("max Biot number H_t/(pi k_s r) = " + fmt("%.3g", out.max_biot) +
                           " exceeds 0.1 (in vacuum this is 2a/(pi r)): the network assumes each contact's resistance "
                           "dominates the particles' own, so k_eff is over-predicted there");
  const NetworkPart part = in_scene(scene, [&] { return network_part(scene); });
  out.network = in_scene(scene, [&] { return network_for(pairs, out.conductances, scene, part); });
  // The pairs are the contacts, then the near pairs apart. A near pair whose face carries no gas (a sliver
  // of a face far from both spheres) is left out silently: it would conduct nothing either way. A touching
  // pair that conducts nothing (no force, vacuum) is worth a word.
  std::size_t silent_contacts = 0;
  for (std::size_t k = 0; k < contacts->size(); ++k)
    silent_contacts += !(out.conductances.per_contact[k].total_W_per_K() > 0.0);
  if (silent_contacts > 0)
    out.warnings.push_back(std::to_string(silent_contacts) +
                           " touching pairs carry no force and conduct nothing; they were left out");
  out.times.network_s = clock.lap();

  auto make_problem = [&](const std::string& solver) {
    return make_steady_problem(scene, out.network, solver, bed_.dimension);
  };
  if (!problem_ || !same_topology(out.network, problem_edges_)) {
    choice_ = in_scene(scene, [&] {
      return choose_steady_solver(scene.solve.solver, bed_.dimension, out.network.free_count(), expected_solves_);
    });
    if (out.network.is_part() && choice_.solver != "amg")  // pruning took the bed below AMG's size
      out.network = in_scene(scene, [&] { return network_for(pairs, out.conductances, scene, {}); });
    if (out.network.is_part()) {
      choice_.reason += "; set-up distributed over " + std::to_string(part.parts) + " ranks (each holds its rows)";
      // The network part holds its edges' values; results need no others (the memory itself is released).
      out.conductances.per_contact = std::vector<EdgeConductance>();
      out.conductances.contact_radius_m = std::vector<double>();
    }
    problem_ = make_problem(choice_.solver);
    problem_edges_.clear();  // kept to recognise the topology at the next solve (none in a single run)
    if (expected_solves_ > 1)
      for (const auto& e : out.network.edges) problem_edges_.emplace_back(e.i, e.j);
    ++analyses_;
    out.times.analyze_s = clock.lap();  // the free-node system and its ordering with the symbolic analysis
  }
  clock.lap();
  out.steady = problem_->solve(out.network);
  if (out.steady.status == SolveStatus::failed && scene.solve.solver == "auto" && choice_.solver == "pcg-ic") {
    // CG that did not converge (conductances spanning many decades, as partial liquid bridges give, or a
    // tight [solve] amg_max_iterations): the bed is solved again by CHOLMOD, exactly, and keeps it.
    out.warnings.push_back("pcg-ic did not converge (" + out.steady.message + "); CHOLMOD solved the bed instead");
    choice_ = {"cholmod", choice_.reason + "; pcg-ic did not converge, so CHOLMOD solved it"};
    const double failed_s = out.steady.factorize_s + out.steady.solve_s;  // counted in the solve stage
    Stopwatch rebuild;
    problem_ = make_problem(choice_.solver);
    out.times.analyze_s += rebuild.lap();
    out.steady = problem_->solve(out.network);
    out.steady.solve_s += failed_s;
  }
  out.solver_reason = choice_.reason;
  out.times.factorize_s = out.steady.factorize_s;
  out.times.solve_s = out.steady.solve_s;
  clock.lap();
  if (out.steady.ok()) {
    out.keff = in_scene(scene, [&] {
      return compute_keff(*bed_.packing, out.network, out.steady.rise_K, scene.boundary, bed_.boundary, bed_.dimension,
                          [](double* values, int count) { parallel::sum_over_ranks(values, count); });
    });
    if (!(out.keff.energy_balance <= max_energy_balance)) {
      double h_min = INFINITY, h_max = 0.0;
      for (const auto& e : out.network.edges) {
        h_min = std::min(h_min, e.H.total_W_per_K());
        h_max = std::max(h_max, e.H.total_W_per_K());
      }
      out.steady.status = SolveStatus::failed;
      out.steady.message = "the heat leaving the hot set and entering the cold set differ by " +
                           fmt("%.3g", out.keff.energy_balance) + " of the flow (more than " +
                           fmt("%g", max_energy_balance) + "): the solution is not accurate. Conductances span " +
                           fmt("%.3g", h_min) + " to " + fmt("%.3g", h_max) + " W/K" +
                           (h_min < 1e-12 * h_max ? ", beyond what double precision resolves in one network"
                                                  : "; for AMG, tighten [solve] amg_tolerance");
    } else if (out.keff.energy_balance > 1e-8)
      out.warnings.push_back("energy balance |Q_hot + Q_cold| / |Q_hot| = " + fmt("%.3g", out.keff.energy_balance) +
                             " is larger than a direct solve should give");
    if (out.steady.ok())
      out.interior_fit =
          interior_keff(*bed_.packing, out.network, out.steady.rise_K, out.keff, scene.boundary, bed_.boundary, 2.0,
                        [](double* values, int count) { parallel::sum_over_ranks(values, count); });
  }
  out.times.keff_s = clock.lap();
  return out;
}

double SceneRunner::vacuum_keff(const Scene& scene, const std::shared_ptr<const std::vector<Contact>>& contacts) {
  // The vacuum k_eff depends on the contact forces only: a pressure or temperature sweep solves it once.
  if (vacuum_cache_ && vacuum_cache_->first == contacts) return vacuum_cache_->second;
  const RunResult vac = solve(scene, contacts, false);
  if (!vac.ok())
    throw Error("Masamune-Smith correlation", "the vacuum solve that fixes delta failed: " + vac.steady.message);
  vacuum_cache_ = std::make_pair(contacts, vac.keff.k_eff_W_per_mK);
  return vac.keff.k_eff_W_per_mK;
}

namespace {
constexpr double max_until_steady_s = 1e12;  // as [solve] t_end_s's own limit
}  // namespace

void SceneRunner::integrate(const Scene& scene, RunResult& out, const TimeProgressFn& progress) {
  TransientReport rep;
  rep.steady_k_eff_W_per_mK = out.keff.k_eff_W_per_mK;
  rep.steady_heat_flow_W = out.keff.heat_flow_W;
  TimeSpan span;
  span.t_end_s = scene.solve.t_end_s;
  span.until_steady = scene.solve.until_steady;
  span.steady_tol = scene.solve.steady_tol;
  span.output_times_s = scene.solve.output_times_s;
  span.progress = progress;
  span.initial_rise_K = scene.solve.initial_K.value_or(scene.boundary.cold_K) - scene.boundary.cold_K;
  for (int particle : scene.solve.probes) {
    // Probes name input rows; the network numbers particles after renumbering.
    int internal = particle;
    if (bed_.input_index && particle >= 0 && particle < static_cast<int>(bed_.input_index->size()))
      internal = static_cast<int>(std::find(bed_.input_index->begin(), bed_.input_index->end(), particle) -
                                  bed_.input_index->begin());
    const auto it = std::find(out.network.particle.begin(), out.network.particle.end(), internal);
    if (particle >= static_cast<int>(bed_.packing->size()))
      throw Error(scene.source + ": [solve] probes", "particle " + std::to_string(particle) +
                                                         " does not exist (the bed has " +
                                                         std::to_string(bed_.packing->size()) + ")");
    if (it == out.network.particle.end())
      throw Error(scene.source + ": [solve] probes",
                  "particle " + std::to_string(particle) +
                      " was pruned (a rattler or a floating cluster): it has no temperature");
    span.probe_nodes.push_back(static_cast<int>(it - out.network.particle.begin()));
  }
  if (out.network.free_count() == 0)
    throw Error(scene.source + ": [solve] mode", "every particle of the network is in the hot or cold set: a " +
                                                     to_string(scene.solve.mode) + " run has nothing to integrate");
  if (span.until_steady && !(span.t_end_s > 0.0)) {
    // One rule for both integrators: until_steady without t_end_s runs at most 2 ln(1/steady_tol) times the
    // bed's filling time E/Q, the heat the free particles take in from the start to the steady state over
    // the steady heat flow (for a slab, E/Q = L^2 / (2 D) = 4.9 times the slowest mode's time constant).
    double stored_J = 0.0;
    for (std::size_t v = 0; v < out.network.node_count(); ++v)
      if (out.network.role[v] == NodeRole::free)
        stored_J += out.network.capacity_J_per_K[v] * (out.steady.rise_K[v] - span.initial_rise_K);
    double fill_s = std::abs(stored_J) / std::abs(out.keff.heat_flow_W);
    if (!(fill_s > 0.0) || !std::isfinite(fill_s))
      fill_s = 1e3 * explicit_stable_dt_s(out.network, ExplicitForm::linear);
    span.t_end_s = std::min(max_until_steady_s, 2.0 * std::log(1.0 / scene.solve.steady_tol) * fill_s);
    rep.t_limit_s = span.t_end_s;
  }
  if (scene.solve.mode == SolveMode::transient) {
    CvodeOptions o;
    o.rtol = scene.solve.rtol;
    o.atol_K = scene.solve.atol_K;
    o.max_steps = scene.solve.max_steps;
    o.linear_solver = scene.solve.linear_solver;
    o.two_dimensional = bed_.dimension == 2;
    rep.series = in_scene(scene, [&] { return integrate_cvode(out.network, span, o); });
  } else {
    ExplicitOptions o;
    o.form = scene.solve.explicit_form;
    o.dt_s = scene.solve.dt_s;
    o.max_steps = scene.solve.max_steps;
    rep.series = in_scene(scene, [&] { return integrate_explicit(out.network, span, o, rep.explicit_report); });
  }
  // t99: the first recorded time the cold set takes in 99% of the steady heat flow (linear in between).
  const auto& h = rep.series.history;
  for (std::size_t k = 1; k < h.size(); ++k) {
    const double target = 0.99 * rep.steady_heat_flow_W;
    if (-h[k].cold_W >= target) {
      const double q0 = -h[k - 1].cold_W, q1 = -h[k].cold_W;
      rep.t99_s = q1 > q0 ? h[k - 1].t_s + (target - q0) / (q1 - q0) * (h[k].t_s - h[k - 1].t_s) : h[k].t_s;
      break;
    }
  }
  if (!rep.series.final_rise_K.empty()) {
    const double dT = scene.boundary.hot_K - scene.boundary.cold_K;
    for (std::size_t v = 0; v < rep.series.final_rise_K.size(); ++v)
      rep.steady_deviation =
          std::max(rep.steady_deviation, std::abs(rep.series.final_rise_K[v] - out.steady.rise_K[v]) / dT);
    const KeffResult final_state = compute_keff(*bed_.packing, out.network, rep.series.final_rise_K, scene.boundary,
                                                bed_.boundary, bed_.dimension);
    rep.final_hot_W = final_state.heat_flow_W;
    rep.final_cold_W = final_state.heat_flow_cold_W;
    rep.final_state_steady = rep.series.reached_steady || rep.steady_deviation <= scene.solve.steady_tol;
    // The result's k_eff and temperatures are the final state's, like a steady run's, when it is steady.
    if (rep.final_state_steady) out.keff = final_state;
    check_maximum_principle(scene, span.initial_rise_K, rep.series);
  }
  out.transient = std::move(rep);
}

RunResult SceneRunner::run(const Scene& scene, const TimeProgressFn& progress) {
  const auto start = std::chrono::steady_clock::now();
  const auto contacts = contacts_for(scene);
  RunResult out = solve(scene, contacts, true);
  if (out.ok() && scene.solve.mode != SolveMode::steady) integrate(scene, out, progress);
  if (!setup_reported_) {
    out.times.packing_s = bed_.times.packing_s;
    out.times.contacts_s = bed_.times.contacts_s;
    out.times.near_pairs_s = bed_.times.near_pairs_s;
    out.times.uniform_medium_s = bed_.times.uniform_medium_s;
    setup_reported_ = true;
  }

  CorrelationReport& c = out.correlations;
  if (!out.ok()) return out;
  if (bed_.packing->material_names.size() != 1) {
    c.note = "not reported for beds of several solids";
  } else if (scene.fluid.liquid) {
    c.note = "not reported for beds with liquid bridges (the correlations are for dry beds)";
  } else {
    c.applicable = true;
    const double e = bed_.porosity.porosity;
    c.porosity = e;
    c.solid_W_per_mK = solids_.front()->conductivity_W_per_mK;
    c.fluid_W_per_mK = scene.fluid.has_gas() ? out.fluid.gas_conductivity_W_per_mK : 0.0;
    c.hashin_shtrikman_lower_W_per_mK =
        correlations::hashin_shtrikman_lower_W_per_mK(c.solid_W_per_mK, c.fluid_W_per_mK, e);
    c.hashin_shtrikman_upper_W_per_mK =
        correlations::hashin_shtrikman_upper_W_per_mK(c.solid_W_per_mK, c.fluid_W_per_mK, e);
    correlations::ZbsInputs z;
    z.solid_W_per_mK = c.solid_W_per_mK;
    z.fluid_W_per_mK = c.fluid_W_per_mK;
    z.porosity = e;
    z.particle_diameter_m = 2.0 * bed_volumes(*bed_.packing).mean_radius_m;
    z.shape_factor = scene.correlations.zbs_shape_factor;
    z.flattening = scene.correlations.zbs_flattening;
    if (scene.fluid.has_gas()) {
      const Gas& g = materials_.gas(scene.fluid.gas);
      z.smoluchowski_length_m = correlations::smoluchowski_length_m(
          out.fluid.accommodation, out.fluid.temperature_K, scene.fluid.pressure_Pa, g.molar_mass_kg_per_mol,
          out.fluid.gas_conductivity_W_per_mK, g.heat_capacity_J_per_kgK);
    }
    c.zbs_W_per_mK = correlations::zbs_W_per_mK(z);
    if (!scene.fluid.has_gas()) {
      c.hadley_note = "Hadley's correlation is for a bed in a fluid (none in vacuum)";
    } else {
      c.hadley_W_per_mK = correlations::hadley_W_per_mK(c.solid_W_per_mK, c.fluid_W_per_mK, e);
      if (!c.hadley_W_per_mK)
        c.hadley_note =
            "Hadley's fit covers porosity 0 to 0.58; this bed's is " + fmt("%.3g", e) + ": not extrapolated";
    }
    // Every isotropic two-phase medium lies within the Hashin-Shtrikman bounds; a network that leaves them
    // is physically impossible there (vargas2002 is expected to at small k_s/k_f: the seed's model).
    if (out.has_keff() && bed_.dimension == 3) {
      const double k = out.keff.k_eff_W_per_mK;
      const double hi = c.hashin_shtrikman_upper_W_per_mK, lo = c.hashin_shtrikman_lower_W_per_mK;
      // A part in 1e5 is below what the bounds are meant to catch: at k_s = k_f, where both bounds are k_f, the
      // temperature jump alone puts radical_face 1e-6 under them on a random periodic bed of 1 mm spheres.
      constexpr double slack = 1e-5;
      if (k > hi * (1.0 + slack))
        out.warnings.push_back("k_eff = " + fmt("%.4g", k) + " W/(m K) lies above the Hashin-Shtrikman upper bound " +
                               fmt("%.4g", hi) + " W/(m K) at porosity " + fmt("%.3g", e) + " (ratio " +
                               fmt("%.3g", k / hi) + "): no isotropic bed of these phases conducts that well; the " +
                               out.conduction_model +
                               " model over-predicts here (tpdnet models lists the alternatives)");
      else if (k < lo * (1.0 - slack)) {
        // The bounds are the continuum gas's. A rarefied gas (its temperature jump M not small against the
        // pores, taken as a diameter) adds a resistance at every surface, which lowers k_eff: the upper bound
        // still holds, the lower one does not, and a k_eff below it is no miss of the model by itself.
        const double jump_per_diameter = 2.0 * out.fluid.jump_distance_m / z.particle_diameter_m;
        const std::string below =
            "k_eff = " + fmt("%.4g", k) + " W/(m K) lies below the continuum gas's Hashin-Shtrikman lower bound " +
            fmt("%.4g", lo) + " W/(m K) at porosity " + fmt("%.3g", e) + " (ratio " + fmt("%.3g", k / lo) + ")";
        if (scene.fluid.has_gas() && jump_per_diameter > 0.01)
          out.warnings.push_back(below + ": the gas is rarefied here (jump distance " +
                                 fmt("%.3g", out.fluid.jump_distance_m) +
                                 " m, 2M/d = " + fmt("%.3g", jump_per_diameter) +
                                 "), which lowers k_eff below the continuum bounds; not by itself a miss of the " +
                                 out.conduction_model + " model");
        else
          out.warnings.push_back(below + ": the " + out.conduction_model + " model under-predicts here");
      }
    }
    if (scene.correlations.masamune_alpha) {
      correlations::MasamuneSmithInputs m;
      m.alpha = *scene.correlations.masamune_alpha;
      m.film_ratio = *scene.correlations.masamune_film_ratio;
      m.porosity = e;
      m.solid_W_per_mK = c.solid_W_per_mK;
      m.gas_W_per_mK = c.fluid_W_per_mK;
      // k_g* over the bed's mean dry gap length l_g at a -> 0 (seed eq. 9), the length the network uses.
      const double l_g = gas::dry_gas_length_m(0.5 * z.particle_diameter_m, 0.0);
      m.rarefied_gas_W_per_mK =
          scene.fluid.has_gas() ? gas::rarefied_conductivity_W_per_mK(c.fluid_W_per_mK, out.fluid.jump_distance_m, l_g)
                                : 0.0;
      m.vacuum_keff_W_per_mK = scene.fluid.has_gas() ? vacuum_keff(scene, contacts) : out.keff.k_eff_W_per_mK;
      c.vacuum_keff_W_per_mK = m.vacuum_keff_W_per_mK;
      c.masamune_smith_W_per_mK = correlations::masamune_smith_W_per_mK(m);
    } else {
      c.note = "Masamune-Smith needs [correlations] masamune_alpha and masamune_film_ratio";
    }
  }
  out.times.total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() +
                      out.times.packing_s + out.times.contacts_s + out.times.near_pairs_s + out.times.uniform_medium_s;
  return out;
}

RunResult run_scene(const Scene& scene, const MaterialLibrary& materials, const dem::SettleProgressFn& progress,
                    const TimeProgressFn& time_progress, bool distribute_network) {
  SceneRunner runner(scene, materials, progress);
  runner.distribute_network(distribute_network);
  return runner.run(scene, time_progress);
}

}  // namespace tpdnet
