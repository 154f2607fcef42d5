// A scene: everything one run needs (packing source, materials, fluid, boundary, models, solve mode),
// parsed from TOML and validated once. Keys carry their units; unknown keys are errors.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tpdnet/base/error.hpp"
#include "tpdnet/bed/materials.hpp"
#include "tpdnet/bed/packing.hpp"
#include "tpdnet/dem/generators.hpp"
#include "tpdnet/geometry/boundary.hpp"
#include "tpdnet/input/lammps_dump.hpp"
#include "tpdnet/physics/conduction_model.hpp"
#include "tpdnet/physics/gas_models.hpp"
#include "tpdnet/physics/hertz.hpp"
#include "tpdnet/solvers/explicit.hpp"
#include "tpdnet/solvers/steady.hpp"
#include "tpdnet/solvers/transient.hpp"

namespace tpdnet {

// A packing path that names a file compiled into tpdnet: "embedded:packings/NAME.csv".
inline constexpr std::string_view embedded_prefix = "embedded:";
// `text` without the prefix, and whether it had it.
inline std::pair<std::string, bool> strip_embedded_prefix(const std::string& text) {
  if (text.rfind(embedded_prefix, 0) == 0) return {text.substr(embedded_prefix.size()), true};
  return {text, false};
}

enum class PackingSource { lattice, file, dem };
enum class PackingFormat { csv, liggghts };  // of source = "file"

struct PackingOptions {
  PackingSource source = PackingSource::lattice;
  // lattice
  LatticeKind lattice = LatticeKind::sc;
  std::array<int, 3> cells{1, 1, 1};  // sc: particles per axis; bcc/fcc: unit cells; hex2d: {per row, rows, 1}
  double radius_m = 0.0;
  std::optional<double> spacing_m;  // nearest-neighbour centre distance (>= 2 radius_m); default 2 radius_m
  // file (paths resolved against the scene file's folder)
  PackingFormat format = PackingFormat::csv;
  std::filesystem::path path;
  std::optional<std::filesystem::path> contacts_path;  // csv: i,j,force_N; liggghts: a pair dump
  // csv: the bed's periodic box [Lx, Ly, Lz] from the origin (a dump declares its own in BOX BOUNDS)
  std::optional<std::array<double, 3>> periodic_box_m;
  std::optional<PairDumpColumns> pair_columns;  // liggghts pair dump layout (default: by column count)
  std::optional<long long> timestep;            // liggghts: the snapshot to read (default: the last)
  TypeMaterials type_materials;                 // liggghts: the solid of each atom type (default: all
                                                //   of [solid] material)
  bool embedded = false;           // path names a file compiled into the library ("embedded:packings/NAME.csv")
  bool contacts_embedded = false;  // contacts_path does (both or neither)
  // dem: the generator and its settling numerics ([dem] table)
  dem::BedSpec bed;
  dem::DemSettings dem;
  // both
  std::optional<double> contact_force_N;  // one normal force on every contact
  // file without contact forces: the modulus (and Poisson ratio) the DEM that made the overlaps used
  std::optional<double> dem_youngs_modulus_Pa;
  std::optional<double> dem_poisson_ratio;
  bool renumber = true;             // Morton-order the particles for locality (outputs keep input rows)
  double contact_tolerance = 1e-6;  // relative gap still counted as touching
};

struct FluidOptions {
  std::string gas = "vacuum";               // vacuum | a [gas.NAME] of data/fluids.toml
  double pressure_Pa = 0.0;                 // 0 means vacuum: no gas term is computed
  std::optional<double> temperature_K;      // fluid properties at this T; default (hot_K + cold_K) / 2
  std::optional<double> accommodation;      // overrides the gas's coefficient (both surfaces)
  std::optional<std::string> liquid;        // a [liquid.NAME]; none: a dry bed
  std::optional<double> saturation;         // liquid volume / pore volume, in (0, 1]
  std::optional<double> filling_angle_deg;  // or the bridge's half-angle directly
  double max_filling_angle_deg = 45.0;      // refuse bridges past this (pendular limit)
  bool has_gas() const { return gas != "vacuum" && pressure_Pa > 0.0; }
};

// The named physics models (every default is the seed's).
struct ModelChoice {
  std::string conduction = "auto";               // [conduction] model: a name of conduction_model_names(), or "auto"
                                                 // (conduction_model_for: radical_face in 3-D, vargas2002 in 2-D)
  InteriorModel interior = InteriorModel::none;  // [conduction] interior; default: the model's own
  // [conduction] face_factor_base and face_factor_outside (both or neither; radical_face only): its
  // spreading factor held at C = base + outside * s + outside_squared * s^2 at every contrast (s: the face's
  // share outside the shadows; face_factor_outside_squared goes with them, 0 unless given).
  std::optional<double> face_factor_base, face_factor_outside, face_factor_outside_squared;
  HertzRadius hertz_radius = HertzRadius::textbook;  // [solid] hertz_radius
  KennardForm kennard = KennardForm::kennard;        // [fluid] kennard
};

// Correlations reported beside k_eff for a dry bed ([correlations] in the scene).
struct CorrelationOptions {
  double zbs_shape_factor = 1.25;        // C_f for spheres
  double zbs_flattening = 0.0077;        // flattening coefficient phi
  std::optional<double> masamune_alpha;  // Masamune-Smith needs both; no published default here
  std::optional<double> masamune_film_ratio;
};

enum class SolveMode { steady, transient, explicit_tpd };

struct SolveOptions {
  SolveMode mode = SolveMode::steady;
  std::string solver = "auto";   // steady back end: auto (by rule) | cholmod | amg
  double amg_tolerance = 1e-12;  // AMG-PCG relative residual (set-up dominates; PCG iterations are cheap)
  int amg_max_iterations = 1000;
  FreeOrdering ordering = FreeOrdering::rcm;  // free-node numbering
  // transient and explicit modes
  double rtol = 1e-6;    // CVODE relative tolerance
  double atol_K = 1e-6;  // CVODE absolute tolerance ([solve] atol, in K)
  double t_end_s = 0.0;  // stop time (with until_steady: the limit)
  bool until_steady = false;
  double steady_tol = 1e-4;
  std::vector<double> output_times_s;                      // temperature snapshots (CSV layers, VTK)
  std::optional<double> initial_K;                         // uniform start; default cold_K
  std::optional<double> dt_s;                              // explicit step; absent: 0.9 of the stability bound
  ExplicitForm explicit_form = ExplicitForm::exponential;  // the seed's eq. 5, or forward Euler
  TransientLinearSolver linear_solver = TransientLinearSolver::automatic;  // CVODE's
  long max_steps = default_max_steps;
  std::vector<int> probes;  // particle indices whose temperature is recorded in time
};

struct Scene {
  std::string name = "unnamed";
  std::string source = "<embedded default>";  // where the scene came from, for messages
  PackingOptions packing;
  std::string material = "ss304";  // [solid] material: default for particles without one
  MaterialTables materials;        // [solid.NAME], [gas.NAME], [liquid.NAME] the scene defines
  std::vector<std::pair<std::string, double>> solid_overrides;  // [solid] PROPERTY = value, on `material`
  FluidOptions fluid;
  BoundarySpec boundary;
  ModelChoice models;
  CorrelationOptions correlations;
  SolveOptions solve;

