// CG preconditioned by hypre's structured multigrid (PFMG, or SMG on request) through the Struct
// interface, for the resolved solve's 7-point stencil. Compiled into the hypre module (libtpdnet_amg.so)
// beside BoomerAMG; the library reaches it through the module's table (solve_struct_grid).
#include "solvers/struct_grid_solver.hpp"

#include <HYPRE_struct_ls.h>
#include <HYPRE_struct_mv.h>
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "base/format.hpp"
#include "solvers/parallel.hpp"

namespace tpdnet {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// Every hypre object of one solve, destroyed in reverse order whatever happens.
struct StructObjects {
  HYPRE_StructGrid grid = nullptr;
  HYPRE_StructStencil stencil = nullptr;
  HYPRE_StructMatrix A = nullptr;
  HYPRE_StructVector b = nullptr, x = nullptr;
  HYPRE_StructSolver pcg = nullptr, precond = nullptr;
  bool smg = false;
  ~StructObjects() {
    if (precond) smg ? HYPRE_StructSMGDestroy(precond) : HYPRE_StructPFMGDestroy(precond);
    if (pcg) HYPRE_StructPCGDestroy(pcg);
    if (x) HYPRE_StructVectorDestroy(x);
    if (b) HYPRE_StructVectorDestroy(b);
    if (A) HYPRE_StructMatrixDestroy(A);
    if (stencil) HYPRE_StructStencilDestroy(stencil);
    if (grid) HYPRE_StructGridDestroy(grid);
  }
};

// ||b - A x||_2 / ||b||_2 of the assembled system, with one work vector (infinite when b is 0 or not finite).
double relative_true_residual(const StructObjects& h, MPI_Comm comm, HYPRE_Int* lo, HYPRE_Int* hi, std::size_t n) {
  HYPRE_StructVector r = nullptr;
  HYPRE_StructVectorCreate(comm, h.grid, &r);
  HYPRE_StructVectorInitialize(r);
  std::vector<double> values(n);
  HYPRE_StructVectorGetBoxValues(h.b, lo, hi, values.data());
  double b_norm = 0.0;
  for (double v : values) b_norm += v * v;
  HYPRE_StructVectorSetBoxValues(r, lo, hi, values.data());
  HYPRE_StructVectorAssemble(r);
  HYPRE_StructMatrixMatvec(-1.0, h.A, h.x, 1.0, r);  // r = b - A x
  HYPRE_StructVectorGetBoxValues(r, lo, hi, values.data());
  HYPRE_StructVectorDestroy(r);
  double r_norm = 0.0;
  for (double v : values) r_norm += v * v;
  if (!(b_norm > 0.0) || !std::isfinite(b_norm) || !std::isfinite(r_norm))
    return std::numeric_limits<double>::infinity();
  return std::sqrt(r_norm / b_norm);
}

// (Re)creates CG with the PFMG or SMG preconditioner on the assembled system.
void set_up_cg(StructObjects& h, const StructGridSystem& s, MPI_Comm comm, bool smg) {
  if (h.precond) h.smg ? HYPRE_StructSMGDestroy(h.precond) : HYPRE_StructPFMGDestroy(h.precond);
  if (h.pcg) HYPRE_StructPCGDestroy(h.pcg);
  h.precond = h.pcg = nullptr;
  h.smg = smg;
  HYPRE_StructPCGCreate(comm, &h.pcg);
  HYPRE_StructPCGSetTol(h.pcg, s.relative_tolerance);
  HYPRE_StructPCGSetTwoNorm(h.pcg, 1);
  HYPRE_StructPCGSetRelChange(h.pcg, 0);
  HYPRE_StructPCGSetMaxIter(h.pcg, s.max_iterations);
  HYPRE_StructPCGSetPrintLevel(h.pcg, 0);
  if (smg) {
    HYPRE_StructSMGCreate(comm, &h.precond);
    HYPRE_StructSMGSetMemoryUse(h.precond, 0);
    HYPRE_StructSMGSetMaxIter(h.precond, 1);
    HYPRE_StructSMGSetTol(h.precond, 0.0);
    HYPRE_StructSMGSetZeroGuess(h.precond);
    HYPRE_StructSMGSetNumPreRelax(h.precond, 1);
    HYPRE_StructSMGSetNumPostRelax(h.precond, 1);
    HYPRE_StructPCGSetPrecond(h.pcg, HYPRE_StructSMGSolve, HYPRE_StructSMGSetup, h.precond);
  } else {
    HYPRE_StructPFMGCreate(comm, &h.precond);
    HYPRE_StructPFMGSetMaxIter(h.precond, 1);
    HYPRE_StructPFMGSetTol(h.precond, 0.0);
    HYPRE_StructPFMGSetZeroGuess(h.precond);
    HYPRE_StructPFMGSetRAPType(h.precond, 0);    // Galerkin coarse operators: robust to the jumps
    HYPRE_StructPFMGSetRelaxType(h.precond, 2);  // symmetric red-black Gauss-Seidel: keeps CG's operator SPD
    HYPRE_StructPFMGSetNumPreRelax(h.precond, 1);
    HYPRE_StructPFMGSetNumPostRelax(h.precond, 1);
    HYPRE_StructPFMGSetSkipRelax(h.precond, 0);
    HYPRE_StructPCGSetPrecond(h.pcg, HYPRE_StructPFMGSolve, HYPRE_StructPFMGSetup, h.precond);
  }
  HYPRE_StructPCGSetup(h.pcg, h.A, h.b, h.x);
}

// CG to the system's tolerance, tightened while `accept` wants more. Converged only when CG's own residual
// meets the tolerance and the true one (hypre reports 0 where its first step breaks down) is within 100 times
// it: rounding lets the two drift apart near 1e-14, a breakdown leaves the true one at 1e-3.
void run_cg(StructObjects& h, const StructGridSystem& s, MPI_Comm comm, HYPRE_Int* lo, HYPRE_Int* hi,
            StructGridSolution& out) {
  const auto t1 = Clock::now();
  const std::size_t n = out.x.size();
  double tolerance = s.relative_tolerance;
  HYPRE_StructPCGSetTol(h.pcg, tolerance);
  for (;;) {
    const HYPRE_Int error = HYPRE_StructPCGSolve(h.pcg, h.A, h.b, h.x);
    HYPRE_ClearAllErrors();
    HYPRE_Int iterations = 0;
    HYPRE_StructPCGGetNumIterations(h.pcg, &iterations);
    double cg_residual = 0.0;
    HYPRE_StructPCGGetFinalRelativeResidualNorm(h.pcg, &cg_residual);
    out.iterations += static_cast<int>(iterations);
    HYPRE_StructVectorGetBoxValues(h.x, lo, hi, out.x.data());
    if ((error & ~HYPRE_ERROR_CONV) != 0) {  // not convergence alone: hypre's flag, described
      char description[256] = {};
      HYPRE_DescribeError(error, description);
      out.converged = false;
      out.message = std::string(h.smg ? "SMG" : "PFMG") + "-CG failed: hypre error " + std::to_string(error) + " (" +
                    description + ")";
      break;
    }
    const double true_residual = relative_true_residual(h, comm, lo, hi, n);
    out.relative_residual = std::isfinite(cg_residual) ? std::max(cg_residual, true_residual) : cg_residual;
    out.converged =
        std::isfinite(cg_residual) && cg_residual <= tolerance && true_residual <= std::max(100.0 * tolerance, 1e-12);
    if (!out.converged || !s.accept || s.accept(out.x) || tolerance <= s.min_tolerance) break;
    tolerance = std::max(s.min_tolerance, 1e-2 * tolerance);
    HYPRE_StructPCGSetTol(h.pcg, tolerance);
  }
  out.final_tolerance = tolerance;
  out.solve_s = seconds_since(t1);
}

}  // namespace

