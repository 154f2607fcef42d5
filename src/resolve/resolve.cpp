// The resolved solve (see resolve.hpp): per level, the grid's face conductances (discretize.cpp), the
// system on the cells a conducting path joins to a fixed set, CG with structured multigrid (the hypre
// module), the heat through the fixed sets; then Richardson over the levels.
#include "tpdnet/resolve/resolve.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <numeric>

#include "base/format.hpp"
#include "resolve/discretize.hpp"
#include "resolve/level.hpp"
#include "resolve/periodic.hpp"
#include "solvers/solver_module.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/physics/correlations.hpp"
#include "tpdnet/physics/hertz.hpp"
#include "tpdnet/run/run.hpp"

namespace tpdnet::resolve {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Bytes per cell, all arrays and hypre's PFMG-CG together: peak RSS over cells was 222 B on the shipped
// DEM bed at 6.0e6 cells (/usr/bin/time -v); rounded up for SMG and smaller grids' fixed costs.
constexpr double bytes_per_cell = 300.0;

// A face between a fixed cell and another cell, kept for the heat flows once the couplings to fixed
// cells are gone from the system.
struct FixedFace {
  std::size_t fixed_cell;
  std::size_t other_cell;
  double conductance_W_per_K;
};

LevelResult solve_level(const Geometry& g, const Grid& grid, double delta_T, double k_per_heat_flow,
                        const ResolveOptions& options, LevelField* field, const std::vector<double>* sphere_guess_K) {
  LevelResult level;
  const auto t0 = Clock::now();
  LevelCells cells = discretize_level(g, grid, options, level);
  Discretization& disc = cells.disc;
  const std::size_t n = cells.size();
  const auto& stride = cells.stride;
  std::vector<double>* faces[3] = {&disc.west, &disc.south, &disc.down};
  const int axis = g.axis, a1 = (axis + 1) % 3;
  const LinkEnds link_ends(cells.links);
  auto coords = [&](std::size_t c) { return cells.coords(c); };
  auto layer_slot = [&](const std::array<int, 3>& ijk) {
    return static_cast<std::size_t>(ijk[a1]) + static_cast<std::size_t>(grid.cells[a1]) * ijk[(axis + 2) % 3];
  };
  const bool planes = g.fixed_by == FixedBy::planes;
  auto plane_conductance = [&](const std::array<int, 3>& ijk, double& low, double& high) {
    low = high = 0.0;
    if (!planes) return;
    if (ijk[axis] == 0) low = disc.low_plane[layer_slot(ijk)];
    if (ijk[axis] == grid.cells[axis] - 1) high = disc.high_plane[layer_slot(ijk)];
  };
  // Calls f(neighbour, conductance) for each of c's six faces that conducts.
  auto for_faces = [&](std::size_t c, const std::array<int, 3>& ijk, auto&& f) {
    for (int d = 0; d < 3; ++d) {
      if (ijk[d] > 0 && (*faces[d])[c] > 0.0) f(c - stride[d], (*faces[d])[c]);
      if (ijk[d] < grid.cells[d] - 1) {
        const std::size_t up = c + stride[d];
        if ((*faces[d])[up] > 0.0) f(up, (*faces[d])[up]);
      }
    }
  };

  // 1. The cells a conducting path joins to a fixed set: the unknowns. The rest are left out.
  std::vector<std::uint8_t> unknown(n, 0);
  {
    std::vector<std::uint8_t> seen(n, 0);
    std::deque<std::size_t> queue;
    for (std::size_t c = 0; c < n; ++c) {
      if (!disc.active[c]) continue;
      const auto ijk = coords(c);
      double low = 0.0, high = 0.0;
      plane_conductance(ijk, low, high);
      if (disc.fixed[c] != 0 || low > 0.0 || high > 0.0) {
        seen[c] = 1;
        queue.push_back(c);
      }
    }
    while (!queue.empty()) {
      const std::size_t c = queue.front();
      queue.pop_front();
      if (disc.fixed[c] == 0) unknown[c] = 1;
      auto visit = [&](std::size_t b, double) {
        if (!seen[b]) {
          seen[b] = 1;
          queue.push_back(b);
        }
      };
      for_faces(c, coords(c), visit);
      link_ends.for_links(c, visit);
    }
    for (std::size_t c = 0; c < n; ++c)
      if (disc.active[c] && !seen[c]) ++level.unconnected_cells;
  }

  // 2. The system for u = T - T_cold on the unknowns; fixed and left-out cells are identity rows.
  StructGridSystem sys;
  sys.cells = grid.cells;
  sys.diagonal.assign(n, 1.0);
  sys.rhs.assign(n, 0.0);
  sys.guess.assign(n, 0.0);
  sys.relative_tolerance = options.tolerance;
  sys.max_iterations = options.max_iterations;
  sys.smg = options.smg;
  auto fixed_rise = [&](std::size_t c) { return disc.fixed[c] > 0 ? delta_T : 0.0; };
  std::vector<FixedFace> fixed_faces;
  const double extent = g.domain.hi[axis] - g.domain.lo[axis];
  for (std::size_t c = 0; c < n; ++c) {
    const auto ijk = coords(c);
    if (disc.fixed[c] != 0) {
      auto keep = [&](std::size_t b, double G) {
        if (disc.fixed[b] != disc.fixed[c]) fixed_faces.push_back({c, b, G});
      };
      for_faces(c, ijk, keep);
      link_ends.for_links(c, keep);
      continue;
    }
    if (!unknown[c]) continue;
    double diag = 0.0, rhs = 0.0;
    auto couple = [&](std::size_t b, double G) {
      diag += G;
      if (disc.fixed[b] != 0) rhs += G * fixed_rise(b);
    };
    for_faces(c, ijk, couple);
    link_ends.for_links(c, couple);
    double low = 0.0, high = 0.0;
    plane_conductance(ijk, low, high);
    diag += low + high;
    rhs += low * delta_T;
    sys.diagonal[c] = diag;
    sys.rhs[c] = rhs;
    const double s = (grid.mid(axis, ijk[axis]) - g.domain.lo[axis]) / extent;
    sys.guess[c] = delta_T * (1.0 - s);
    if (sphere_guess_K && disc.sphere_at[c] >= 0) {
      const double from_coarser = (*sphere_guess_K)[static_cast<std::size_t>(disc.sphere_at[c])];
      if (std::isfinite(from_coarser)) sys.guess[c] = from_coarser;
    }
  }
  // Couplings between two unknowns only (the rest moved to the right-hand side above).
  for (int d = 0; d < 3; ++d) {
    std::vector<double>& f = *faces[d];
    for (std::size_t c = 0; c < n; ++c)
      if (f[c] > 0.0 && !(unknown[c] && unknown[c - stride[d]])) f[c] = 0.0;
  }
  add_links(cells, unknown, sys);
  // The plane conductances of the unknowns, for the heat flows.
  std::vector<std::pair<std::size_t, double>> low_faces, high_faces;
  if (planes)
    for (std::size_t c = 0; c < n; ++c) {
      if (!unknown[c]) continue;
      const auto ijk = coords(c);
      double low = 0.0, high = 0.0;
      plane_conductance(ijk, low, high);
      if (low > 0.0) low_faces.emplace_back(c, low);
      if (high > 0.0) high_faces.emplace_back(c, high);
    }
  disc.low_plane = {};
  disc.high_plane = {};
  sys.west = std::move(disc.west);
  sys.south = std::move(disc.south);
  sys.down = std::move(disc.down);
  level.discretize_s = seconds_since(t0);

  // 3. CG with structured multigrid, on until the heat flows balance (the rows of a good conductor dominate
  //    ||b||: at k_s/k_f = 1e8 a relative residual of 1e-10 leaves the heat leaving the hot set 3% off).
  auto flows = [&](const std::vector<double>& x, double& hot, double& cold) {
    hot = cold = 0.0;
    auto rise = [&](std::size_t c) { return disc.fixed[c] != 0 ? fixed_rise(c) : x[c]; };
    for (const FixedFace& f : fixed_faces)
      (disc.fixed[f.fixed_cell] > 0 ? hot : cold) += f.conductance_W_per_K * (rise(f.fixed_cell) - rise(f.other_cell));
    for (const auto& [c, G] : low_faces) hot += G * (delta_T - x[c]);
    for (const auto& [c, G] : high_faces) cold += G * (0.0 - x[c]);
  };
  sys.accept = [&](const std::vector<double>& x) {
    double hot = 0.0, cold = 0.0;
    flows(x, hot, cold);
    return hot == 0.0 || std::abs(hot + cold) <= options.balance_tolerance * std::abs(hot);
  };
  if (std::all_of(sys.rhs.begin(), sys.rhs.end(), [](double b) { return b == 0.0; }) && fixed_faces.empty())
    throw Error("resolve", "at " + detail::format_number(grid.cells[0], "%g") +
                               " cells a side no conducting path joins the hot set to the cold one (spheres apart "
                               "in vacuum, or necks omitted?)");
  StructGridSolution sol = solve_level_system(sys, level);
  std::vector<double>& u = sol.x;
  for (std::size_t c = 0; c < n; ++c)
    if (disc.fixed[c] != 0) u[c] = fixed_rise(c);

  // 4. The heat leaving the hot and the cold set; k_eff from their mean.
  double q_hot = 0.0, q_cold = 0.0;
  flows(u, q_hot, q_cold);
  if (!(q_hot > 0.0) || !std::isfinite(q_hot) || !std::isfinite(q_cold))
    throw Error("resolve", "at " + detail::format_number(grid.cells[0], "%g") +
                               " cells a side no heat leaves the hot set (" + detail::format_number(q_hot, "%.3g") +
                               " W): nothing conducts between the sets (spheres apart in vacuum?)");
  level.heat_flow_W = q_hot;
  level.heat_flow_cold_W = q_cold;
  level.energy_balance = q_hot != 0.0 ? std::abs(q_hot + q_cold) / std::abs(q_hot) : 0.0;
  level.k_eff_W_per_mK = 0.5 * (q_hot - q_cold) * k_per_heat_flow;
  if (field) {
    for (std::size_t c = 0; c < n; ++c)
      if (!unknown[c] && disc.fixed[c] == 0) u[c] = std::numeric_limits<double>::quiet_NaN();
    field->rise_K = std::move(u);
    field->sphere_at = std::move(disc.sphere_at);
  }
  return level;
}

// A scene's gas whose jump distance reaches a tenth of the mean diameter is refused: in the pores the gas is
// then no continuum (molecules cross a pore from wall to wall), and a continuum of k_g with a jump at the walls
// keeps conducting through the pores as the pressure falls (insulated spheres in a continuous gas: about 0.4
// k_g on an sc cell at c = 0.5), where the gas's conduction vanishes with the pressure.
constexpr double max_jump_over_diameter = 0.1;
void check_slip_regime(const Geometry& g, const Scene& scene, const ResolveOptions& options) {
  if (!options.temperature_jump || !(g.fluid_conductivity_W_per_mK > 0.0)) return;
  const double M = 2.0 * g.wall_jump_m, ratio = M / g.mean_diameter_m;
  if (ratio <= max_jump_over_diameter) return;
  throw Error("[fluid] pressure_Pa",
              "pressure_Pa = " + detail::format_number(scene.fluid.pressure_Pa, "%.4g") +
                  " puts the gas past the slip regime at the particles' scale (temperature-jump distance M = " +
                  detail::format_number(M, "%.3g") + " m, M/d = " + detail::format_number(ratio, "%.3g") +
                  "): the resolve's continuum gas with a jump at the walls would keep conducting through the pores, "
                  "where molecules cross them wall to wall; it holds up to M/d = 0.1, from pressure_Pa = " +
                  detail::format_number(scene.fluid.pressure_Pa * ratio / max_jump_over_diameter, "%.3g") +
                  " here. Below that no reference resolves the gas");
}

// The widest side of the cell holding p; 0 outside the grid.
double local_width(const Grid& grid, const Vec3& p) {
  double w = 0.0;
  for (int d = 0; d < 3; ++d) {
    const auto& x = grid.nodes_m[d];
    if (p[d] < x.front() - 1e-12 * (x.back() - x.front()) || p[d] > x.back() + 1e-12 * (x.back() - x.front()))
      return 0.0;
    const auto it = std::upper_bound(x.begin(), x.end(), p[d]);
    const int i = std::clamp(static_cast<int>(it - x.begin()) - 1, 0, grid.cells[d] - 1);
    w = std::max(w, grid.width(d, i));
  }
  return w;
}

// Unit cells are graded about the planes of their contacts and narrow gaps: the pairs closer than
// 1.25 (r_i + r_j) whose radical point lies in the domain. Beds stay uniform (their gaps are everywhere).
Grading grading_for(const Geometry& g, const ResolveOptions& o, double finest_cpd) {
  Grading out;
  if (g.fixed_by != FixedBy::planes || o.grading == 1.0) return out;
  const double tol = 1e-9 * g.mean_diameter_m;
  for (const Vec3& m : g.gap_points_m)
    for (int k = 0; k < 3; ++k) {
      auto& foci = out.foci_m[k];
      if (std::none_of(foci.begin(), foci.end(), [&](double x) { return std::abs(x - m[k]) <= tol; }))
        foci.push_back(m[k]);
    }
  if (o.grading > 1.0) {
    out.grading = o.grading;
  } else {
    // Automatic: 8, or finer where a neck needs it (neck_min_cells across its radius at the coarsest level).
    out.grading = 8.0;
    if (g.min_neck_radius_m > 0.0) {
      const double h_coarsest = g.mean_diameter_m / finest_cpd * std::pow(o.refinement, o.levels - 1);
      out.grading = std::max(out.grading, 1.25 * h_coarsest * o.neck_min_cells / g.min_neck_radius_m);
    }
    out.grading = std::min(out.grading, 512.0);
  }
  return out;
}

// Resolved necks converge slowly and from below (docs/resolve.md, the necks' check): an estimate from the levels
// does not cover their error. Said in a warning wherever no check against links replaces it.
constexpr const char* resolved_necks_warning =
    "resolved necks converge slowly and from below, at a/R = 0.05 8% under their links at 16 cells across: the "
    "estimate from the levels does not cover that";

// What a periodic cell's vacuum conducts, as a share of its best solid's k (see resolve_geometry).
constexpr double vacuum_trace_share = 1e-16;

// The default finest resolution.
double finest_cells_per_diameter(const Geometry& g, const ResolveOptions& o) {
  if (o.cells_per_diameter > 0.0) return o.cells_per_diameter;
  return g.fixed_by == FixedBy::planes ? 96.0 : 16.0;
}

}  // namespace