  // The temperature at which fluid properties are evaluated.
  double fluid_temperature_K() const { return fluid.temperature_K.value_or(0.5 * (boundary.hot_K + boundary.cold_K)); }
};

// Checks the relations between keys (hot above cold, one of saturation and filling angle, ...);
// throws tpdnet::Error naming the keys. parse_scene calls it; so does set_scene_number.
void validate_scene(const Scene& scene);

// The numeric scene keys a sweep may vary (they change conductances, not the bed's topology).
const std::vector<std::string>& sweepable_scene_keys();
// The sweepable key `name` names: a dotted key ("fluid.pressure_Pa") or, when unique, its name alone
// ("pressure_Pa"); throws tpdnet::Error listing the sweepable keys for any other name.
std::string sweepable_key_named(std::string_view name);
// Sets one of sweepable_scene_keys() ("fluid.pressure_Pa", ...) and re-validates; throws for other keys.
void set_scene_number(Scene& scene, std::string_view key, double value);

// What a scene is read for: a solve needs every required table; `tpdnet pack` only makes the bed, so a
// scene without [boundary] is one it may pack (the boundary keeps its defaults).
enum class SceneUse { solve, pack };

// Parses and validates a scene. `base_dir` resolves relative paths; `source_name` names it in errors.
Scene parse_scene(std::string_view toml_text, const std::string& source_name, const std::filesystem::path& base_dir,
                  SceneUse use = SceneUse::solve);
Scene load_scene(const std::filesystem::path& path, SceneUse use = SceneUse::solve);
// The scene compiled in from data/scenes/default.toml.
Scene default_scene();
// The scene's TOML text compiled in.
std::string_view default_scene_text();

// `library` with the scene's own materials added and its [solid] overrides applied to [solid] material
// (each override's source reads "scene [solid] KEY"). Throws naming [solid] material when it is unknown.
MaterialLibrary with_scene_materials(const MaterialLibrary& library, const Scene& scene);

// An error of a layer below the scene, in the scene's terms. The DEM and the solvers name the option
// they refuse by its field under a subject ("DEM bed: initial_fraction: ..."); the scene layer knows
// which section each subject's options come from and names the file and the key instead ("bed.toml:
// [packing] initial_fraction: ..."). Messages that name no scene file get the scene's in front.
Error error_in_scene(const Scene& scene, const Error& error);

std::string to_string(PackingSource source);
std::string to_string(PackingFormat format);
std::string to_string(SolveMode mode);

}  // namespace tpdnet
