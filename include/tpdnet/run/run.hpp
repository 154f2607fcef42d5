// One scene end to end: packing -> contacts -> conductances -> network -> steady solve -> k_eff, plus
// the correlations beside it. SceneRunner keeps the bed and the factorization's analysis between runs
// that differ only in numbers (a sweep). What the CLI (and later bindings) call; no output here.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tpdnet/bed/materials.hpp"
#include "tpdnet/bed/network.hpp"
#include "tpdnet/bed/packing.hpp"
#include "tpdnet/geometry/boundary.hpp"
#include "tpdnet/geometry/porosity.hpp"
#include "tpdnet/network/conductance.hpp"
#include "tpdnet/network/interior_keff.hpp"
#include "tpdnet/network/keff.hpp"
#include "tpdnet/scene/scene.hpp"
#include "tpdnet/solvers/explicit.hpp"
#include "tpdnet/solvers/steady.hpp"
#include "tpdnet/solvers/transient.hpp"

namespace tpdnet {

struct SceneBed;  // src/scene/scene_bed.hpp

// Sees the time a transient or explicit run has reached (see TimeSpan::progress).
using TimeProgressFn = std::function<void(double t_s)>;

struct StageTimes {
  double packing_s = 0.0;     // build or read the packing
  double contacts_s = 0.0;    // neighbour search and forces
  double near_pairs_s = 0.0;  // the conduction model's near pairs apart (0 when it has none)
  double network_s = 0.0;     // fluid state, conductances, network, pruning
  double analyze_s = 0.0;     // free-node system, its ordering and the symbolic analysis (0 when re-used)
  double factorize_s = 0.0;
  double solve_s = 0.0;
  double keff_s = 0.0;            // k_eff and correlations
  double uniform_medium_s = 0.0;  // [boundary] normalize: the uniform medium on the bed's faces, once a bed
  double total_s = 0.0;
};

// The fluid as evaluated for a run.
struct FluidReport {
  std::string gas = "vacuum";
  double pressure_Pa = 0.0;
  double temperature_K = 0.0;
  double gas_conductivity_W_per_mK = 0.0;  // continuum k_g(T); 0 in vacuum
  double mean_free_path_m = 0.0;           // 0 in vacuum
  double jump_distance_m = 0.0;            // M
  double accommodation = 0.0;
  std::optional<std::string> liquid;
  double liquid_conductivity_W_per_mK = 0.0;
  double filling_angle_deg = 0.0;
  double saturation = 0.0;
  double merged_bridge_fraction = 0.0;  // pairs of bridges on one particle that overlap (2 phi > angle)
};

// The scene's gas as the conductance models take it (`materials` holding the scene's own): k_g at the fluid
// temperature with the accommodation and, when it has a pressure, the mean free path and Kennard's M; only
// the name in vacuum. Throws tpdnet::Error naming the [fluid] key.
FluidReport scene_gas(const Scene& scene, const MaterialLibrary& materials);

struct CorrelationReport {
  bool applicable = false;
  std::string note;  // why not, when not
  double solid_W_per_mK = 0.0;
  double fluid_W_per_mK = 0.0;
  double hashin_shtrikman_lower_W_per_mK = 0.0;
  double hashin_shtrikman_upper_W_per_mK = 0.0;
  double zbs_W_per_mK = 0.0;
  double porosity = 0.0;                  // the bed region's, at which the correlations are evaluated
  std::optional<double> hadley_W_per_mK;  // none outside its fit (note says why)
  std::string hadley_note;
  std::optional<double> masamune_smith_W_per_mK;
  std::optional<double> vacuum_keff_W_per_mK;  // the network's, which fixes Masamune-Smith's delta
};

// What a transient or explicit run adds to the result.
struct TransientReport {
  TransientResult series;              // heat-flow history, snapshots, final state, diagnostics
  ExplicitReport explicit_report;      // dt, its bound, energy error (explicit mode)
  double steady_k_eff_W_per_mK = 0.0;  // of the steady solve of the same network
  double steady_heat_flow_W = 0.0;
  std::optional<double> t99_s;  // first time the cold set takes in 99% of the steady heat flow
  // until_steady without t_end_s: the limit chosen, 2 ln(1/steady_tol) E/Q (E the heat the free particles
  // take in from the start to the steady state, Q the steady heat flow); none when t_end_s was given.
  std::optional<double> t_limit_s;
  double steady_deviation = 0.0;  // max |T_final - T_steady| / Delta T (the explicit form's bias at steady state)
  // k_eff is a steady-state quantity: the result's k_eff is the final state's only when that state is
  // steady (reached_steady, or within steady_tol of the steady solution); otherwise it is not reported.
  bool final_state_steady = false;
  double final_hot_W = 0.0, final_cold_W = 0.0;  // heat leaving the hot / cold set in the final state
};

struct RunResult {
  std::shared_ptr<const Packing> packing;               // renumbered (Morton) unless [packing] renumber = false
  std::shared_ptr<const std::vector<int>> input_index;  // particle -> its row in the input; null: the same
  std::shared_ptr<const std::vector<Contact>> contacts;
  std::shared_ptr<const std::vector<Contact>> near_pairs;  // neighbours apart carrying gas (never null)
  ContactConductances conductances;                        // per pair: *contacts, then *near_pairs
  std::string conduction_model;                            // [conduction] model
  InteriorModel interior = InteriorModel::none;
  BedPorosity porosity;  // of the bed's region (fed to the correlations)
  Network network;
  SteadySolution steady;      // status, residual, rise_K per node
  KeffResult keff;            // valid when steady.ok()
  InteriorKeff interior_fit;  // the bed's own k_eff, fitted in its interior (bounded beds; see interior_keff.hpp)
  // [boundary] normalize: k_eff / k of a uniform medium on this bed between the same sets (uniform_medium.hpp).
  std::optional<double> uniform_medium_ratio;
  double k_eff_normalized_W_per_mK() const { return keff.k_eff_W_per_mK / uniform_medium_ratio.value_or(1.0); }
  FluidReport fluid;
  CorrelationReport correlations;
  double max_biot = 0.0;
  std::optional<TransientReport> transient;  // transient and explicit modes
  std::optional<dem::DemSummary> dem;        // when the bed was settled by DEM for this run
  std::optional<DumpRecord> dump;            // when the bed was read from LIGGGHTS/LAMMPS dumps
  BoundarySummary boundary;                  // the hot and cold sets as assigned
  std::string solver_reason;                 // why the steady back end was chosen
  std::vector<std::string> warnings;
  StageTimes times;
  bool ok() const { return steady.ok() && (!transient || transient->series.ok()); }
  // A k_eff to report: the steady solve's, or a transient's final state when that state is steady.
  bool has_keff() const { return ok() && (!transient || transient->final_state_steady); }
  // T - T_cold per network node: the final state of a transient run, else the steady state.
  const std::vector<double>& final_rise_K() const {
    return transient && !transient->series.final_rise_K.empty() ? transient->series.final_rise_K : steady.rise_K;
  }
  // Status and message of whatever failed.
  // The input row of internal particle i.
  int input_row(int i) const { return input_index ? (*input_index)[static_cast<std::size_t>(i)] : i; }
  std::string failure() const { return !steady.ok() ? steady.message : transient ? transient->series.message : ""; }
};

class SceneRunner {
 public:
  // Builds the packing and its contacts for `base`. Throws tpdnet::Error for bad input.
  // A DEM scene is settled here (`progress` sees the settling).
  // `expected_solves` (sweep points) informs the solver rule.
  SceneRunner(const Scene& base, const MaterialLibrary& materials, const dem::SettleProgressFn& progress = {},
              std::size_t expected_solves = 1);
  // The same for a bed given in memory (the scene's [packing] source is not read; its contact_force_N,
  // contact_tolerance, renumber and dem_* keys apply): `contact_forces` pairs (0-based rows) with their
  // normal forces, or none to search the contacts.
  SceneRunner(const Scene& base, const MaterialLibrary& materials, Packing packing,
              std::optional<std::vector<ContactForce>> contact_forces, std::size_t expected_solves = 1);
  // Runs `scene`, which must describe the same bed as `base` (only sweepable numbers may differ).
  // A numerical failure comes back as steady.status with a message.
  // `progress` sees a transient or explicit run's time (TimeSpan::progress; it may throw to stop it).
  RunResult run(const Scene& scene, const TimeProgressFn& progress = {});
  // Whether the bed's faces keep their quadrature points between solves (a face model, several expected).
  bool keeps_face_quadrature() const { return bed_.face_nodes != nullptr; }
  // Symbolic analyses done so far (one while the network's topology stays the same).
  int analyses() const { return analyses_; }
  // Under mpirun with several ranks, a steady solve that the solver rule gives AMG keeps only this rank's
  // part of the network (NetworkPart): the set-up's edges, free-system rows and solver rows per rank fall
  // with the ranks. Its results then carry no per-contact conductances and a network of the rank's edges
  // only (so no contact table and no VTK edges from them). Off unless asked for.
  void distribute_network(bool on) { distribute_network_ = on; }
  // A runner for the same bed that shares this one's set-up (the packing, contacts, near pairs and
  // boundary sets, read-only) and none of its solve state, for other points of a sweep on another
  // thread. `base` is the scene this runner was built for.
  std::unique_ptr<SceneRunner> sibling(const Scene& base) const;