ResolveResult resolve_geometry(const Geometry& given, double delta_T_K, double cold_K, double k_per_heat_flow,
                               const ResolveOptions& given_options, const ResolveProgressFn& progress) {
  const auto t0 = Clock::now();
  const bool drop_jump = !given_options.temperature_jump && given.wall_jump_m > 0.0;
  // A periodic cell in vacuum: hypre's PFMG and SMG return NaN on a periodic grid whose vacuum cells are
  // decoupled identity rows (measured on touching sc, bcc and fcc cells, linked or resolved necks), so its
  // vacuum conducts 1e-16 of the best solid's k instead (k_eff moves by about that share), four samples a face.
  const bool vacuum_trace = given.fixed_by == FixedBy::periodic && !(given.fluid_conductivity_W_per_mK > 0.0);
  Geometry changed;  // the geometry without its temperature jump (temperature_jump off) or with the trace
  if (drop_jump || vacuum_trace) {
    changed = given;
    if (drop_jump) changed.wall_jump_m = 0.0;
    if (vacuum_trace) {
      double k_max = 0.0;
      for (const SolidSphere& s : given.spheres) k_max = std::max(k_max, s.conductivity_W_per_mK);
      changed.fluid_conductivity_W_per_mK = vacuum_trace_share * k_max;
      changed.vacuum = true;
    }
  }
  ResolveOptions options = given_options;
  if (vacuum_trace && options.samples == 0) options.samples = 4;
  const Geometry& g = drop_jump || vacuum_trace ? changed : given;
  if (options.levels < 1 || options.levels > 6) throw Error("resolve: levels", "must lie in [1, 6]");
  if (!(options.refinement > 1.0 && options.refinement <= 4.0))
    throw Error("resolve: refinement", "must lie in (1, 4]");
  if (options.samples < 0 || options.samples > 16) throw Error("resolve: samples", "must lie in [0, 16]");
  if (g.spheres.empty()) throw Error("resolve", "the bed has no particles");
  ResolveResult out;
  out.fluid_W_per_mK = given.fluid_conductivity_W_per_mK;
  out.wall_jump_m = g.wall_jump_m;
  if (g.fluid_conductivity_W_per_mK > 0.0 && given.wall_jump_m > 0.0) {
    const std::string M = detail::format_number(2.0 * given.wall_jump_m, "%.3g") + " m";
    if (!options.temperature_jump)
      out.warnings.push_back(
          "--no-temperature-jump: the gas is the continuum's, with no jump at the solid surfaces "
          "(the network's temperature-jump distance is M = " +
          M + ")");
    else if (2.0 * given.wall_jump_m > 0.01 * g.mean_diameter_m)
      out.warnings.push_back(
          "the gas is rarefied at the particles' scale (temperature-jump distance M = " + M +
          ", M/d = " + detail::format_number(2.0 * given.wall_jump_m / g.mean_diameter_m, "%.2g") +
          "): the resolve carries it as a jump g = M/2 at every solid surface, the slip regime's physics, which "
          "across a gap narrower than M is Kennard's interpolation k_g / (1 + M/l), as in the network; the gas "
          "inside the pores stays a continuum of k_g, which overstates its own conduction by about M over the "
          "pore size");
  }
  out.solid_W_per_mK = g.spheres.front().conductivity_W_per_mK;
  for (const auto& s : g.spheres)
    if (s.fixed == 0) {
      out.solid_W_per_mK = s.conductivity_W_per_mK;  // of a free particle (the fixed ones are isothermal)
      break;
    }
  out.spheres = g.spheres.size();
  out.necks = static_cast<std::size_t>(
      std::count_if(g.necks.begin(), g.necks.end(), [](const SolidNeck& n) { return n.radius_m > 0.0; }));
  out.min_neck_radius_m = g.min_neck_radius_m;

  const double finest = finest_cells_per_diameter(g, options);
  const Grading grading = grading_for(g, options, finest);
  out.grading = grading.grading;
  std::vector<Grid> grids;
  std::vector<double> cpd;
  for (int l = 0; l < options.levels; ++l) {
    const double scale = std::pow(options.refinement, options.levels - 1 - l);
    cpd.push_back(finest / scale);
    grids.push_back(make_grid(g, cpd.back(), grading, scale));
  }
  for (std::size_t l = 1; l < grids.size(); ++l)
    if (grids[l].size() <= grids[l - 1].size())
      throw Error("resolve: cells_per_diameter",
                  "levels " + std::to_string(l) + " and " + std::to_string(l + 1) + " round to the same grid (" +
                      std::to_string(grids[l].cells[0]) + " x " + std::to_string(grids[l].cells[1]) + " x " +
                      std::to_string(grids[l].cells[2]) +
                      " cells; a periodic cell's axes take multiples of 8): raise cells_per_diameter or refinement");
  // Refuse before any work: a particle or neck the coarsest grid cannot see, a level too big.
  const Grid& coarse = grids.front();
  const double h_max = coarse.max_width();
  double r_min = std::numeric_limits<double>::infinity();
  for (const auto& s : g.spheres) r_min = std::min(r_min, s.radius_m);
  constexpr double min_cells_across_particle = 4.0;
  if (2.0 * r_min < min_cells_across_particle * h_max)
    throw Error(
        "resolve: cells_per_diameter",
        "the coarsest level (" + detail::format_number(cpd.front(), "%.3g") +
            " cells per mean diameter) puts fewer than 4 cells across the smallest particle (radius " +
            detail::format_number(r_min, "%.4g") + " m): raise cells_per_diameter to at least " +
            detail::format_number(std::ceil(finest * min_cells_across_particle * h_max / (2.0 * r_min)), "%.0f"));
  // Each neck against the cells at its contact point: narrower than link_below_cells of the finest level's
  // cells (beds and periodic cells), a link between its spheres' cells at every level; else resolved, with
  // neck_min_cells across its radius at the coarsest level.
  if (!(options.link_below_cells >= 0.0 && options.link_below_cells <= 1.0))
    throw Error("resolve: link_below_cells", "must lie in [0, 1] (cells of the finest level)");
  const bool may_link = g.fixed_by != FixedBy::planes && options.link_below_cells > 0.0;
  Geometry with_links;  // g with its sub-grid necks marked linked, when it has any
  std::vector<char> linked(g.necks.size(), 0);
  const Grid& fine = grids.back();
  double worst = std::numeric_limits<double>::infinity(), worst_h = 0.0, worst_a = 0.0, worst_fine_h = 0.0;
  std::size_t resolved_necks = 0;
  const PeriodicBox cell_box = periodic_box(g);
  for (std::size_t n = 0; n < g.necks.size(); ++n) {
    const SolidNeck& nk = g.necks[n];
    if (nk.radius_m <= 0.0) continue;  // a lens cut only
    Vec3 p = contact_point_m(g, nk);
    cell_box.wrap(p);  // a periodic cell's contact, in the cell
    const double h = local_width(coarse, p), h_fine = local_width(fine, p);
    if (h <= 0.0) continue;  // outside the domain
    if (may_link && nk.radius_m < options.link_below_cells * h_fine) {
      linked[n] = 1;
      continue;
    }
    ++resolved_necks;
    if (nk.radius_m / h < worst) worst = nk.radius_m / h, worst_h = h, worst_a = nk.radius_m, worst_fine_h = h_fine;
  }
  if (worst < options.neck_min_cells) {
    const double needed = finest * options.neck_min_cells / worst;
    const std::string link =
        may_link ? ", or cells_per_diameter <= " +
                       detail::format_number(std::floor(finest * options.link_below_cells * worst_fine_h / worst_a),
                                             "%.0f") +
                       " to carry it as a link (a neck under link_below_cells = " +
                       detail::format_number(options.link_below_cells, "%g") + " of the finest cells)"
                 : std::string();
    throw Error("resolve: cells_per_diameter",
                "the coarsest level's cells at a contact (" + detail::format_number(worst_h, "%.3g") +
                    " m) do not resolve its neck (radius " + detail::format_number(worst_a, "%.3g") + " m) with " +
                    detail::format_number(options.neck_min_cells, "%g") +
                    " cell(s) across the radius: it needs cells_per_diameter >= " +
                    detail::format_number(std::ceil(needed), "%.0f") + " at the finest level (or a finer grading)" +
                    link + ", or --omit-necks to solve without the contacts");
  }
  if (resolved_necks > 0)
    out.warnings.push_back(std::to_string(resolved_necks) + " neck(s) are resolved as solid (" +
                           resolved_necks_warning +
                           (may_link ? "); link_below_cells up to 1 carries those under a cell as links"
                                     : "); the eighth cell's mirror planes take no links"));
  const bool any_linked = std::find(linked.begin(), linked.end(), 1) != linked.end();
  if (any_linked) {
    with_links = g;
    for (std::size_t n = 0; n < linked.size(); ++n) with_links.necks[n].linked = linked[n] != 0;
    out.linked_necks = static_cast<std::size_t>(std::count(linked.begin(), linked.end(), 1));
  }
  const Geometry& solved = any_linked ? with_links : g;
  for (std::size_t l = 0; l < grids.size(); ++l) {
    const double gb = static_cast<double>(grids[l].size()) * bytes_per_cell / 1e9;
    if (gb > options.max_memory_GB)
      throw Error("resolve: max_memory_GB",
                  "level " + std::to_string(l + 1) + " (" + std::to_string(grids[l].cells[0]) + " x " +
                      std::to_string(grids[l].cells[1]) + " x " + std::to_string(grids[l].cells[2]) +
                      " cells) would need about " + detail::format_number(gb, "%.3g") + " GB, over the limit of " +
                      detail::format_number(options.max_memory_GB, "%g") +
                      " GB; lower cells_per_diameter or raise the limit");
  }

  double work_total = 0.0, work_done = 0.0;
  for (const Grid& gr : grids) work_total += static_cast<double>(gr.size());
  std::vector<double> k_levels, spacings;  // spacings: N^(-1/3) of each level's N cells (Roache's h)
  // Each sphere's first guess (held sets, planes): the geometry's own on the coarsest level, then its mean
  // rise on the level before.
  std::vector<double> sphere_guess_K =
      g.first_guess_rise_K.size() == g.spheres.size() ? g.first_guess_rise_K : std::vector<double>{};
  const bool periodic = g.fixed_by == FixedBy::periodic;
  std::vector<int> each_sphere(g.spheres.size());  // each sphere its own group (mean_rise_K)
  std::iota(each_sphere.begin(), each_sphere.end(), 0);
  for (std::size_t l = 0; l < grids.size(); ++l) {
    if (progress)
      progress("level " + std::to_string(l + 1) + " of " + std::to_string(grids.size()) + ": " +
                   std::to_string(grids[l].size()) + " cells",
               work_done / work_total);
    const bool last = l + 1 == grids.size();
    LevelField field;
    // Held sets and planes keep every level's field: its spheres' temperatures start the next level's.
    LevelResult level =
        periodic ? solve_periodic_level(solved, grids[l], delta_T_K, k_per_heat_flow, options, last ? &field : nullptr)
                 : solve_level(solved, grids[l], delta_T_K, k_per_heat_flow, options, &field,
                               sphere_guess_K.empty() ? nullptr : &sphere_guess_K);
    level.cells_per_diameter = cpd[l];
    level.estimated_memory_GB = static_cast<double>(grids[l].size()) * bytes_per_cell / 1e9;
    if (vacuum_trace && !(level.k_eff_W_per_mK > 1e6 * g.fluid_conductivity_W_per_mK))
      throw Error("resolve", "at " + std::to_string(grids[l].cells[0]) +
                                 " cells a side only the vacuum's trace crosses the periodic cell: nothing conducts "
                                 "across it (spheres apart in vacuum, or necks omitted?)");
    k_levels.push_back(level.k_eff_W_per_mK);
    spacings.push_back(std::cbrt(1.0 / static_cast<double>(grids[l].size())));
    if (!level.solver_note.empty())
      out.warnings.push_back("level of " + detail::format_number(level.cells_per_diameter, "%.3g") +
                             " cells per diameter: " + level.solver_note);
    out.levels.push_back(level);
    work_done += static_cast<double>(grids[l].size());
    if (last) {
      // Per-particle means and, on request, the field.
      std::vector<int> particle_of_sphere(g.spheres.size());
      int particles = 0;
      for (std::size_t s = 0; s < g.spheres.size(); ++s) {
        particle_of_sphere[s] = g.spheres[s].particle;
        particles = std::max(particles, g.spheres[s].particle + 1);
      }
      if (particles > 0) {
        out.particle_T_K = mean_rise_K(field, particle_of_sphere, static_cast<std::size_t>(particles));
        for (double& t : out.particle_T_K) t += cold_K;
      }
      if (options.keep_field) {
        out.field_cells = grids[l].cells;
        out.field_nodes_m = grids[l].nodes_m;
        out.field_uniform = grids[l].uniform;
        out.field_T_K = std::move(field.rise_K);
        for (double& t : out.field_T_K) t += cold_K;
      }
    } else if (!periodic) {
      sphere_guess_K = mean_rise_K(field, each_sphere, g.spheres.size());
    }
  }
  if (progress) progress("done", 1.0);
  out.k_eff = richardson(k_levels, spacings, 1.0);
  if (!out.k_eff.not_asymptotic.empty())
    out.warnings.push_back("the levels are not in the asymptotic range (" + out.k_eff.not_asymptotic +
                           "): k_eff is the finest level's and its error estimate a guess, not a bound; raise "
                           "--cells-per-diameter (and, with necks, --neck-min-cells) until the levels converge");
  for (const LevelResult& l : out.levels)
    if (l.energy_balance > 1e-6)
      out.warnings.push_back("level of " + detail::format_number(l.cells_per_diameter, "%.3g") +
                             " cells per diameter: the heat flows balance to " +
                             detail::format_number(l.energy_balance, "%.2g") + " only");
  out.total_s = seconds_since(t0);
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) == 0) out.peak_rss_GB = static_cast<double>(usage.ru_maxrss) * 1024.0 / 1e9;
  return out;
}

