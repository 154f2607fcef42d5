// Private: the rule that picks the steady solver back end from the bed: CHOLMOD where factorization is cheap or
// re-used across many right-hand sides, incomplete-Cholesky PCG for mid-sized 3-D beds, AMG-PCG for large
// 3-D beds where Cholesky fill explodes.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "tpdnet/solvers/steady.hpp"

namespace tpdnet {

// Thresholds of the rule (free nodes), set from the measurements in bench/bench_scaling.
struct SolverRule {
  // A single 3-D solve (fresh processes on sc lattices and the shipped DEM bed, issue 17's note): CHOLMOD
  // up to here, exact and a few ms; IC(0)-PCG beat CHOLMOD from 4 913 nodes (solver stages 2.8 vs 46 ms)
  // and AMG up to 1e6 on lattices (1e4: 7.3 vs 25 ms; 1e5: 0.15 vs 0.21 s; 1e6: 3.7 vs 3.8 s). Beyond
  // 2e5 AMG is kept: its iterations stay flat (19 vs 223 at 1e6) where irregular beds are unmeasured.
  std::size_t cholmod_max_3d = 1000;
  std::size_t pcg_max_3d = 200000;
  std::size_t cholmod_max_3d_sweep = 150000;  // a sweep of many points keeps one symbolic analysis and factor
  std::size_t sweep_points = 8;               // "many points"
  std::size_t cholmod_max_2d = 2000000;       // 2-D fill stays near N log N
};

// Why `requested` is not a steady solver name ("auto" or one of sparse_spd_solver_names()), or empty when
// it is one.
std::string unknown_steady_solver(std::string_view requested);

// `requested` is "auto" or a name of sparse_spd_solver_names(); `dimension` 2 or 3; `solves` the number of
// sweep points.
SolverChoice choose_steady_solver(std::string_view requested, int dimension, std::size_t free_nodes, std::size_t solves,
                                  const SolverRule& rule = {});

}  // namespace tpdnet
