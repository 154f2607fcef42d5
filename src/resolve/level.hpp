// Private: what the resolved solve's two level solves (held sets or planes, resolve.cpp; a periodic cell,
// periodic.cpp) share: a level's discretization with the grid's index arithmetic, hypre's solve of its
// system with the level's statistics, and the finest level's field.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "resolve/discretize.hpp"
#include "resolve/neck_link.hpp"
#include "solvers/struct_grid_system.hpp"
#include "tpdnet/resolve/resolve.hpp"

namespace tpdnet::resolve {

struct LevelField {
  std::vector<double> rise_K;  // T - T_cold per cell; NaN where not solved
  std::vector<std::int32_t> sphere_at;
};

// The mean rise over the solved cells of each group of spheres, group_of_sphere[s] in [0, groups) or -1 for
// none; NaN for a group without a solved cell. Each sphere its own group: its mean on the coarser level, the next
// level's first guess in its cells (nested iteration: CG's tolerance stays relative to the right-hand side, so a
// close guess only saves iterations; the coarser cells' own values, injected, made the residual rough and cost
// more iterations than they saved). Grouped by particle: the particles' resolved temperatures.
std::vector<double> mean_rise_K(const LevelField& field, const std::vector<int>& group_of_sphere, std::size_t groups);

// A level's face conductances and its cells' numbering (x fastest).
struct LevelCells {
  Discretization disc;
  std::vector<NeckLink> links;  // the linked necks (sub-grid contacts) between two cells each
  std::array<int, 3> cells{0, 0, 0};
  std::array<std::size_t, 3> stride{1, 1, 1};
  std::size_t size() const { return stride[2] * static_cast<std::size_t>(cells[2]); }
  std::array<int, 3> coords(std::size_t c) const {
    return {static_cast<int>(c % stride[1]), static_cast<int>((c / stride[1]) % static_cast<std::size_t>(cells[1])),
            static_cast<int>(c / stride[2])};
  }
};

// A level's linked necks by cell, both ends, for the cells a conducting path reaches.
class LinkEnds {
 public:
  explicit LinkEnds(const std::vector<NeckLink>& links) {
    for (const NeckLink& l : links) {
      ends_.push_back({l.cell_i, l.cell_j, l.conductance_W_per_K});
      ends_.push_back({l.cell_j, l.cell_i, l.conductance_W_per_K});
    }
    std::sort(ends_.begin(), ends_.end(), [](const End& a, const End& b) { return a.cell < b.cell; });
  }
  // f(other cell, conductance) for each link at cell c.
  template <class F>
  void for_links(std::size_t c, F&& f) const {
    auto it = std::lower_bound(ends_.begin(), ends_.end(), c, [](const End& e, std::size_t x) { return e.cell < x; });
    for (; it != ends_.end() && it->cell == c; ++it) f(it->other, it->conductance);
  }
  bool empty() const { return ends_.empty(); }

 private:
  struct End {
    std::size_t cell, other;
    double conductance;
  };
  std::vector<End> ends_;
};

// Discretizes `g` on `grid` (options.samples segments per face, or 1 in a fluid and 4 in vacuum) and records
// the grid's size and sampled faces in `level`.
LevelCells discretize_level(const Geometry& g, const Grid& grid, const ResolveOptions& options, LevelResult& level);

// The level's links between two unknowns into `system`, and with them the spheres as the coarse correction's
// bodies (StructGridSystem::aggregate); a link to a fixed or pinned cell is the caller's (right-hand side).
void add_links(const LevelCells& cells, const std::vector<std::uint8_t>& unknown, StructGridSystem& system);

// hypre's CG with structured multigrid on `system`; the iterations, residual, times and solver note go to
// `level`. Throws SolverFailure when CG does not converge.
StructGridSolution solve_level_system(StructGridSystem& system, LevelResult& level);

}  // namespace tpdnet::resolve