namespace {

// A cubic lattice's conventional cell: its edge from the nearest-neighbour distance, its sites in edges.
struct CubicCell {
  double edge_m = 0.0;
  std::vector<Vec3> basis;
};
CubicCell cubic_cell(LatticeKind kind, double nearest_m) {
  switch (kind) {
    case LatticeKind::sc:
      return {nearest_m, {{0, 0, 0}}};
    case LatticeKind::bcc:
      return {2.0 * nearest_m / std::sqrt(3.0), {{0, 0, 0}, {0.5, 0.5, 0.5}}};
    case LatticeKind::fcc:
      return {std::sqrt(2.0) * nearest_m, {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}}};
    case LatticeKind::hex2d:
      break;
  }
  throw InternalError("resolve", "a cubic cell of a 2-D lattice");
}

}  // namespace

Geometry unit_cell_geometry(const Scene& scene, const MaterialLibrary& library) {
  const PackingOptions& p = scene.packing;
  if (p.source != PackingSource::lattice || p.lattice == LatticeKind::hex2d)
    throw Error("[boundary] kind",
                "the unit cell is a lattice's (sc, bcc or fcc); another periodic bed (a file's, a periodic3d cell) is "
                "resolved as its own periodic cell by resolve_scene");
  const MaterialLibrary materials = with_scene_materials(library, scene);
  const Solid& solid = materials.solid(scene.material);
  const double r = p.radius_m;
  const double nn = p.spacing_m.value_or(2.0 * r);  // nearest-neighbour distance
  const CubicCell cubic = cubic_cell(p.lattice, nn);
  const double a = cubic.edge_m;
  const std::vector<Vec3>& basis = cubic.basis;
  Geometry g;
  g.axis = scene.boundary.axis;
  g.fixed_by = FixedBy::planes;
  if (scene.fluid.has_gas()) {  // the gas at the fluid temperature, its jump at every wall; vacuum conducts nothing
    const FluidReport gas = scene_gas(scene, materials);  // the network's k_g and M
    g.fluid_conductivity_W_per_mK = gas.gas_conductivity_W_per_mK;
    g.wall_jump_m = 0.5 * gas.jump_distance_m;  // M over its two walls
  }
  g.mean_diameter_m = 2.0 * r;
  const double half = 0.5 * a;
  g.domain.lo = {0.0, 0.0, 0.0};
  g.domain.hi = {half, half, half};
  // Every site whose sphere reaches into the eighth cell [0, a/2]^3 (its corners are sites), and the
  // contact or gap points of all near pairs of sites about it, which the grid is graded about.
  std::vector<Vec3> sites;
  const double tol = 1e-9 * a;
  for (int k = -1; k <= 1; ++k)
    for (int j = -1; j <= 1; ++j)
      for (int i = -1; i <= 1; ++i)
        for (const Vec3& b : basis) {
          const Vec3 c{a * (i + b[0]), a * (j + b[1]), a * (k + b[2])};
          sites.push_back(c);
          bool reaches = true;
          // (closed: a touching neighbour outside keeps its neck into the cell)
          for (int d = 0; d < 3 && reaches; ++d) reaches = c[d] + r >= -tol && c[d] - r <= half + tol;
          if (reaches) g.spheres.push_back({c, r, solid.conductivity_W_per_mK, -1, 0});
        }
  for (std::size_t s = 0; s < sites.size(); ++s)
    for (std::size_t t = s + 1; t < sites.size(); ++t) {
      double d2 = 0.0;
      Vec3 m{};
      bool inside = true;
      for (int d = 0; d < 3; ++d) {
        d2 += std::pow(sites[t][d] - sites[s][d], 2);
        m[d] = 0.5 * (sites[s][d] + sites[t][d]);
        inside = inside && m[d] >= -tol && m[d] <= half + tol;
      }
      if (inside && std::sqrt(d2) <= 1.25 * 2.0 * r) g.gap_points_m.push_back(m);
    }
  // Touching neighbours get the Hertz neck of the scene's contact force.
  if (nn <= 2.0 * r * (1.0 + p.contact_tolerance)) {
    if (!p.contact_force_N)
      throw Error("[packing] contact_force_N",
                  "touching lattice spheres need a contact force for their contact necks (or spacing_m > 2 radius_m)");
    const double E = hertz::effective_modulus_Pa(solid.youngs_modulus_Pa, solid.poisson_ratio, solid.youngs_modulus_Pa,
                                                 solid.poisson_ratio);
    const double a_c =
        hertz::contact_radius_m(*p.contact_force_N, hertz::contact_law_radius_m(scene.models.hertz_radius, r, r), E);
    g.min_neck_radius_m = a_c;
    for (std::size_t s = 0; s < g.spheres.size(); ++s)
      for (std::size_t t = s + 1; t < g.spheres.size(); ++t) {
        double d2 = 0.0;
        for (int d = 0; d < 3; ++d) d2 += std::pow(g.spheres[s].centre_m[d] - g.spheres[t].centre_m[d], 2);
        if (std::sqrt(d2) <= nn * (1.0 + 1e-9)) g.necks.push_back({static_cast<int>(s), static_cast<int>(t), a_c});
      }
  }
  return g;
}

