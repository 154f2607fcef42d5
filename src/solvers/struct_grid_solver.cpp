// CG preconditioned by hypre's structured multigrid (PFMG, or SMG on request) through the Struct
// interface, for the resolved solve's 7-point stencil. Compiled into the hypre module (libtpdnet_amg.so)
// beside BoomerAMG; the library reaches it through the module's table (solve_struct_grid).
#include "solvers/struct_grid_solver.hpp"

#include <HYPRE_struct_ls.h>
#include <HYPRE_struct_mv.h>
#include <mpi.h>

#include <Eigen/SparseCholesky>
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

// One cycle of SMG or PFMG from a zero guess, as CG's preconditioner (not yet set up).
HYPRE_StructSolver make_cycle(MPI_Comm comm, bool smg) {
  HYPRE_StructSolver cycle = nullptr;
  if (smg) {
    HYPRE_StructSMGCreate(comm, &cycle);
    HYPRE_StructSMGSetMemoryUse(cycle, 0);
    HYPRE_StructSMGSetMaxIter(cycle, 1);
    HYPRE_StructSMGSetTol(cycle, 0.0);
    HYPRE_StructSMGSetZeroGuess(cycle);
    HYPRE_StructSMGSetNumPreRelax(cycle, 1);
    HYPRE_StructSMGSetNumPostRelax(cycle, 1);
  } else {
    HYPRE_StructPFMGCreate(comm, &cycle);
    HYPRE_StructPFMGSetMaxIter(cycle, 1);
    HYPRE_StructPFMGSetTol(cycle, 0.0);
    HYPRE_StructPFMGSetZeroGuess(cycle);
    HYPRE_StructPFMGSetRAPType(cycle, 0);    // Galerkin coarse operators: robust to the jumps
    HYPRE_StructPFMGSetRelaxType(cycle, 2);  // symmetric red-black Gauss-Seidel: keeps CG's operator SPD
    HYPRE_StructPFMGSetNumPreRelax(cycle, 1);
    HYPRE_StructPFMGSetNumPostRelax(cycle, 1);
    HYPRE_StructPFMGSetSkipRelax(cycle, 0);
  }
  return cycle;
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
  h.precond = make_cycle(comm, smg);
  if (smg)
    HYPRE_StructPCGSetPrecond(h.pcg, HYPRE_StructSMGSolve, HYPRE_StructSMGSetup, h.precond);
  else
    HYPRE_StructPCGSetPrecond(h.pcg, HYPRE_StructPFMGSolve, HYPRE_StructPFMGSetup, h.precond);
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

// The Galerkin coarse correction on the bodies: Z's columns are the indicator vectors of the aggregates (a
// sphere's cells), A_c = Z^T A Z their network (the links and the faces between bodies), and the correction
// Z A_c^-1 Z^T r is added to the multigrid cycle (an additive two-level preconditioner, symmetric and positive).
// One multigrid cycle on the stencil alone leaves the spheres' network, which only the links join in vacuum,
// to CG: 927-1543 iterations a level on the shipped bed in vacuum.
class BodyCorrection {
 public:
  // Built from the system's arrays before hypre's copy frees them; empty when there are no aggregates.
  BodyCorrection(const StructGridSystem& s, bool wanted) {
    if (!wanted || s.aggregate.empty()) return;
    const std::size_t n = s.diagonal.size();
    std::int32_t m = 0;
    for (const std::int32_t a : s.aggregate) m = std::max(m, a + 1);
    if (m == 0) return;
    // Compact the aggregates that hold a cell.
    std::vector<std::int32_t> index(static_cast<std::size_t>(m), -1);
    for (const std::int32_t a : s.aggregate)
      if (a >= 0 && index[static_cast<std::size_t>(a)] < 0) index[static_cast<std::size_t>(a)] = count_++;
    of_cell_.assign(n, -1);
    for (std::size_t c = 0; c < n; ++c)
      if (s.aggregate[c] >= 0) of_cell_[c] = index[static_cast<std::size_t>(s.aggregate[c])];
    std::vector<Eigen::Triplet<double>> entries;
    for (std::size_t c = 0; c < n; ++c)
      if (of_cell_[c] >= 0) entries.emplace_back(of_cell_[c], of_cell_[c], s.diagonal[c]);
    auto couple = [&](std::size_t c, std::size_t d, double G) {  // the symmetric pair -G at (c, d) and (d, c)
      const std::int32_t p = of_cell_[c], q = of_cell_[d];
      if (p < 0 || q < 0 || !(G != 0.0)) return;
      entries.emplace_back(p, q, -G);
      entries.emplace_back(q, p, -G);
    };
    const int nx = s.cells[0], ny = s.cells[1], nz = s.cells[2];
    const std::size_t plane = static_cast<std::size_t>(nx) * ny;
    for (std::size_t c = 0; c < n; ++c) {
      const int i = static_cast<int>(c % nx), j = static_cast<int>((c / nx) % ny), k = static_cast<int>(c / plane);
      if (i > 0 || s.periodic[0]) couple(c, i > 0 ? c - 1 : c + static_cast<std::size_t>(nx - 1), s.west[c]);
      if (j > 0 || s.periodic[1]) couple(c, j > 0 ? c - nx : c + (ny - 1) * static_cast<std::size_t>(nx), s.south[c]);
      if (k > 0 || s.periodic[2]) couple(c, k > 0 ? c - plane : c + (nz - 1) * plane, s.down[c]);
    }
    for (const GridLink& l : s.links) couple(l.a, l.b, l.conductance_W_per_K);
    Eigen::SparseMatrix<double> coarse(count_, count_);
    coarse.setFromTriplets(entries.begin(), entries.end());
    solver_.compute(coarse);
    if (solver_.info() != Eigen::Success) count_ = 0;  // no correction rather than a wrong one
  }
  bool active() const { return count_ > 0; }
  // z += Z A_c^-1 Z^T r.
  void add_to(const std::vector<double>& r, std::vector<double>& z) const {
    Eigen::VectorXd rc = Eigen::VectorXd::Zero(count_);
    for (std::size_t c = 0; c < r.size(); ++c)
      if (of_cell_[c] >= 0) rc[of_cell_[c]] += r[c];
    const Eigen::VectorXd zc = solver_.solve(rc);
    for (std::size_t c = 0; c < z.size(); ++c)
      if (of_cell_[c] >= 0) z[c] += zc[of_cell_[c]];
  }

 private:
  std::int32_t count_ = 0;
  std::vector<std::int32_t> of_cell_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver_;
};

// The system with links (off-stencil couplings, which hypre's Struct matrix cannot hold): CG of our own on
// the stencil's matrix (which carries the links' conductances on its diagonal) minus the links' couplings,
// preconditioned by one PFMG (or SMG) cycle on the stencil's matrix alone. The links are few (a contact's
// each), so the preconditioned operator differs from the identity in a low-rank part: a few more iterations.
// The contract is run_cg's: the relative residual ||b - A x|| / ||b|| to the tolerance, tightened while
// `accept` wants more; converged only when the recomputed true residual agrees.
class LinkedOperator {
 public:
  LinkedOperator(StructObjects& h, const StructGridSystem& s, const BodyCorrection& bodies, MPI_Comm comm,
                 HYPRE_Int* lo, HYPRE_Int* hi, bool smg)
      : h_(h), links_(s.links), bodies_(bodies), lo_(lo), hi_(hi), smg_(smg) {
    HYPRE_StructVectorCreate(comm, h.grid, &in_);
    HYPRE_StructVectorCreate(comm, h.grid, &out_);
    HYPRE_StructVectorInitialize(in_);
    HYPRE_StructVectorInitialize(out_);
    HYPRE_StructVectorAssemble(in_);
    HYPRE_StructVectorAssemble(out_);
    precond_ = make_cycle(comm, smg);
    if (smg)
      HYPRE_StructSMGSetup(precond_, h.A, h.b, h.x);
    else
      HYPRE_StructPFMGSetup(precond_, h.A, h.b, h.x);
    HYPRE_ClearAllErrors();
  }
  ~LinkedOperator() {
    if (precond_) smg_ ? HYPRE_StructSMGDestroy(precond_) : HYPRE_StructPFMGDestroy(precond_);
    HYPRE_StructVectorDestroy(out_);
    HYPRE_StructVectorDestroy(in_);
  }
  LinkedOperator(const LinkedOperator&) = delete;
  LinkedOperator& operator=(const LinkedOperator&) = delete;

  // y = A x, the links included.
  void apply(const std::vector<double>& x, std::vector<double>& y) {
    load(x);
    HYPRE_StructMatrixMatvec(1.0, h_.A, in_, 0.0, out_);
    HYPRE_StructVectorGetBoxValues(out_, lo_, hi_, y.data());
    for (const GridLink& l : links_) {
      y[l.a] -= l.conductance_W_per_K * x[l.b];
      y[l.b] -= l.conductance_W_per_K * x[l.a];
    }
  }
  // z = one multigrid cycle on the stencil's matrix applied to r.
  void precondition(const std::vector<double>& r, std::vector<double>& z) {
    load(r);
    HYPRE_StructVectorSetConstantValues(out_, 0.0);
    if (smg_)
      HYPRE_StructSMGSolve(precond_, h_.A, in_, out_);
    else
      HYPRE_StructPFMGSolve(precond_, h_.A, in_, out_);
    HYPRE_ClearAllErrors();
    HYPRE_StructVectorGetBoxValues(out_, lo_, hi_, z.data());
    if (bodies_.active()) bodies_.add_to(r, z);
  }

 private:
  void load(const std::vector<double>& v) {
    HYPRE_StructVectorSetBoxValues(in_, lo_, hi_, const_cast<double*>(v.data()));
    HYPRE_StructVectorAssemble(in_);
  }
  StructObjects& h_;
  const std::vector<GridLink>& links_;
  const BodyCorrection& bodies_;
  HYPRE_Int* lo_;
  HYPRE_Int* hi_;
  bool smg_;
  HYPRE_StructSolver precond_ = nullptr;
  HYPRE_StructVector in_ = nullptr, out_ = nullptr;
};

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

void run_linked_cg(StructObjects& h, const StructGridSystem& s, const BodyCorrection& bodies,
                   const std::vector<double>& rhs, MPI_Comm comm, HYPRE_Int* lo, HYPRE_Int* hi, bool smg,
                   StructGridSolution& out) {
  const auto t1 = Clock::now();
  const std::size_t n = out.x.size();
  LinkedOperator op(h, s, bodies, comm, lo, hi, smg);
  std::vector<double>& x = out.x;
  std::vector<double> r(n), z(n), p(n), q(n);
  const double b_norm = std::sqrt(dot(rhs, rhs));
  double tolerance = s.relative_tolerance;
  out.converged = false;
  out.relative_residual = std::numeric_limits<double>::infinity();
  if (!(b_norm > 0.0)) {  // b = 0: x = 0 solves it
    std::fill(x.begin(), x.end(), 0.0);
    out.converged = true;
    out.relative_residual = 0.0;
    out.final_tolerance = tolerance;
    out.solve_s = seconds_since(t1);
    return;
  }
  // into = b - A x, and its norm over ||b||.
  auto residual_of_x = [&](std::vector<double>& into) {
    op.apply(x, q);
    for (std::size_t i = 0; i < n; ++i) into[i] = rhs[i] - q[i];
    return std::sqrt(dot(into, into)) / b_norm;
  };
  for (;;) {
    double residual = residual_of_x(r);
    bool broke_down = false;
    if (residual > tolerance) {
      op.precondition(r, z);
      p = z;
      double rz = dot(r, z);
      while (out.iterations < s.max_iterations) {
        if (!(rz > 0.0) || !std::isfinite(rz)) {
          broke_down = true;
          break;
        }
        op.apply(p, q);
        const double pq = dot(p, q);
        if (!(pq > 0.0) || !std::isfinite(pq)) {
          broke_down = true;
          break;
        }
        const double alpha = rz / pq;
        for (std::size_t i = 0; i < n; ++i) {
          x[i] += alpha * p[i];
          r[i] -= alpha * q[i];
        }
        ++out.iterations;
        residual = std::sqrt(dot(r, r)) / b_norm;
        if (residual <= tolerance) break;
        op.precondition(r, z);
        const double rz_next = dot(r, z);
        const double beta = rz_next / rz;
        rz = rz_next;
        for (std::size_t i = 0; i < n; ++i) p[i] = z[i] + beta * p[i];
      }
    }
    const double truth = residual_of_x(q);
    out.relative_residual = std::max(residual, truth);
    out.converged =
        !broke_down && std::isfinite(residual) && residual <= tolerance && truth <= std::max(100.0 * tolerance, 1e-12);
    if (!out.converged || !s.accept || s.accept(x) || tolerance <= s.min_tolerance) break;
    tolerance = std::max(s.min_tolerance, 1e-2 * tolerance);
  }
  out.final_tolerance = tolerance;
  out.solve_s += seconds_since(t1);
}

// solve_struct_grid's path for a system with links: our CG with PFMG, and SMG where PFMG's breaks down; asked
// for SMG, PFMG where SMG's breaks down (measured: SMG-CG on a touching fcc block in vacuum with its links stopped
// at 0 iterations, a relative residual of 0.0975, where PFMG-CG converges).
StructGridSolution solve_linked(StructObjects& h, StructGridSystem& s, const BodyCorrection& bodies, MPI_Comm comm,
                                HYPRE_Int* lo, HYPRE_Int* hi, Clock::time_point t0) {
  StructGridSolution out;
  const std::vector<double> rhs = std::move(s.rhs);
  s.rhs = {};
  out.setup_s = seconds_since(t0);
  out.x = std::move(s.guess);
  s.guess = {};
  const std::vector<double> start = out.x;
  run_linked_cg(h, s, bodies, rhs, comm, lo, hi, s.smg, out);
  const char* first = s.smg ? "SMG" : "PFMG";
  const char* other = s.smg ? "PFMG" : "SMG";
  std::string first_stop;
  if (!out.converged) {
    first_stop = std::string(first) + "-CG stopped at a relative residual of " +
                 detail::format_number(out.relative_residual, "%.3g") + " after " + std::to_string(out.iterations) +
                 " iterations";
    out.iterations = 0;
    out.x = start;
    run_linked_cg(h, s, bodies, rhs, comm, lo, hi, !s.smg, out);
    out.note = first_stop + "; solved again with " + other + "-CG (" + std::to_string(out.iterations) + " iterations)";
  }
  if (!out.converged)
    out.message = std::string(other) + "-CG (with " + std::to_string(s.links.size()) +
                  " neck links) did not reach the relative residual " +
                  detail::format_number(out.final_tolerance, "%.3g") + " in " + std::to_string(out.iterations) +
                  " iterations (reached " + detail::format_number(out.relative_residual, "%.3g") + ") after " +
                  first_stop;
  return out;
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
  for (const GridLink& l : s.links)
    if (l.a >= n || l.b >= n || !std::isfinite(l.conductance_W_per_K) || !(l.conductance_W_per_K > 0.0) ||
        (!s.aggregate.empty() && s.aggregate.size() != n)) {
      out.message =
          "struct grid system: a link joins cells outside the grid, has a conductance that is not positive and "
          "finite, or the bodies do not match the grid (please report this)";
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
  const BodyCorrection bodies(s, !s.links.empty());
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
  if (!s.links.empty()) return solve_linked(h, s, bodies, comm, lo, hi, t0);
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
