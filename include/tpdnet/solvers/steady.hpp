// Steady state of the network: L_ff T_f = -L_fb T_b on the free nodes, by a sparse SPD solver. The
// pattern and symbolic analysis are built once per topology; a sweep refills only the edge weights.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "tpdnet/bed/network.hpp"
#include "tpdnet/solvers/sparse_spd_solver.hpp"

namespace tpdnet {

// How free nodes are numbered in L_ff: in network order, or by reverse Cuthill-McKee for locality
// (neighbours close in memory, which iterative solvers' matrix products feel; CHOLMOD reorders anyway).
enum class FreeOrdering { natural, rcm };
FreeOrdering free_ordering_from_string(std::string_view name);  // "natural" | "rcm"
std::string to_string(FreeOrdering ordering);

// The back end a run's steady solve takes, and why (the solver rule's answer).
struct SolverChoice {
  std::string solver;  // "cholmod" | "amg"
  std::string reason;
};

class FreeSystem;  // the free-node operator (private: src/solvers/free_system.hpp)

struct SteadySolution {
  SolveStatus status = SolveStatus::ok;
  std::string message;
  std::string solver;
  // Per network node: T - T_cold (Dirichlet nodes at Delta T or 0). Heat flows are computed from these,
  // free of cancellation against the absolute temperature.
  std::vector<double> rise_K;
  double relative_residual = 0.0;  // ||b - L_ff x||_2 / ||b||_2
  double factorize_s = 0.0;
  double solve_s = 0.0;
  bool refactorized = true;  // false when the previous factorization preconditioned CG
  int cg_iterations = 0;     // CG iterations in that case, or of the AMG-preconditioned CG
  bool ok() const { return status == SolveStatus::ok; }
};

// Re-use of a previous factorization for a matrix with new values (sweeps): CG preconditioned by it
// must reach `tolerance` (relative residual) within `max_iterations`, else the matrix is refactorized.
// For a back end that warm-starts (pcg-ic), `enabled` means that each solve refactorizes and starts
// from the earlier solutions instead (none of it when the last solution already meets the tolerance).
// Either way CG starts from the combination of the last `kept_solutions` solutions that is best in the
// new matrix's energy norm (a Galerkin projection; 1 keeps the plain previous solution's direction).
struct FactorReuse {
  bool enabled = false;
  double tolerance = 1e-14;
  int max_iterations = 30;
  int kept_solutions = 4;
};

class SteadyProblem {
 public:
  // Builds the free-node pattern of `network` and runs the solver's symbolic analysis. A network part
  // (one rank's, NetworkPart) is solved by amg only, in natural numbering, its residual summed over the ranks.
  SteadyProblem(const Network& network, std::string_view solver_name, FactorReuse reuse = {},
                const IterativeOptions& iterative = {}, FreeOrdering ordering = FreeOrdering::natural);
  ~SteadyProblem();
  SteadyProblem(SteadyProblem&&) noexcept;
  SteadyProblem& operator=(SteadyProblem&&) noexcept;
  // Solves with the edge conductances of `network`, which must have the topology given at construction.
  SteadySolution solve(const Network& network);

  const SymmetricCsc& matrix() const;
  std::size_t free_count() const;

 private:
  // Iterations to converge from x, or -1 when CG does not reach the tolerance.
  int preconditioned_cg(const std::vector<double>& rhs, std::vector<double>& x);
  // Whether the last solution meets the iterative tolerance for `rhs` and the current matrix.
  bool last_solution_solves(const std::vector<double>& rhs) const;

  std::unique_ptr<FreeSystem> system_;
  std::unique_ptr<SparseSpdSolver> solver_;
  LinearSolveSummary analysis_;
  FactorReuse reuse_;
  double iterative_tolerance_ = 1e-12;
  bool warm_start_ = false;  // an iterative back end starts each solve from the last solution
  bool has_factor_ = false;
  std::vector<std::vector<double>> recent_solutions_;  // oldest first, at most reuse_.kept_solutions
};

// One-shot convenience: build, analyse, factorize, solve.
SteadySolution solve_steady(const Network& network, std::string_view solver_name = "cholmod");

}  // namespace tpdnet
