// Time integration of the network, C dT/dt = -L_ff T_f - L_fb T_b on the free nodes, by the implicit
// CVODE BDF method (SUNDIALS) with a sparse linear solver, and shared types for time-dependent results.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "tpdnet/bed/network.hpp"
#include "tpdnet/solvers/sparse_spd_solver.hpp"

namespace tpdnet {

// How CVODE solves its Newton systems (I - gamma J) x = r, J = -C^-1 L_ff:
//  klu:           sparse direct LU of the assembled Jacobian system (SUNLinSol_KLU, AMD ordering); best
//                 in 2-D, hopeless in large 3-D beds (DESIGN.md 5);
//  gmres-cholmod: GMRES preconditioned by an exact Cholesky of C + gamma L_ff, refactorized when gamma
//                 changes (one GMRES iteration per Newton step);
//  gmres-amg:     the same preconditioner solved by the AMG-PCG back end (sparse_spd_solver's "amg");
//  automatic:     klu for beds one particle deep, gmres-cholmod otherwise.
enum class TransientLinearSolver { automatic, klu, gmres_cholmod, gmres_amg };
// auto | klu | gmres-cholmod | gmres-amg
TransientLinearSolver transient_linear_solver_from_string(std::string_view name);
std::string to_string(TransientLinearSolver solver);

// When and how long to integrate, and what to record (shared by the implicit and explicit modes).
struct TimeSpan {
  double t_end_s = 0.0;                // stop time; with until_steady, an upper limit (0: none)
  bool until_steady = false;           // stop when the hot and cold heat flows agree and stop changing
  double steady_tol = 1e-4;            // ... to this relative tolerance
  std::vector<double> output_times_s;  // temperature snapshots (sorted, within the run)
  double initial_rise_K = 0.0;         // uniform start, as T - T_cold
  std::vector<int> probe_nodes;        // network nodes whose temperature is recorded with every sample
  // Called with the time reached after every recorded step (a terminal's progress line, a Python
  // Ctrl-C check); it may throw to stop the run, and the exception leaves the integrator.
  std::function<void(double t_s)> progress;
};

struct TimeSample {
  double t_s = 0.0;
  double hot_W = 0.0;   // heat leaving the hot set
  double cold_W = 0.0;  // heat leaving the cold set (negative: it enters)
};

struct TransientResult {
  SolveStatus status = SolveStatus::ok;
  std::string message;
  std::string method;                             // "cvode-bdf/klu", "explicit-exponential", ...
  std::vector<TimeSample> history;                // every accepted step (explicit: every recorded step)
  std::vector<std::vector<double>> probe_rise_K;  // per history sample: rise_K of each probe node
  std::vector<double> snapshot_times_s;
  std::vector<std::vector<double>> snapshots;  // rise_K per network node at snapshot_times_s
  std::vector<double> final_rise_K;            // per network node
  double t_final_s = 0.0;
  bool reached_steady = false;
  double wall_s = 0.0;
  // CVODE diagnostics (zero for the explicit mode, except steps)
  long steps = 0, rhs_evals = 0, jac_evals = 0, linear_setups = 0, error_test_fails = 0, nonlinear_conv_fails = 0,
       linear_iterations = 0, preconditioner_solves = 0,
       preconditioner_factorizations = 0;  // factorizations (set-ups) of C + gamma L (gmres-*)
  bool ok() const { return status == SolveStatus::ok; }
};

// The step limit of a transient or explicit run, CVODE's and the explicit update's ([solve] max_steps).
inline constexpr long default_max_steps = 20000000;

struct CvodeOptions {
  double rtol = 1e-6;
  double atol_K = 1e-6;  // absolute tolerance on temperature
  long max_steps = default_max_steps;
  TransientLinearSolver linear_solver = TransientLinearSolver::automatic;
  bool two_dimensional = false;  // picks klu under automatic
  // gmres-*: keep the factorization of C + gamma_f L while gamma / gamma_f stays within this ratio
  // (1 refactorizes at every gamma change).
  double refactor_gamma_ratio = 2.0;
};

// Integrates from a uniform start. Numerical failures (CVODE errors, step budget) come back as status.
TransientResult integrate_cvode(const Network& network, const TimeSpan& span, const CvodeOptions& options);

// True when the history's last samples satisfy the until_steady test: |Q_hot + Q_cold| <= tol |Q_hot|
// and Q_cold changed by less than tol relative since 90% of the elapsed time.
bool heat_flows_steady(const std::vector<TimeSample>& history, double tol);

}  // namespace tpdnet