namespace {

constexpr double isothermal_factor = 1e6;

void set_bounds(ResolveResult& r, double porosity) {
  r.porosity = porosity;
  if (r.solid_W_per_mK >= r.fluid_W_per_mK) {
    r.hashin_shtrikman_lower_W_per_mK =
        correlations::hashin_shtrikman_lower_W_per_mK(r.solid_W_per_mK, r.fluid_W_per_mK, porosity);
    r.hashin_shtrikman_upper_W_per_mK =
        correlations::hashin_shtrikman_upper_W_per_mK(r.solid_W_per_mK, r.fluid_W_per_mK, porosity);
  }
}

Geometry bed_geometry(const Scene& scene, const MaterialLibrary& library, const RunResult& net,
                      const BoundaryAssignment& boundary, const ResolveOptions& options,
                      std::vector<std::string>& warnings) {
  const Packing& packing = *net.packing;
  const MaterialLibrary materials = with_scene_materials(library, scene);
  Geometry g;
  g.axis = scene.boundary.axis;
  g.fixed_by = FixedBy::spheres;
  g.fluid_conductivity_W_per_mK = net.fluid.gas_conductivity_W_per_mK;
  g.wall_jump_m = 0.5 * net.fluid.jump_distance_m;  // the network's M over its two walls
  double diameter_sum = 0.0;
  for (std::size_t i = 0; i < packing.size(); ++i) {
    const Particle& p = packing.particles[i];
    const int fixed = boundary.role[i] == NodeRole::hot ? 1 : boundary.role[i] == NodeRole::cold ? -1 : 0;
    g.spheres.push_back({p.position_m, p.radius_m, materials.solid(packing.material_of(i)).conductivity_W_per_mK,
                         static_cast<int>(i), fixed});
    diameter_sum += 2.0 * p.radius_m;
  }
  g.mean_diameter_m = diameter_sum / static_cast<double>(packing.size());
  // The hot and cold particles are isothermal, as the network's sets are: their solid conducts 1e6 times
  // better than anything else in the bed (cells whose centre lies in them hold the set's temperature).
  double k_max = g.fluid_conductivity_W_per_mK;
  for (const auto& s : g.spheres) k_max = std::max(k_max, s.conductivity_W_per_mK);
  for (auto& s : g.spheres)
    if (s.fixed != 0) s.conductivity_W_per_mK = isothermal_factor * k_max;
  g.domain = sphere_bounding_box(packing);
  if (scene.boundary.kind == BoundaryKind::coaxial) {
    g.cylinder_axis_point_m = boundary.axis_point_m;
    for (const Particle& p : packing.particles)
      g.cylinder_radius_m =
          std::max(g.cylinder_radius_m, radial_distance_m(p.position_m, boundary.axis_point_m, g.axis) + p.radius_m);
  }
  // Every contact gets a neck of the network's Hertz radius; overlapping spheres' lenses are cut to it (or
  // kept whole with overlap_contacts). Without necks, a lens is cut whole: no solid meets another.
  const auto& contacts = *net.contacts;
  const auto& radii = net.conductances.contact_radius_m;
  g.min_neck_radius_m = std::numeric_limits<double>::infinity();
  g.cut_overlap_lenses = !options.overlap_contacts;
  int wider = 0;
  for (std::size_t c = 0; c < contacts.size() && c < radii.size(); ++c) {
    const Contact& ct = contacts[c];
    const double a = options.omit_necks ? 0.0 : radii[c];
    const double ri = packing.particles[static_cast<std::size_t>(ct.i)].radius_m;
    const double rj = packing.particles[static_cast<std::size_t>(ct.j)].radius_m;
    const double d = ct.distance_m;
    const double x = radical_plane_distance_m(d, ri, rj);
    const double overlap_circle = ct.overlap_m > 0.0 ? std::sqrt(std::max(0.0, ri * ri - x * x)) : 0.0;
    if (overlap_circle > a) {
      ++wider;
      if (options.overlap_contacts) continue;  // the overlap circle is the contact
    }
    if (a <= 0.0 && overlap_circle <= 0.0) continue;  // nothing to add or cut
    g.necks.push_back({ct.i, ct.j, a});
    if (a > 0.0) g.min_neck_radius_m = std::min(g.min_neck_radius_m, a);
  }
  if (!std::isfinite(g.min_neck_radius_m)) g.min_neck_radius_m = 0.0;
  if (options.omit_necks)
    warnings.push_back(
        "contact necks omitted (--omit-necks): no solid meets another (overlap lenses are fluid), so "
        "the network's solid contacts are not in this solve");
  if (wider > 0 && !options.omit_necks)
    warnings.push_back(
        std::to_string(wider) +
        " contacts overlap over a circle wider than their Hertz contact radius (a bed "
        "settled with a softened modulus): " +
        (options.overlap_contacts
             ? std::string("the resolved solid contact there is the overlap circle, wider than the network's")
             : std::string("their lenses are solid only within the Hertz radius, fluid beyond (the "
                           "network's contact; the fluid film left between the truncated "
                           "lenses is as thin as the overlap)")));
  return g;
}

// A lattice's periodic block (3 cubic cells a side for sc, 2 for bcc and fcc, so that the minimum image is
// unique), its sites shifted off the grid's planes, with the materials, gas and necks of its eighth cell.
Geometry lattice_block_geometry(const Scene& scene, const Geometry& eighth) {
  const PackingOptions& p = scene.packing;
  const double r = p.radius_m, nn = p.spacing_m.value_or(2.0 * r);
  const CubicCell cubic = cubic_cell(p.lattice, nn);
  const int blocks = p.lattice == LatticeKind::sc ? 3 : 2;
  const double L = blocks * cubic.edge_m;
  Geometry cell = eighth;
  cell.spheres.clear();
  cell.necks.clear();
  cell.gap_points_m.clear();
  const double k_s = eighth.spheres.front().conductivity_W_per_mK;
  const Vec3 shift{0.23, 0.31, 0.17};  // of a cubic cell: no site on a cell face of the grid
  for (int k = 0; k < blocks; ++k)
    for (int j = 0; j < blocks; ++j)
      for (int i = 0; i < blocks; ++i)
        for (const Vec3& b : cubic.basis) {
          const Vec3 c{(i + b[0] + shift[0]) * cubic.edge_m, (j + b[1] + shift[1]) * cubic.edge_m,
                       (k + b[2] + shift[2]) * cubic.edge_m};
          cell.spheres.push_back({c, r, k_s, static_cast<int>(cell.spheres.size()), 0});
        }
  cell.necks = touching_necks(cell.spheres, L, nn, eighth.min_neck_radius_m);
  return periodize(cell, {L, L, L});
}

// A lattice's periodic block is solved at this many cells per diameter unless told otherwise: in vacuum, and in
// a gas, whose films the faces integrate (resolve/film_face) but whose cores lie inside the cells at 16
// (measured, touching ss304 sc in air at a/R = 0.01: levels 0.4149, 0.4214, 0.4308 W/(m K) at 7-16 cells per
// diameter, not asymptotic; 0.4296, 0.4259, 0.4236 at 21-48, 0.4203 +- 0.0042).
constexpr double block_cells_per_diameter = 16.0;
constexpr double gas_block_cells_per_diameter = 48.0;

// Whether a lattice's necks are narrower than link_below_cells of a periodic block's cells at
// `cells_per_diameter`: links there.
bool necks_link_in_block(const Geometry& eighth, const ResolveOptions& options, double cells_per_diameter) {
  return !eighth.necks.empty() && options.link_below_cells > 0.0 &&
         eighth.min_neck_radius_m < options.link_below_cells * eighth.mean_diameter_m / cells_per_diameter;
}

// The lattice of `eighth` (its materials, gas and necks) solved as its periodic block.
ResolveResult resolve_lattice_block(const Scene& scene, const Geometry& eighth, double dT,
                                    const ResolveOptions& options, const ResolveProgressFn& progress = {}) {
  const Geometry block = lattice_block_geometry(scene, eighth);
  const double edge = block.domain.hi[0] - block.domain.lo[0];
  return resolve_geometry(block, dT, scene.boundary.cold_K, 1.0 / (edge * dT), options, progress);
}

// The eighth cell's resolved necks against the periodic block's links, in vacuum (where the necks carry all the
// heat): the two differ by more than either's levels show (measured on touching ss304 sc cells at their
// defaults: the eighth cell 7% under the block at a/R = 0.01 and 8% under at 0.05, where the block meets the
// first-order theory within 0.14% and 0.7%; tests/test_resolve_links.cpp). A neck's conductance error moves k_eff in a
// gas by at most what it moves it in vacuum (the gas conducts beside the neck), so the difference and the block's own
// estimate are added to the run's estimate.
void check_necks_against_links(const Scene& scene, const Geometry& eighth, double dT, double k_per_heat_flow,
                               const ResolveOptions& options, ResolveResult& out) {
  ResolveResult::NeckCheck check;
  Geometry vacuum = eighth;
  vacuum.fluid_conductivity_W_per_mK = 0.0;
  vacuum.wall_jump_m = 0.0;
  check.eighth_vacuum_W_per_mK =
      eighth.fluid_conductivity_W_per_mK > 0.0
          ? resolve_geometry(vacuum, dT, scene.boundary.cold_K, k_per_heat_flow, options).k_eff.value
          : out.k_eff.value;
  // The block as its links were checked (tests/test_resolve_links.cpp): the default levels, samples and
  // preconditioner at 16 cells per diameter, whatever the run's own (measured: SMG alone fails on it, NaN).
  ResolveOptions block_options;
  block_options.cells_per_diameter = block_cells_per_diameter;
  block_options.tolerance = options.tolerance;
  block_options.balance_tolerance = options.balance_tolerance;
  block_options.max_iterations = options.max_iterations;
  block_options.max_memory_GB = options.max_memory_GB;
  const ResolveResult linked = resolve_lattice_block(scene, vacuum, dT, block_options);
  check.block_vacuum_W_per_mK = linked.k_eff.value;
  check.block_error_estimate_W_per_mK = linked.k_eff.error_estimate;
  check.added_W_per_mK =
      std::abs(check.eighth_vacuum_W_per_mK - check.block_vacuum_W_per_mK) + check.block_error_estimate_W_per_mK;
  out.k_eff.error_estimate += check.added_W_per_mK;
  // The check replaces the warning that the levels do not cover the resolved necks.
  std::erase_if(out.warnings, [](const std::string& w) { return w.find(resolved_necks_warning) != std::string::npos; });
  out.k_eff.note += ", plus the necks' check against links";
  const double share = check.added_W_per_mK / out.k_eff.value;
  if (share > 0.01)
    out.warnings.push_back(
        "the resolved necks are uncertain by " + detail::format_number(100.0 * share, "%.2g") +
        "% of k_eff (in vacuum the eighth cell's necks give " +
        detail::format_number(check.eighth_vacuum_W_per_mK, "%.5g") + " W/(m K), the periodic block's links " +
        detail::format_number(check.block_vacuum_W_per_mK, "%.5g") +
        " W/(m K)): the estimate includes it (measured: it did not shrink at up to 16 cells across a neck)");
  out.neck_check = check;
}

// What both lattice resolves report beside k_eff: the Hashin-Shtrikman bounds at the lattice's porosity, the
// network of the same periodic lattice (none when no chain of contacts crosses the cell), the scene's name.
void finish_lattice_result(const Scene& scene, const MaterialLibrary& materials, ResolveResult& out) {
  const double r = scene.packing.radius_m;
  const CubicCell cubic = cubic_cell(scene.packing.lattice, scene.packing.spacing_m.value_or(2.0 * r));
  set_bounds(out, 1.0 - static_cast<double>(cubic.basis.size()) * sphere_volume_m3(r) /
                            (cubic.edge_m * cubic.edge_m * cubic.edge_m));
  try {
    SceneRunner runner(scene, materials);
    const RunResult net = runner.run(scene);
    if (net.ok()) {
      out.network_k_eff_W_per_mK = net.keff.k_eff_W_per_mK;
      out.network_model = net.conduction_model;
    }
  } catch (const Error& e) {
    out.warnings.push_back(std::string("no network value beside it: ") + e.what());
  }
  out.scene = scene.name;
}

// A bed whose box is periodic on all three axes (a file bed, a periodic3d DEM cell): the cell with its images
// under a mean gradient along the axis, the network's contacts as necks, beside the network's own value.
ResolveResult resolve_periodic_bed(const Scene& scene, const MaterialLibrary& materials, const ResolveOptions& options,
                                   const ResolveProgressFn& progress) {
  SceneRunner runner(scene, materials);
  const RunResult net = runner.run(scene);
  if (!net.ok()) throw SolverFailure("resolve", "the network solve of the same scene failed: " + net.failure());
  const Packing& packing = *net.packing;
  BoundaryAssignment free;  // no sets: every sphere conducts as its material
  free.role.assign(packing.size(), NodeRole::free);
  std::vector<std::string> warnings;
  Geometry base = bed_geometry(scene, materials, net, free, options, warnings);
  base.axis = scene.boundary.axis;
  const Vec3 L = packing.box.length_m;
  const Geometry g = periodize(base, L);
  check_slip_regime(g, scene, options);
  const double dT = scene.boundary.hot_K - scene.boundary.cold_K;
  const int a = g.axis;
  const double area = L[(a + 1) % 3] * L[(a + 2) % 3];
  ResolveResult out = resolve_geometry(g, dT, scene.boundary.cold_K, L[a] / (area * dT), options, progress);
  set_bounds(out, net.porosity.porosity);
  out.scene = scene.name;
  out.domain = "the bed's periodic cell (" + std::to_string(packing.size()) +
               " spheres and their images) under a mean gradient along " + std::string(1, "xyz"[a]);
  out.network_k_eff_W_per_mK = net.keff.k_eff_W_per_mK;
  out.network_model = net.conduction_model;
  out.warnings.insert(out.warnings.begin(), warnings.begin(), warnings.end());
  return out;
}

}  // namespace

