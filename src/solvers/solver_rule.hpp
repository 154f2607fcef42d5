// Private: the rule that picks the steady solver back end from the bed: CHOLMOD where factorization is cheap or
// re-used across many right-hand sides, AMG-PCG for large 3-D beds where Cholesky fill explodes.
#pragma once

#include <cstddef>
#include <string_view>

#include "tpdnet/solvers/steady.hpp"

namespace tpdnet {

// Thresholds of the rule (free nodes), set from the measurements in bench/bench_scaling.
struct SolverRule {
  std::size_t cholmod_max_3d = 5000;          // a single 3-D solve: CHOLMOD up to here (AMG won at 1e4)
  std::size_t cholmod_max_3d_sweep = 150000;  // a sweep of many points keeps one symbolic analysis and factor
  std::size_t sweep_points = 8;               // "many points"
  std::size_t cholmod_max_2d = 2000000;       // 2-D fill stays near N log N
};

// `requested` is "auto", "cholmod" or "amg"; `dimension` 2 or 3; `solves` the number of sweep points.
SolverChoice choose_steady_solver(std::string_view requested, int dimension, std::size_t free_nodes, std::size_t solves,
                                  const SolverRule& rule = {});

}  // namespace tpdnet