 private:
  SceneRunner() = default;  // for sibling()
  void set_up(const Scene& base, SceneBed bed, double bed_s);
  std::shared_ptr<const std::vector<Contact>> contacts_for(const Scene& scene);
  Network network_for(const std::shared_ptr<const std::vector<Contact>>& pairs, const ContactConductances& conductances,
                      const Scene& scene, NetworkPart part);
  NetworkPart network_part(const Scene& scene) const;
  double vacuum_keff(const Scene& scene, const std::shared_ptr<const std::vector<Contact>>& contacts);
  RunResult solve(const Scene& scene, const std::shared_ptr<const std::vector<Contact>>& contacts, bool with_fluid);
  void integrate(const Scene& scene, RunResult& result, const TimeProgressFn& progress);

  // What the set-up built, fixed afterwards (a sibling runner shares it read-only).
  struct Bed {
    std::shared_ptr<const Packing> packing;
    std::optional<std::vector<ContactForce>> contact_file;  // forces from a file, dump or DEM
    std::optional<dem::DemSummary> dem;
    std::optional<DumpRecord> dump;
    std::shared_ptr<const std::vector<int>> input_index;
    std::shared_ptr<const std::vector<Contact>> contacts;
    std::optional<double> contacts_force_N;            // the uniform force *contacts carries
    std::shared_ptr<const std::vector<Contact>> near;  // near pairs of the model (empty without gas)
    // A face model's faces: per pair of *contacts then *near (null for the other models or without gas).
    std::shared_ptr<const std::vector<FaceShape>> faces;
    // Their quadrature points for the model's later queries (pair_quadrature), when more than one solve is
    // expected and they fit face_quadrature_budget_bytes (else null: each query integrates the faces).
    std::shared_ptr<const std::vector<conduction::FaceTubeNodes>> face_nodes;
    std::vector<unsigned char> held;  // per particle: in the hot or cold set (face models only; else empty)
    BedPorosity porosity;
    int dimension = 3;
    BoundaryAssignment boundary;
    std::optional<double> uniform_medium_ratio;  // [boundary] normalize
    StageTimes times;
    std::vector<std::string> warnings;  // about the bed, repeated in every result
  };