ResolveResult resolve_scene(const Scene& scene, const MaterialLibrary& materials, const ResolveOptions& options,
                            const ResolveProgressFn& progress) {
  if (scene.fluid.liquid) throw Error("[fluid] liquid", "the resolved solve has no liquid bridges: solve the dry bed");
  const double dT = scene.boundary.hot_K - scene.boundary.cold_K;
  if (scene.boundary.kind == BoundaryKind::periodic && scene.packing.source != PackingSource::lattice)
    return resolve_periodic_bed(scene, materials, options, progress);
  if (scene.boundary.kind == BoundaryKind::periodic) {
    Geometry g = unit_cell_geometry(scene, materials);
    check_slip_regime(g, scene, options);
    if (options.omit_necks) g.necks.clear();
    // Necks narrower than link_below_cells of the cells a periodic block gets (at its default 16 cells per
    // diameter in vacuum, 48 in a gas): the block with its contacts as links (the eighth cell's mirror planes
    // would cut the links) and, in a gas, the films between its spheres over the faces. Wider necks stay
    // resolved in the eighth cell, checked against the links below.
    const bool vacuum = !(g.fluid_conductivity_W_per_mK > 0.0), films = !vacuum && options.face_films;
    ResolveOptions block = options;
    if (block.cells_per_diameter <= 0.0)
      block.cells_per_diameter = films ? gas_block_cells_per_diameter : block_cells_per_diameter;
    if ((vacuum || films) && necks_link_in_block(g, options, block.cells_per_diameter)) {
      ResolveResult out = resolve_lattice_block(scene, g, dT, block, progress);
      finish_lattice_result(scene, materials, out);
      const std::string side = scene.packing.lattice == LatticeKind::sc ? "3" : "2";
      out.domain = "a periodic block of " + side + " x " + side + " x " + side + " cubic cells of the " +
                   to_string(scene.packing.lattice) +
                   " lattice under a mean gradient along the axis, its contacts as links";
      return out;
    }
    const double L = g.domain.hi[g.axis] - g.domain.lo[g.axis];
    double A = 1.0;
    for (int d = 0; d < 3; ++d)
      if (d != g.axis) A *= g.domain.hi[d] - g.domain.lo[d];
    const double k_per_heat_flow = L / (A * dT);
    ResolveResult out = resolve_geometry(g, dT, scene.boundary.cold_K, k_per_heat_flow, options, progress);
    if (necks_link_in_block(g, options, block_cells_per_diameter))
      check_necks_against_links(scene, g, dT, k_per_heat_flow, options, out);
    finish_lattice_result(scene, materials, out);
    out.domain = "the eighth of the " + to_string(scene.packing.lattice) +
                 " lattice's cubic cell between mirror planes (equivalent to the periodic cell under a mean "
                 "gradient along the axis)";
    return out;
  }
  if (scene.solve.mode != SolveMode::steady)
    throw Error("[solve] mode", "the resolved solve is steady: set mode = \"steady\" (or leave it out)");
  SceneRunner runner(scene, materials);
  const RunResult net = runner.run(scene);
  if (!net.ok()) throw SolverFailure("resolve", "the network solve of the same scene failed: " + net.failure());
  if (net.keff.dimension == 2)
    throw Error("resolve", "a bed one particle deep (2-D) has no resolved counterpart here: resolve a 3-D bed");
  std::vector<std::string> warnings;
  // The network's hot and cold sets, once: for the geometry's fixed spheres and for the rows' roles.
  const BoundaryAssignment boundary = assign_boundary(*net.packing, scene.boundary);
  Geometry g = bed_geometry(scene, materials, net, boundary, options, warnings);
  check_slip_regime(g, scene, options);
  // The network's temperatures per particle (NaN for one it pruned): the coarsest level's first guess, and the
  // rows' network temperatures below.
  const std::vector<double>& network_rise = net.final_rise_K();
  std::vector<double> rise_of_particle(net.packing->size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t v = 0; v < net.network.node_count() && v < network_rise.size(); ++v)
    rise_of_particle[static_cast<std::size_t>(net.network.particle[v])] = network_rise[v];
  g.first_guess_rise_K.assign(g.spheres.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t s = 0; s < g.spheres.size(); ++s)
    if (g.spheres[s].particle >= 0 && static_cast<std::size_t>(g.spheres[s].particle) < rise_of_particle.size())
      g.first_guess_rise_K[s] = rise_of_particle[static_cast<std::size_t>(g.spheres[s].particle)];
  const KeffResult& k = net.keff;
  const double k_per_heat_flow =
      scene.boundary.kind == BoundaryKind::slab
          ? k.length_m / (k.cross_section_m2 * dT)
          : std::log(k.outer_radius_m / k.inner_radius_m) / (2.0 * std::numbers::pi * k.height_m * dT);
  ResolveResult out = resolve_geometry(g, dT, scene.boundary.cold_K, k_per_heat_flow, options, progress);
  set_bounds(out, net.porosity.porosity);
  out.scene = scene.name;
  out.domain = scene.boundary.kind == BoundaryKind::slab ? "the box of the sphere surfaces"
                                                         : "the cylinder of the outermost sphere surfaces";
  out.network_k_eff_W_per_mK = k.k_eff_W_per_mK;
  out.network_model = net.conduction_model;
  out.warnings.insert(out.warnings.begin(), warnings.begin(), warnings.end());
  // The rows of `tpdnet run --temperatures`, with the network's temperature beside the resolved one.
  const Packing& packing = *net.packing;
  out.particles.resize(packing.size());
  for (std::size_t p = 0; p < packing.size(); ++p) {
    const int row = net.input_row(static_cast<int>(p));
    ResolveResult::ParticleRow& r = out.particles[static_cast<std::size_t>(row)];
    r.particle = row;
    r.position_m = packing.particles[p].position_m;
    r.radius_m = packing.particles[p].radius_m;
    r.role = boundary.role[p] == NodeRole::hot ? "hot" : boundary.role[p] == NodeRole::cold ? "cold" : "free";
    r.resolved_K = p < out.particle_T_K.size() ? out.particle_T_K[p] : std::numeric_limits<double>::quiet_NaN();
    r.network_K = scene.boundary.cold_K + rise_of_particle[p];
  }
  return out;
}

}  // namespace tpdnet::resolve