StructGridSolution solve_struct_grid(StructGridSystem& s) {
  const auto t0 = Clock::now();
  StructGridSolution out;
  const int nx = s.cells[0], ny = s.cells[1], nz = s.cells[2];
  const std::size_t plane = static_cast<std::size_t>(nx) * ny;
  const std::size_t n = plane * static_cast<std::size_t>(nz);
  if (n == 0 || s.diagonal.size() != n || s.west.size() != n || s.south.size() != n || s.down.size() != n ||
      s.rhs.size() != n || (!s.guess.empty() && s.guess.size() != n)) {
    out.message = "struct grid system: array sizes do not match the grid";
    return out;
  }
  // A NaN or Inf in the system makes hypre's CG stop at once with a residual of 0 (hypre 2.26 pcg.c):
  // caught here, before it can pass for a converged solve.
  for (const auto* array : {&s.diagonal, &s.west, &s.south, &s.down, &s.rhs})
    for (std::size_t c = 0; c < n; ++c)
      if (!std::isfinite((*array)[c])) {
        out.message = std::string("the grid system holds a non-finite ") +
                      (array == &s.rhs ? "right-hand side" : "conductance") + " at cell " + std::to_string(c % nx) +
                      ", " + std::to_string((c / nx) % ny) + ", " + std::to_string(c / plane) + " (please report this)";
        return out;
      }
  // The resolved solve is one process's: every rank of an MPI run would solve its own copy.
  const MPI_Comm comm = MPI_COMM_SELF;
  StructObjects h;
  h.smg = s.smg;
  HYPRE_Int lo[3] = {0, 0, 0}, hi[3] = {nx - 1, ny - 1, nz - 1};
  HYPRE_StructGridCreate(comm, 3, &h.grid);
  HYPRE_StructGridSetExtents(h.grid, lo, hi);
  HYPRE_Int period[3] = {s.periodic[0] ? nx : 0, s.periodic[1] ? ny : 0, s.periodic[2] ? nz : 0};
  if (s.periodic[0] || s.periodic[1] || s.periodic[2]) HYPRE_StructGridSetPeriodic(h.grid, period);
  HYPRE_StructGridAssemble(h.grid);

  // Symmetric storage: the centre and the three lower neighbours.
  HYPRE_StructStencilCreate(3, 4, &h.stencil);
  HYPRE_Int offsets[4][3] = {{0, 0, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  for (HYPRE_Int e = 0; e < 4; ++e) HYPRE_StructStencilSetElement(h.stencil, e, offsets[e]);

  HYPRE_StructMatrixCreate(comm, h.grid, h.stencil, &h.A);
  HYPRE_StructMatrixSetSymmetric(h.A, 1);
  HYPRE_StructMatrixInitialize(h.A);
  {
    // One z plane at a time: a full 4-entry copy would double the matrix's memory.
    std::vector<double> values(4 * plane);
    HYPRE_Int entries[4] = {0, 1, 2, 3};
    for (int k = 0; k < nz; ++k) {
      const std::size_t base = plane * static_cast<std::size_t>(k);
      for (std::size_t c = 0; c < plane; ++c) {
        values[4 * c + 0] = s.diagonal[base + c];
        values[4 * c + 1] = -s.west[base + c];
        values[4 * c + 2] = -s.south[base + c];
        values[4 * c + 3] = -s.down[base + c];
      }
      HYPRE_Int plo[3] = {0, 0, k}, phi[3] = {nx - 1, ny - 1, k};
      HYPRE_StructMatrixSetBoxValues(h.A, plo, phi, 4, entries, values.data());
    }
  }
  HYPRE_StructMatrixAssemble(h.A);
  // hypre holds its own copy now.
  s.west = {};
  s.south = {};
  s.down = {};
  s.diagonal = {};

  HYPRE_StructVectorCreate(comm, h.grid, &h.b);
  HYPRE_StructVectorCreate(comm, h.grid, &h.x);
  HYPRE_StructVectorInitialize(h.b);
  HYPRE_StructVectorInitialize(h.x);
  HYPRE_StructVectorSetBoxValues(h.b, lo, hi, s.rhs.data());
  if (s.guess.empty()) s.guess.assign(n, 0.0);
  HYPRE_StructVectorSetBoxValues(h.x, lo, hi, s.guess.data());
  HYPRE_StructVectorAssemble(h.b);
  HYPRE_StructVectorAssemble(h.x);
  s.rhs = {};
  s.guess = {};

  set_up_cg(h, s, comm, s.smg);
  out.setup_s = seconds_since(t0);
  out.x.assign(n, 0.0);
  run_cg(h, s, comm, lo, hi, out);
  std::string pfmg_stop;  // how PFMG-CG stopped short, when SMG-CG had to solve the system again
  if (!out.converged && !s.smg && out.message.empty()) {
    // PFMG's red-black smoothing can break CG down on strongly graded grids (measured: a touching fcc cell
    // in vacuum, CG stopped after 1 iteration at a true residual of 3e-3); SMG's line and plane smoothing is
    // slower and robust: the same system again, from a zero guess.
    pfmg_stop = "PFMG-CG stopped at a relative residual of " + detail::format_number(out.relative_residual, "%.3g") +
                " after " + std::to_string(out.iterations) + " iterations";
    const auto t2 = Clock::now();
    set_up_cg(h, s, comm, true);
    HYPRE_StructVectorSetConstantValues(h.x, 0.0);
    out.setup_s += seconds_since(t2);
    const double pfmg_s = out.solve_s;
    out.iterations = 0;
    run_cg(h, s, comm, lo, hi, out);
    out.solve_s += pfmg_s;
    out.note = pfmg_stop + "; solved again with SMG-CG (" + std::to_string(out.iterations) + " iterations)";
  }
  if (!out.converged && out.message.empty())
    out.message = std::string(h.smg ? "SMG" : "PFMG") + "-CG did not reach the relative residual " +
                  detail::format_number(out.final_tolerance, "%.3g") + " in " + std::to_string(out.iterations) +
                  " iterations (reached " + detail::format_number(out.relative_residual, "%.3g") + ")" +
                  (pfmg_stop.empty() ? "" : " after " + pfmg_stop);
  return out;
}

}  // namespace tpdnet
