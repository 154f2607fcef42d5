// Steady-state assembly and solve. The unknowns are theta = T - T_cold, so Dirichlet values are
// Delta T and 0, which keeps the heat flows H (theta_i - theta_j) free of cancellation against 300 K.
#include "tpdnet/solvers/steady.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "solvers/free_system.hpp"
#include "solvers/galerkin_guess.hpp"
#include "solvers/parallel.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
double norm2(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return std::sqrt(s);
}

// ||b - A x||^2 and ||b||^2 over the rows [first, end).
struct ResidualSquares {
  double residual = 0.0;
  double rhs = 0.0;
};
ResidualSquares residual_squares(const SymmetricCsc& a, const std::vector<double>& x, const std::vector<double>& b,
                                 std::size_t first, std::size_t end) {
  std::vector<double> Ax;
  a.multiply(x, Ax);
  ResidualSquares out;
  for (std::size_t i = first; i < end; ++i) {
    out.residual += (b[i] - Ax[i]) * (b[i] - Ax[i]);
    out.rhs += b[i] * b[i];
  }
  return out;
}

// A network part is one rank's rows of the distributed AMG solve, numbered naturally (its rows are a
// contiguous block of that numbering).
FreeOrdering checked_ordering(const Network& network, std::string_view solver_name, FreeOrdering ordering) {
  if (!network.is_part()) return ordering;
  if (solver_name != "amg")
    throw InternalError(
        "steady solve",
        "a network part (a distributed set-up) is solved by the amg back end only, not " + std::string(solver_name));
  if (network.part.parts != parallel::size() || network.part.part != parallel::rank())
    throw InternalError("steady solve", "the network is part " + std::to_string(network.part.part) + " of " +
                                            std::to_string(network.part.parts) + ", but this is rank " +
                                            std::to_string(parallel::rank()) + " of " +
                                            std::to_string(parallel::size()));
  return FreeOrdering::natural;
}
}  // namespace

SteadyProblem::SteadyProblem(const Network& network, std::string_view solver_name, FactorReuse reuse,
                             const IterativeOptions& iterative, FreeOrdering ordering)
    : system_(std::make_unique<FreeSystem>(network, checked_ordering(network, solver_name, ordering))),
      solver_(make_sparse_spd_solver(solver_name, iterative)),
      reuse_(reuse),
      iterative_tolerance_(iterative.tolerance) {
  // Re-using a factorization as a CG preconditioner is for direct solvers; AMG rebuilds its hierarchy;
  // pcg-ic refactorizes (its pivots cost less than one CG iteration) and starts CG from the last solution.
  warm_start_ = reuse_.enabled && solver_->warm_starts();
  if (solver_name != "cholmod") reuse_.enabled = false;
  if (system_->size() > 0) analysis_ = solver_->analyze(system_->matrix());
}

int SteadyProblem::preconditioned_cg(const std::vector<double>& b, std::vector<double>& x) {
  const SymmetricCsc& matrix_ = system_->matrix();
  const std::size_t n = b.size();
  std::vector<double> r(n), z, p(n), Ap;
  matrix_.multiply(x, Ap);
  for (std::size_t i = 0; i < n; ++i) r[i] = b[i] - Ap[i];
  const double b_norm = norm2(b);
  if (b_norm == 0.0) return -1;
  auto dot = [](const std::vector<double>& u, const std::vector<double>& v) {
    double s = 0.0;
    for (std::size_t i = 0; i < u.size(); ++i) s += u[i] * v[i];
    return s;
  };
  if (!solver_->solve(r, z).ok()) return -1;
  p = z;
  double rz = dot(r, z);
  for (int k = 0; k <= reuse_.max_iterations; ++k) {
    if (norm2(r) <= reuse_.tolerance * b_norm) return k;
    matrix_.multiply(p, Ap);
    const double pAp = dot(p, Ap);
    if (!(pAp > 0.0)) return -1;
    const double alpha = rz / pAp;
    for (std::size_t i = 0; i < n; ++i) x[i] += alpha * p[i], r[i] -= alpha * Ap[i];
    if (!solver_->solve(r, z).ok()) return -1;
    const double rz_next = dot(r, z);
    const double beta = rz_next / rz;
    rz = rz_next;
    for (std::size_t i = 0; i < n; ++i) p[i] = z[i] + beta * p[i];
  }
  return -1;
}