  MaterialLibrary materials_;  // the library with the scene's own materials and overrides
  std::vector<const Solid*> solids_;
  std::unique_ptr<const ConductionModel> model_;
  Bed bed_;
  std::size_t expected_solves_ = 1;
  SolverChoice choice_;
  // contacts followed by near pairs, for the contact list they were made from
  std::pair<std::shared_ptr<const std::vector<Contact>>, std::shared_ptr<const std::vector<Contact>>> pairs_cache_;
  // the last network built, for the pairs it was built from and which of them conduct
  std::optional<Network> network_;
  NetworkPart network_part_;
  std::shared_ptr<const std::vector<Contact>> network_pairs_;
  std::vector<unsigned char> network_conducting_;
  // the Hertz contact radii of the last pairs conductances were computed for (by the law in radii_law_):
  // a sweep over a fluid key or the hot and cold temperatures keeps them
  std::shared_ptr<const std::vector<Contact>> radii_pairs_;
  HertzRadius radii_law_ = HertzRadius::textbook;
  std::vector<double> radii_m_;
  // per pair of the face model, what the last solve's solids and spots added to the kept quadrature points
  std::vector<conduction::FaceTubeColumns> face_columns_;
  std::unique_ptr<SteadyProblem> problem_;
  std::vector<std::pair<int, int>> problem_edges_;
  int analyses_ = 0;
  std::optional<std::pair<std::shared_ptr<const std::vector<Contact>>, double>> vacuum_cache_;
  bool setup_reported_ = false;
  bool distribute_network_ = false;
};

// The steady problem a run of `scene` solves `network` with on back end `solver` (its AMG tolerance,
// iteration limit and ordering; the strength threshold for a bed of `dimension`), re-using its factorization
// for later matrices and right-hand sides.
std::unique_ptr<SteadyProblem> make_steady_problem(const Scene& scene, const Network& network,
                                                   const std::string& solver, int dimension);

// Throws tpdnet::Error for bad input (unknown material, unreadable or invalid packing, disconnected bed);
// a numerical failure comes back as steady.status with a message.
// `distribute_network`: see SceneRunner::distribute_network.
RunResult run_scene(const Scene& scene, const MaterialLibrary& materials, const dem::SettleProgressFn& progress = {},
                    const TimeProgressFn& time_progress = {}, bool distribute_network = false);

// The packing a scene describes (lattice, file or DEM), validated.
Packing make_scene_packing(const Scene& scene, const MaterialLibrary& materials);

}  // namespace tpdnet
