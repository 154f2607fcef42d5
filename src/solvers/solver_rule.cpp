// The steady solver rule.
#include "solvers/solver_rule.hpp"

#include <algorithm>
#include <limits>

#include "tpdnet/error.hpp"

namespace tpdnet {

SolverChoice choose_steady_solver(std::string_view requested, int dimension, std::size_t free_nodes, std::size_t solves,
                                  const SolverRule& rule) {
  const std::string n = std::to_string(free_nodes);
  if (requested == "cholmod" || requested == "amg") return {std::string(requested), "requested by [solve] solver"};
  if (requested != "auto")
    throw Error("steady solver", "solver \"" + std::string(requested) + "\": unknown (known: auto, cholmod, amg)");
  if (dimension == 2) {
    if (free_nodes <= rule.cholmod_max_2d)
      return {"cholmod", "2-D bed of " + n + " free nodes: Cholesky fill stays small, the direct solve is exact"};
    return {"amg", "2-D bed of " + n + " free nodes: beyond " + std::to_string(rule.cholmod_max_2d) +
                       " AMG-PCG needs less memory"};
  }
  if (free_nodes <= rule.cholmod_max_3d)
    return {"cholmod", "3-D bed of " + n + " free nodes: up to " + std::to_string(rule.cholmod_max_3d) +
                           " a factorization costs less than an AMG setup and solve"};
  if (solves >= rule.sweep_points && free_nodes <= rule.cholmod_max_3d_sweep)
    return {"cholmod", "3-D bed of " + n + " free nodes swept over " + std::to_string(solves) +
                           " points: one analysis, and the factor preconditions the later points"};
  return {"amg", "3-D bed of " + n + " free nodes: Cholesky fill grows too fast beyond " +
                     std::to_string(solves >= rule.sweep_points ? rule.cholmod_max_3d_sweep : rule.cholmod_max_3d) +
                     ", AMG-PCG cost grows about linearly"};
}

}  // namespace tpdnet