bool SteadyProblem::last_solution_solves(const std::vector<double>& rhs) const {
  const ResidualSquares s = residual_squares(system_->matrix(), recent_solutions_.back(), rhs, 0, rhs.size());
  return std::sqrt(s.residual) <= iterative_tolerance_ * std::sqrt(s.rhs);
}

SteadyProblem::~SteadyProblem() = default;
SteadyProblem::SteadyProblem(SteadyProblem&&) noexcept = default;
SteadyProblem& SteadyProblem::operator=(SteadyProblem&&) noexcept = default;
const SymmetricCsc& SteadyProblem::matrix() const { return system_->matrix(); }
std::size_t SteadyProblem::free_count() const { return system_->size(); }

SteadySolution SteadyProblem::solve(const Network& network) {
  SteadySolution out;
  out.solver = solver_->name();
  system_->fill(network);
  const std::vector<double>& rhs = system_->rhs();
  const SymmetricCsc& matrix_ = system_->matrix();

  std::vector<double> theta_free;
  if (system_->size() > 0) {
    if (!analysis_.ok()) {
      out.status = analysis_.status;
      out.message = analysis_.message;
      return out;
    }
    auto t0 = std::chrono::steady_clock::now();
    LinearSolveSummary s;
    bool done = false;
    if (reuse_.enabled && has_factor_) {
      // A sweep's neighbouring points have close matrices: the previous factorization preconditions CG
      // on the new one, warm-started from the earlier solutions; refactorize only if that stalls.
      theta_free = galerkin_guess(matrix_, rhs, recent_solutions_);
      const int iterations = preconditioned_cg(rhs, theta_free);
      if (iterations >= 0) {
        out.cg_iterations = iterations;
        out.refactorized = false;
        out.solve_s = seconds_since(t0);
        done = true;
      }
    }
    if (!done && warm_start_ && !recent_solutions_.empty() && last_solution_solves(rhs)) {
      // The solution did not move (a sweep of a uniform lattice, say): nothing to factorize or iterate.
      theta_free = recent_solutions_.back();
      out.cg_iterations = 0;
      out.refactorized = false;
      out.solve_s = seconds_since(t0);
      done = true;
    }
    if (!done) {
      t0 = std::chrono::steady_clock::now();
      s = solver_->factorize(matrix_);
      out.factorize_s = seconds_since(t0);
      has_factor_ = s.ok();
      if (s.ok()) {
        t0 = std::chrono::steady_clock::now();
        if (warm_start_ && !recent_solutions_.empty()) {
          theta_free = galerkin_guess(matrix_, rhs, recent_solutions_);
          s = solver_->solve_from(rhs, theta_free);
        } else {
          s = solver_->solve(rhs, theta_free);
        }
        out.solve_s = seconds_since(t0);
        out.cg_iterations = solver_->last_iterations();
      }
      if (!s.ok()) {
        out.status = s.status;
        out.message = s.message;
        return out;
      }
    }
    // A part's rows are complete only for its own nodes: each rank sums those, then the ranks add up.
    std::size_t first = 0, end = rhs.size();
    if (network.is_part()) {
      const std::vector<int>& nodes = system_->free_nodes();
      first =
          static_cast<std::size_t>(std::lower_bound(nodes.begin(), nodes.end(), network.owned_first) - nodes.begin());
      end = static_cast<std::size_t>(std::lower_bound(nodes.begin(), nodes.end(), network.owned_end) - nodes.begin());
    }
    const ResidualSquares squares = residual_squares(matrix_, theta_free, rhs, first, end);
    double sums[2] = {squares.residual, squares.rhs};
    if (network.is_part()) parallel::sum_over_ranks(sums, 2);
    const double r2 = sums[0], b = std::sqrt(sums[1]);
    out.relative_residual = b > 0.0 ? std::sqrt(r2) / b : std::sqrt(r2);
    bool finite = true;
    for (double t : theta_free) finite = finite && std::isfinite(t);
    if (!finite || !std::isfinite(out.relative_residual)) {
      out.status = SolveStatus::failed;
      out.message = "the solution is not finite";
      return out;
    }
    if (reuse_.enabled || warm_start_) {
      if (static_cast<int>(recent_solutions_.size()) >= std::max(reuse_.kept_solutions, 1))
        recent_solutions_.erase(recent_solutions_.begin());
      recent_solutions_.push_back(theta_free);
    }
  }

  out.rise_K = system_->expand(network, theta_free);
  return out;
}

SteadySolution solve_steady(const Network& network, std::string_view solver_name) {
  SteadyProblem problem(network, solver_name);
  return problem.solve(network);
}

}  // namespace tpdnet
