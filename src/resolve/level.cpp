// What both level solves share (see level.hpp).
#include "resolve/level.hpp"

#include <cmath>
#include <limits>

#include "solvers/solver_module.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet::resolve {

LevelCells discretize_level(const Geometry& g, const Grid& grid, const ResolveOptions& options, LevelResult& level) {
  level.cells = grid.cells;
  level.cell_count = static_cast<long long>(grid.size());
  const int samples = options.samples > 0 ? options.samples : g.fluid_conductivity_W_per_mK > 0.0 ? 1 : 4;
  LevelCells out;
  FilmCoreOptions cores;
  cores.enabled =
      options.face_films && options.film_core_links && g.fixed_by != FixedBy::planes;  // mirror planes: no links
  ContactLinks links = contact_links(g, grid, cores);
  out.disc = discretize(g, grid, samples, options.face_films, links.discs);
  out.links = std::move(links.links);
  level.linked_necks = links.neck_links;
  level.film_core_links = links.film_core_links;
  level.sampled_faces = out.disc.sampled_faces;
  out.cells = grid.cells;
  out.stride = {1, static_cast<std::size_t>(grid.cells[0]),
                static_cast<std::size_t>(grid.cells[0]) * static_cast<std::size_t>(grid.cells[1])};
  return out;
}

void add_links(const LevelCells& cells, const std::vector<std::uint8_t>& unknown, StructGridSystem& system) {
  for (const NeckLink& l : cells.links)
    if (unknown[l.cell_i] && unknown[l.cell_j]) system.links.push_back({l.cell_i, l.cell_j, l.conductance_W_per_K});
  if (system.links.empty()) return;
  system.aggregate.assign(unknown.size(), -1);
  for (std::size_t c = 0; c < unknown.size(); ++c)
    if (unknown[c]) system.aggregate[c] = cells.disc.sphere_at[c];
}

std::vector<double> mean_rise_K(const LevelField& field, const std::vector<int>& group_of_sphere, std::size_t groups) {
  std::vector<double> sum(groups, 0.0);
  std::vector<std::size_t> count(groups, 0);
  for (std::size_t c = 0; c < field.rise_K.size(); ++c) {
    const std::int32_t s = field.sphere_at[c];
    if (s < 0 || static_cast<std::size_t>(s) >= group_of_sphere.size() || !std::isfinite(field.rise_K[c])) continue;
    const int group = group_of_sphere[static_cast<std::size_t>(s)];
    if (group < 0 || static_cast<std::size_t>(group) >= groups) continue;
    sum[static_cast<std::size_t>(group)] += field.rise_K[c];
    ++count[static_cast<std::size_t>(group)];
  }
  for (std::size_t g = 0; g < groups; ++g)
    sum[g] = count[g] > 0 ? sum[g] / static_cast<double>(count[g]) : std::numeric_limits<double>::quiet_NaN();
  return sum;
}

StructGridSolution solve_level_system(StructGridSystem& system, LevelResult& level) {
  const SolverModule& module = solver_module(ModuleName::amg);
  if (!module.solve_struct_grid) throw InternalError("resolve", "the hypre module has no structured-grid solve");
  StructGridSolution sol = module.solve_struct_grid(system);
  level.iterations = sol.iterations;
  level.relative_residual = sol.relative_residual;
  level.setup_s = sol.setup_s;
  level.solve_s = sol.solve_s;
  level.solver_note = sol.note;
  level.final_tolerance = sol.final_tolerance;
  if (!sol.converged) throw SolverFailure("resolve", sol.message);
  return sol;
}

}  // namespace tpdnet::resolve
