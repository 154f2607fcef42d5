// CVODE BDF integration of the network. Unknowns theta_f = T_f - T_cold; f(theta) = C^-1 (b - L_ff theta).
#include "tpdnet/solvers/transient.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunlinsol/sunlinsol_spgmr.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "base/format.hpp"
#include "solvers/free_system.hpp"
#include "solvers/stable_step.hpp"
#include "solvers/time_series.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet {

TransientLinearSolver transient_linear_solver_from_string(std::string_view name) {
  if (name == "auto") return TransientLinearSolver::automatic;
  if (name == "klu") return TransientLinearSolver::klu;
  if (name == "gmres-cholmod") return TransientLinearSolver::gmres_cholmod;
  if (name == "gmres-amg") return TransientLinearSolver::gmres_amg;
  throw Error("linear_solver \"" + std::string(name) + "\"", "unknown (known: auto, klu, gmres-cholmod, gmres-amg)");
}

std::string to_string(TransientLinearSolver s) {
  switch (s) {
    case TransientLinearSolver::automatic:
      return "auto";
    case TransientLinearSolver::klu:
      return "klu";
    case TransientLinearSolver::gmres_cholmod:
      return "gmres-cholmod";
    case TransientLinearSolver::gmres_amg:
      return "gmres-amg";
  }
  return "?";
}

namespace {

// Everything the CVODE callbacks need; owns the C library objects.
struct CvodeProblem {
  const Network& network;
  FreeSystem system;
  std::vector<double> inv_capacity;
  // gmres preconditioner: C + gamma L_ff with the pattern of L_ff, by a back end of the solver factory
  SymmetricCsc shifted;
  std::unique_ptr<SparseSpdSolver> preconditioner;
  double factored_gamma = -1.0;
  long factorizations = 0;      // of C + gamma L
  double refactor_ratio = 1.0;  // refactorize when gamma leaves (gamma_f / ratio, gamma_f * ratio)
  std::vector<double> tmp_in, tmp_out;
  std::string callback_error;

  explicit CvodeProblem(const Network& net) : network(net), system(net) {
    inv_capacity.resize(system.size());
    for (std::size_t f = 0; f < system.size(); ++f) inv_capacity[f] = 1.0 / system.capacity_J_per_K()[f];
  }

