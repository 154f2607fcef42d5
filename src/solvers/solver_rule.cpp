// The steady solver rule.
#include "solvers/solver_rule.hpp"

#include <algorithm>
#include <limits>

#include "tpdnet/base/error.hpp"

namespace tpdnet {

std::string unknown_steady_solver(std::string_view requested) {
  const auto& names = sparse_spd_solver_names();
  if (requested == "auto" || std::find(names.begin(), names.end(), requested) != names.end()) return {};
  std::string known = "auto";
  for (const auto& name : names) known += ", " + name;
  return "unknown solver \"" + std::string(requested) + "\" (known: " + known + ")";
}

SolverChoice choose_steady_solver(std::string_view requested, int dimension, std::size_t free_nodes, std::size_t solves,
                                  const SolverRule& rule) {
  const std::string n = std::to_string(free_nodes);
  if (const std::string why = unknown_steady_solver(requested); !why.empty()) throw Error("steady solver", why);
  if (requested != "auto") return {std::string(requested), "requested by [solve] solver"};
  if (dimension == 2) {
    const std::size_t pcg_max_2d = solves > 1 ? rule.pcg_max_2d_sweep : rule.pcg_max_2d;
    if (free_nodes > rule.cholmod_max_2d_small && free_nodes <= pcg_max_2d)
      return {"pcg-ic", "2-D bed of " + n + " free nodes: up to " + std::to_string(pcg_max_2d) +
                            (solves > 1 ? " swept, DIC-PCG from the earlier solutions" : ", DIC-PCG") +
                            " is faster than loading and running CHOLMOD"};
    if (free_nodes <= rule.cholmod_max_2d)
      return {"cholmod", "2-D bed of " + n + " free nodes: Cholesky fill stays small, the direct solve is exact"};
    return {"amg", "2-D bed of " + n + " free nodes: beyond " + std::to_string(rule.cholmod_max_2d) +
                       " AMG-PCG needs less memory"};
  }
  if (free_nodes <= rule.cholmod_max_3d)
    return {"cholmod", "3-D bed of " + n + " free nodes: up to " + std::to_string(rule.cholmod_max_3d) +
                           " the exact factorization takes a few milliseconds"};
  if (free_nodes <= rule.pcg_max_3d)
    return {
        "pcg-ic",
        "3-D bed of " + n + " free nodes: up to " + std::to_string(rule.pcg_max_3d) +
            " incomplete-Cholesky-preconditioned CG is faster than a factorization or an AMG setup (and needs no MPI)" +
            (solves > 1 ? "; over " + std::to_string(solves) + " solves each CG starts from the earlier solutions"
                        : "")};
  return {"amg", "3-D bed of " + n + " free nodes: beyond " + std::to_string(rule.pcg_max_3d) +
                     " AMG-PCG's iterations stay flat while DIC-PCG's grow"};
}

}  // namespace tpdnet
