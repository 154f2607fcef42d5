// The field-resolved reference: the steady heat equation -div(k grad T) = 0 solved on a grid over the
// bed's own geometry (solid spheres, the fluid between them, solid necks of the network's contact radius)
// with the network's hot and cold sets and k_eff formula, at several resolutions with Richardson
// extrapolation; or over one unit cell of a periodic lattice. `tpdnet resolve` runs it.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tpdnet/bed/materials.hpp"
#include "tpdnet/resolve/geometry.hpp"
#include "tpdnet/resolve/richardson.hpp"
#include "tpdnet/scene/scene.hpp"

namespace tpdnet::resolve {

struct ResolveOptions {
  double cells_per_diameter = 0.0;  // at the finest level; 0: 96 for a lattice's unit cell, 16 for a bed
  int levels = 3;                   // resolutions, each `refinement` times finer than the one before
  double refinement = 1.5;
  int samples = 0;                // segments per axis in each mixed face's box: 1, the one joining the two cell centres
                                  // (right at any k_s/k_f in a fluid); more average the face's solid fraction (right in
                                  // vacuum, where no fluid node can be short-circuited); 0: 1 in a fluid, 4 in vacuum
  double neck_min_cells = 1.0;    // cells across a contact radius at the coarsest level, at least
  double link_below_cells = 0.5;  // beds and periodic cells: a neck narrower than this many of the finest level's
                                  // cells is a link between its spheres' cells (resolve/neck_link), not a solid
                                  // cylinder (0: every neck resolved)
  double grading = 0.0;           // unit cells: coarse over fine spacing about contact and gap planes
                                  // (0: automatic, 8 or what the necks need; 1: uniform); beds: uniform
  bool omit_necks = false;        // solve without the contact necks (the network's contacts are then not in it)
  bool overlap_contacts = false;  // overlapping spheres of a bed meet over their overlap circle (else over the
                                  // network's Hertz radius, the rest of the lens fluid)
  double tolerance = 1e-10;       // CG's relative residual, tightened (down to 1e-15) until the heat flows balance:
  double balance_tolerance = 1e-7;  // |Q_hot + Q_cold| / Q_hot
  int max_iterations = 5000;
  bool smg = false;              // SMG instead of PFMG as the preconditioner
  double max_memory_GB = 16.0;   // refuse a level whose estimated memory exceeds this
  bool keep_field = false;       // keep the finest level's temperatures (for VTK)
  bool temperature_jump = true;  // the gas's temperature jump at every solid surface (off: the continuum gas)
  bool face_films = true;        // a gas gap between two spheres' nodes integrated over the face (off: its centre line)
  // With face_films, in a gas: the film's core about each contact and narrow gap (a disc of half a cell) as a
  // link that carries the solids' constriction into it (off: the faces' lines alone, each with its cells' solid
  // in series).
  bool film_core_links = true;
};

struct LevelResult {
  double cells_per_diameter = 0.0;
  std::array<int, 3> cells{0, 0, 0};
  long long cell_count = 0;
  double k_eff_W_per_mK = 0.0;    // from the mean of the heat leaving the hot set and entering the cold one
  double heat_flow_W = 0.0;       // leaving the hot set
  double heat_flow_cold_W = 0.0;  // leaving the cold set (negative)
  double energy_balance = 0.0;
  int iterations = 0;
  double relative_residual = 0.0;
  double final_tolerance = 0.0;  // the tolerance CG met (below `tolerance` when the flows needed it)
  long long sampled_faces = 0;
  long long unconnected_cells = 0;  // cells no conducting path joins to a fixed set (left out)
  long long linked_necks = 0;       // contacts carried by links between two cells (sub-grid necks)
  long long film_core_links = 0;    // narrow gaps whose film's core a link carries (necks' films: their link)
  double estimated_memory_GB = 0.0;
  double discretize_s = 0.0, setup_s = 0.0, solve_s = 0.0;
  std::string solver_note;  // e.g. PFMG-CG broke down and SMG-CG solved the level (empty: nothing to say)
};

struct ResolveResult {
  std::string scene;
  std::string domain;  // "unit cell of the sc lattice (1/8, mirror planes)", "box of the sphere surfaces", ...
  std::vector<LevelResult> levels;  // coarsest first
  Extrapolation k_eff;              // extrapolated k_eff and its error estimate
  double fluid_W_per_mK = 0.0;
  double wall_jump_m = 0.0;     // the gas's temperature-jump distance at one wall (0: none, or switched off)
  double solid_W_per_mK = 0.0;  // of the first free sphere's material (for the contrast)
  std::size_t spheres = 0, necks = 0;
  std::size_t linked_necks = 0;  // of `necks`, those narrower than the cells, carried as links
  double grading = 1.0;          // coarse over fine spacing (1: uniform)
  // A lattice's eighth cell with resolved necks that a periodic block could carry as links: the necks checked
  // in vacuum, where they carry all the heat, against the block whose links meet the first-order theory (see
  // resolve_scene). The estimate of k_eff includes `added_W_per_mK`.
  struct NeckCheck {
    double eighth_vacuum_W_per_mK = 0.0;  // the eighth cell on this run's grids, in vacuum
    double block_vacuum_W_per_mK = 0.0;   // the periodic block with links, in vacuum
    double block_error_estimate_W_per_mK = 0.0;
    double added_W_per_mK = 0.0;  // |eighth - block| + the block's estimate, added to k_eff's estimate
  };
  std::optional<NeckCheck> neck_check;
  double porosity = 0.0;  // of the domain (a bed's: the region the network's porosity uses)
  double hashin_shtrikman_lower_W_per_mK = 0.0, hashin_shtrikman_upper_W_per_mK = 0.0;  // at that porosity
  double min_neck_radius_m = 0.0;
  std::optional<double> network_k_eff_W_per_mK;  // `tpdnet run` on the same scene (beds only)
  std::string network_model;
  // Mean temperature of each particle's cells at the finest level (beds; NaN where no cell centre lies
  // inside), beside the network's (NaN for a particle the network pruned), in the packing's input order.
  struct ParticleRow {
    int particle = 0;  // the input row
    Vec3 position_m{0.0, 0.0, 0.0};
    double radius_m = 0.0;
    std::string role;  // free | hot | cold
    double resolved_K = 0.0;
    double network_K = 0.0;
  };
  std::vector<double> particle_T_K;  // per internal particle index
  std::vector<ParticleRow> particles;
  // The finest level's field (keep_field): temperatures per cell, x fastest; NaN outside the bed.
  std::array<int, 3> field_cells{0, 0, 0};
  std::array<std::vector<double>, 3> field_nodes_m;  // the cells' faces along each axis
  bool field_uniform = true;
  std::vector<double> field_T_K;
  std::vector<std::string> warnings;
  double total_s = 0.0;
  double peak_rss_GB = 0.0;  // of the process so far (getrusage), after the finest level
};

// Reports a stage ("level 2 of 3: solving 1.2e6 cells") and the fraction of the work done.
using ResolveProgressFn = std::function<void(const std::string& stage, double fraction)>;

// The geometry of a scene's unit cell (`[boundary] kind = "periodic"`, sc/bcc/fcc lattices): the
// eighth of the cubic cell between mirror planes, hot and cold faces normal to the axis; the scene's gas
// as the fluid (k_g at the fluid temperature and its temperature jump at every wall; vacuum 0).
Geometry unit_cell_geometry(const Scene& scene, const MaterialLibrary& materials);

// Solves `scene` resolved. Throws tpdnet::Error for a scene it cannot take (liquid bridges, a 2-D bed),
// a grid that would not resolve the necks or the particles, or one over the memory limit (checked for
// every level before the first is solved).
ResolveResult resolve_scene(const Scene& scene, const MaterialLibrary& materials, const ResolveOptions& options,
                            const ResolveProgressFn& progress = {});

// Solves a geometry at the given levels; `k_per_heat_flow` turns the hot set's heat flow into k_eff.
ResolveResult resolve_geometry(const Geometry& geometry, double delta_T_K, double cold_K, double k_per_heat_flow,
                               const ResolveOptions& options, const ResolveProgressFn& progress = {});

}  // namespace tpdnet::resolve