  void rhs(const double* theta, double* dtheta) {
    system.heat_inflow_W(theta, dtheta);
    for (std::size_t i = 0; i < system.size(); ++i) dtheta[i] *= inv_capacity[i];
  }
};

int cv_rhs(realtype, N_Vector y, N_Vector ydot, void* user) {
  static_cast<CvodeProblem*>(user)->rhs(N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

// J = -C^-1 L_ff in full CSC (both triangles), the same every call (the problem is linear).
int cv_jacobian(realtype, N_Vector, N_Vector, SUNMatrix J, void* user, N_Vector, N_Vector, N_Vector) {
  auto* p = static_cast<CvodeProblem*>(user);
  const SymmetricCsc& L = p->system.matrix();
  const int n = L.n;
  // Column counts of the full matrix.
  std::vector<sunindextype> count(static_cast<std::size_t>(n) + 1, 0);
  for (int c = 0; c < n; ++c)
    for (int k = L.col_ptr[c]; k < L.col_ptr[c + 1]; ++k) {
      ++count[static_cast<std::size_t>(c) + 1];
      if (L.row_index[k] != c) ++count[static_cast<std::size_t>(L.row_index[k]) + 1];
    }
  for (int c = 0; c < n; ++c) count[static_cast<std::size_t>(c) + 1] += count[static_cast<std::size_t>(c)];
  sunindextype* ptr = SUNSparseMatrix_IndexPointers(J);
  sunindextype* idx = SUNSparseMatrix_IndexValues(J);
  realtype* val = SUNSparseMatrix_Data(J);
  std::vector<sunindextype> next(count.begin(), count.end() - 1);
  for (int c = 0; c < n; ++c)
    for (int k = L.col_ptr[c]; k < L.col_ptr[c + 1]; ++k) {
      const int r = L.row_index[k];
      // entry (r, c) and its mirror (c, r); row r of J is scaled by 1/C_r
      idx[next[static_cast<std::size_t>(c)]] = r;
      val[next[static_cast<std::size_t>(c)]++] = -L.values[k] * p->inv_capacity[static_cast<std::size_t>(r)];
      if (r != c) {
        idx[next[static_cast<std::size_t>(r)]] = c;
        val[next[static_cast<std::size_t>(r)]++] = -L.values[k] * p->inv_capacity[static_cast<std::size_t>(c)];
      }
    }
  for (int c = 0; c <= n; ++c) ptr[c] = count[static_cast<std::size_t>(c)];
  // Row indices within a column: the lower-triangle entries came first in ascending order, the mirrored
  // upper ones after; KLU does not need them sorted.
  return 0;
}

// Preconditioner P = I + gamma C^-1 L (the Newton matrix; exactly, with a direct back end): factor
// (or set up) C + gamma L_ff.
int cv_prec_setup(realtype, N_Vector, N_Vector, booleantype, booleantype* jcur, realtype gamma, void* user) {
  auto* p = static_cast<CvodeProblem*>(user);
  *jcur = SUNTRUE;
  // The Jacobian never changes; only gamma does. A factorization of C + gamma_f L with gamma_f within
  // the ratio still preconditions GMRES well (a few more iterations), and saves a refactorization.
  if (p->factored_gamma > 0.0 && gamma <= p->refactor_ratio * p->factored_gamma &&
      gamma * p->refactor_ratio >= p->factored_gamma)
    return 0;
  const SymmetricCsc& L = p->system.matrix();
  for (std::size_t k = 0; k < L.values.size(); ++k) p->shifted.values[k] = gamma * L.values[k];
  for (int c = 0; c < L.n; ++c)
    p->shifted.values[static_cast<std::size_t>(L.col_ptr[c])] +=
        p->system.capacity_J_per_K()[static_cast<std::size_t>(c)];
  const LinearSolveSummary s = p->preconditioner->factorize(p->shifted);
  if (!s.ok()) {
    p->callback_error = s.message;
    return -1;
  }
  p->factored_gamma = gamma;
  ++p->factorizations;
  return 0;
}

// Solve P z = r: (C + gamma L) z = C r.
int cv_prec_solve(realtype, N_Vector, N_Vector, N_Vector r, N_Vector z, realtype, realtype, int, void* user) {
  auto* p = static_cast<CvodeProblem*>(user);
  const double* rr = N_VGetArrayPointer(r);
  const std::size_t n = p->system.size();
  p->tmp_in.resize(n);
  for (std::size_t i = 0; i < n; ++i) p->tmp_in[i] = p->system.capacity_J_per_K()[i] * rr[i];
  const LinearSolveSummary s = p->preconditioner->solve(p->tmp_in, p->tmp_out);
  if (!s.ok()) {
    p->callback_error = s.message;
    return -1;
  }
  std::copy(p->tmp_out.begin(), p->tmp_out.end(), N_VGetArrayPointer(z));
  return 0;
}

// RAII holders for the SUNDIALS objects.
struct SundialsObjects {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  void* cvode = nullptr;
  ~SundialsObjects() {
    if (cvode) CVodeFree(&cvode);
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
};

}  // namespace

TransientResult integrate_cvode(const Network& network, const TimeSpan& span, const CvodeOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  TransientResult out;
  CvodeProblem problem(network);
  const std::size_t n = problem.system.size();
  const TransientLinearSolver linear = options.linear_solver != TransientLinearSolver::automatic ? options.linear_solver
                                       : options.two_dimensional ? TransientLinearSolver::klu
                                                                 : TransientLinearSolver::gmres_cholmod;
  const bool use_klu = linear == TransientLinearSolver::klu;
  out.method = "cvode-bdf/" + to_string(linear);
  auto fail = [&](const std::string& what, int flag) {
    out.status = SolveStatus::failed;
    out.message = what + " returned " + std::to_string(flag) +
                  (problem.callback_error.empty() ? "" : " (" + problem.callback_error + ")");
    return out;
  };
  const double t_stop = span.t_end_s > 0.0 ? span.t_end_s : 0.0;
  if (!(t_stop > 0.0) && !span.until_steady) throw Error("implicit integration", "needs t_end_s > 0 or until_steady");

  std::vector<double> theta(n, span.initial_rise_K);
  TimeSeriesRecorder recorder(network, problem.system, span, out);
  while (recorder.snapshot_due(0.0)) recorder.snapshot(0.0, theta);
  recorder.record(0.0, theta);
  if (n == 0) {
    recorder.finish(0.0, theta);
    out.reached_steady = true;
    return out;
  }

  SundialsObjects s;
  int flag = SUNContext_Create(nullptr, &s.ctx);
  if (flag) return fail("SUNContext_Create", flag);
  s.y = N_VNew_Serial(static_cast<sunindextype>(n), s.ctx);
  if (!s.y) return fail("N_VNew_Serial", -1);
  std::copy(theta.begin(), theta.end(), N_VGetArrayPointer(s.y));
  s.cvode = CVodeCreate(CV_BDF, s.ctx);
  if (!s.cvode) return fail("CVodeCreate", -1);
  if ((flag = CVodeInit(s.cvode, cv_rhs, 0.0, s.y))) return fail("CVodeInit", flag);
  if ((flag = CVodeSStolerances(s.cvode, options.rtol, options.atol_K))) return fail("CVodeSStolerances", flag);
  if ((flag = CVodeSetUserData(s.cvode, &problem))) return fail("CVodeSetUserData", flag);
  if ((flag = CVodeSetMaxNumSteps(s.cvode, options.max_steps))) return fail("CVodeSetMaxNumSteps", flag);
  if (t_stop > 0.0 && (flag = CVodeSetStopTime(s.cvode, t_stop))) return fail("CVodeSetStopTime", flag);
  // The first step from the fastest particle's own relaxation time C_i / sum_j H_ij, not from the output
  // time: until_steady has no output time, and CVODE's estimate from a huge one fails at t = 0.
  // (min_i C_i / sum_j H_ij is exactly the linear explicit update's stability bound.)
  const double tau_fast_s = explicit_stable_dt_s(problem.system, ExplicitForm::linear);
  if (std::isfinite(tau_fast_s) && (flag = CVodeSetInitStep(s.cvode, 1e-4 * tau_fast_s)))
    return fail("CVodeSetInitStep", flag);

  if (use_klu) {
    const auto nnz_full = static_cast<sunindextype>(2 * problem.system.matrix().row_index.size() - n);
    s.A = SUNSparseMatrix(static_cast<sunindextype>(n), static_cast<sunindextype>(n), nnz_full, CSC_MAT, s.ctx);
    if (!s.A) return fail("SUNSparseMatrix", -1);
    s.LS = SUNLinSol_KLU(s.y, s.A, s.ctx);
    if (!s.LS) return fail("SUNLinSol_KLU", -1);
    if ((flag = SUNLinSol_KLUSetOrdering(s.LS, 0))) return fail("SUNLinSol_KLUSetOrdering(AMD)", flag);
    if ((flag = CVodeSetLinearSolver(s.cvode, s.LS, s.A))) return fail("CVodeSetLinearSolver", flag);
    if ((flag = CVodeSetJacFn(s.cvode, cv_jacobian))) return fail("CVodeSetJacFn", flag);
  } else {
    problem.shifted = problem.system.matrix();
    problem.refactor_ratio = options.refactor_gamma_ratio;
    const std::string backend = linear == TransientLinearSolver::gmres_amg ? "amg" : "cholmod";
    problem.preconditioner = make_sparse_spd_solver(backend);
    const LinearSolveSummary a = problem.preconditioner->analyze(problem.shifted);
    if (!a.ok()) return fail(backend + " analyze: " + a.message, -1);
    s.LS = SUNLinSol_SPGMR(s.y, SUN_PREC_LEFT, 5, s.ctx);
    if (!s.LS) return fail("SUNLinSol_SPGMR", -1);
    if ((flag = CVodeSetLinearSolver(s.cvode, s.LS, nullptr))) return fail("CVodeSetLinearSolver", flag);
    if ((flag = CVodeSetPreconditioner(s.cvode, cv_prec_setup, cv_prec_solve)))
      return fail("CVodeSetPreconditioner", flag);
  }

  realtype t = 0.0;
  std::vector<double> current(n);
  while (true) {
    // One step at a time; the output time only gives the direction (and a horizon when there is no stop time).
    flag = CVode(s.cvode, t_stop > 0.0 ? t_stop : t + 1e6 * tau_fast_s, s.y, &t, CV_ONE_STEP);
    if (flag < 0) {
      out.t_final_s = t;
      return fail("CVode at t = " + detail::format_number(t, "%g") + " s", flag);
    }
    // Snapshots at the requested times inside the step just taken, by CVODE's interpolant.
    while (const auto t_out = recorder.snapshot_due(t)) {
      N_Vector dky = N_VClone(s.y);
      if (!dky) return fail("N_VClone", -1);
      const int f2 = CVodeGetDky(s.cvode, *t_out, 0, dky);
      if (f2 == 0) {
        const double* d = N_VGetArrayPointer(dky);
        recorder.snapshot(*t_out, std::vector<double>(d, d + n));
      }
      N_VDestroy(dky);
      if (f2 != 0) return fail("CVodeGetDky at t = " + detail::format_number(*t_out, "%g") + " s", f2);
    }
    const double* yd = N_VGetArrayPointer(s.y);
    current.assign(yd, yd + n);
    recorder.record(t, current);
    if (span.progress) span.progress(t);
    if (recorder.steady()) {
      out.reached_steady = true;
      break;
    }
    if (t_stop > 0.0 && t >= t_stop * (1.0 - 1e-14)) break;
  }
  recorder.finish(t, current);
  if ((flag = CVodeGetNumSteps(s.cvode, &out.steps))) return fail("CVodeGetNumSteps", flag);
  if ((flag = CVodeGetNumRhsEvals(s.cvode, &out.rhs_evals))) return fail("CVodeGetNumRhsEvals", flag);
  if ((flag = CVodeGetNumLinSolvSetups(s.cvode, &out.linear_setups))) return fail("CVodeGetNumLinSolvSetups", flag);
  if ((flag = CVodeGetNumErrTestFails(s.cvode, &out.error_test_fails))) return fail("CVodeGetNumErrTestFails", flag);
  if ((flag = CVodeGetNumNonlinSolvConvFails(s.cvode, &out.nonlinear_conv_fails)))
    return fail("CVodeGetNumNonlinSolvConvFails", flag);
  if (use_klu && (flag = CVodeGetNumJacEvals(s.cvode, &out.jac_evals))) return fail("CVodeGetNumJacEvals", flag);
  if ((flag = CVodeGetNumLinIters(s.cvode, &out.linear_iterations))) return fail("CVodeGetNumLinIters", flag);
  if ((flag = CVodeGetNumPrecSolves(s.cvode, &out.preconditioner_solves))) return fail("CVodeGetNumPrecSolves", flag);
  out.preconditioner_factorizations = problem.factorizations;
  if (span.until_steady && !out.reached_steady) {
    out.status = SolveStatus::failed;
    out.message =
        "did not reach steady state (to steady_tol) by t_end_s = " + detail::format_number(t_stop, "%g") + " s";
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace tpdnet
