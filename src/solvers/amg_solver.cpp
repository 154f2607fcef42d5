// BoomerAMG-PCG through hypre's IJ interface (ParCSR). The pattern is mapped once in analyze(); each
// factorize() copies values and rebuilds the AMG hierarchy; solve() runs PCG to the relative tolerance.
#include "solvers/amg_solver.hpp"

#include <HYPRE.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>

#include "base/format.hpp"
#include "solvers/parallel.hpp"

namespace tpdnet {

struct AmgSolver::Hypre {
  HYPRE_IJMatrix A = nullptr;
  HYPRE_ParCSRMatrix A_par = nullptr;
  HYPRE_Solver pcg = nullptr;
  HYPRE_Solver amg = nullptr;
};

AmgSolver::AmgSolver(const IterativeOptions& options) : options_(options), h_(std::make_unique<Hypre>()) {
  parallel::ensure_started();
}

AmgSolver::~AmgSolver() { release(); }

void AmgSolver::release() {
  if (h_->pcg) HYPRE_ParCSRPCGDestroy(h_->pcg);
  if (h_->amg) HYPRE_BoomerAMGDestroy(h_->amg);
  if (h_->A) HYPRE_IJMatrixDestroy(h_->A);
  *h_ = Hypre{};
  ready_ = false;
}

LinearSolveSummary AmgSolver::analyze(const SymmetricCsc& m) {
  n_ = m.n;
  nnz_ = m.row_index.size();
  const int ranks = parallel::size(), me = parallel::rank();
  lo_ = static_cast<int>(static_cast<long long>(n_) * me / ranks);
  hi_ = static_cast<int>(static_cast<long long>(n_) * (me + 1) / ranks);
  return {};
}

namespace {
// The owned rows [lo, hi) of the full symmetric matrix whose lower triangle m holds, as CSR. Built at
// every factorize and dropped once hypre has its copy: kept, the arrays were 117 MB of a 1e6 bed's peak.
struct OwnedRows {
  std::vector<HYPRE_Int> columns_per_row;
  std::vector<HYPRE_BigInt> columns;
  std::vector<double> values;
};
OwnedRows owned_rows(const SymmetricCsc& m, int lo, int hi) {
  const int rows = hi - lo;
  std::vector<int> start(static_cast<std::size_t>(rows) + 1, 0);
  for (int c = 0; c < m.n; ++c)
    for (int k = m.col_ptr[c]; k < m.col_ptr[c + 1]; ++k) {
      const int r = m.row_index[k];
      if (r >= lo && r < hi) ++start[r - lo + 1];
      if (r != c && c >= lo && c < hi) ++start[c - lo + 1];
    }
  for (int i = 0; i < rows; ++i) start[i + 1] += start[i];
  OwnedRows out;
  out.columns_per_row.resize(static_cast<std::size_t>(rows));
  for (int i = 0; i < rows; ++i) out.columns_per_row[i] = start[i + 1] - start[i];
  out.columns.resize(static_cast<std::size_t>(start.back()));
  out.values.resize(out.columns.size());
  for (int c = 0; c < m.n; ++c)
    for (int k = m.col_ptr[c]; k < m.col_ptr[c + 1]; ++k) {
      const int r = m.row_index[k];
      if (r >= lo && r < hi) {  // A(r, c)
        const int slot = start[r - lo]++;
        out.columns[slot] = c;
        out.values[slot] = m.values[k];
      }
      if (r != c && c >= lo && c < hi) {  // A(c, r)
        const int slot = start[c - lo]++;
        out.columns[slot] = r;
        out.values[slot] = m.values[k];
      }
    }
  return out;
}

// Every hypre call returns an error code; the first that is not zero (or not only an allowed flag)
// becomes the failure of the solve, naming the call.
class HypreCalls {
 public:
  bool operator()(HYPRE_Int code, const char* call, HYPRE_Int allowed = 0) {
    if (code == 0) return true;
    if ((code & ~allowed) == 0) {  // hypre's error flag is sticky: clear an allowed one (non-convergence)
      HYPRE_ClearAllErrors();
      return true;
    }
    char text[256] = "";
    HYPRE_DescribeError(code, text);
    failure_ = "amg: " + std::string(call) + " returned hypre error " + std::to_string(code) + " (" + text + ")";
    HYPRE_ClearAllErrors();
    return false;
  }
  LinearSolveSummary failure() const { return {SolveStatus::failed, failure_}; }

 private:
  std::string failure_;
};
}  // namespace

LinearSolveSummary AmgSolver::factorize(const SymmetricCsc& m) {
  if (m.n != n_ || m.row_index.size() != nnz_)
    return {SolveStatus::failed, "amg: the matrix pattern differs from the analysed one"};
  release();
  // A cheap necessary condition (CHOLMOD would find the rest), each rank on its own rows (a network part's
  // other rows are incomplete), and every rank fails if one does: they must leave hypre's calls together.
  const MPI_Comm comm = MPI_COMM_WORLD;
  LinearSolveSummary diagonal = check_positive_diagonal(m, "amg", lo_, hi_);
  int bad = diagonal.ok() ? 0 : 1;
  MPI_Allreduce(MPI_IN_PLACE, &bad, 1, MPI_INT, MPI_MAX, comm);
  if (bad && diagonal.ok())
    diagonal = {SolveStatus::not_positive_definite, "amg: a diagonal entry of another rank's rows is not positive"};
  if (!diagonal.ok()) return diagonal;
  OwnedRows owned = owned_rows(m, lo_, hi_);  // ncols is not const in hypre's signature
  const int rows = hi_ - lo_;
  HypreCalls hypre;
  if (!hypre(HYPRE_IJMatrixCreate(comm, lo_, hi_ - 1, lo_, hi_ - 1, &h_->A), "HYPRE_IJMatrixCreate"))
    return hypre.failure();
  if (!hypre(HYPRE_IJMatrixSetObjectType(h_->A, HYPRE_PARCSR), "HYPRE_IJMatrixSetObjectType")) return hypre.failure();
  std::vector<HYPRE_Int> diag(static_cast<std::size_t>(rows), 0), offd(static_cast<std::size_t>(rows), 0);
  std::vector<HYPRE_BigInt> row_ids(static_cast<std::size_t>(rows));
  for (std::size_t i = 0, k = 0; i < static_cast<std::size_t>(rows); ++i) {
    row_ids[i] = lo_ + static_cast<HYPRE_BigInt>(i);
    for (const std::size_t end = k + static_cast<std::size_t>(owned.columns_per_row[i]); k < end; ++k)
      ++(owned.columns[k] >= lo_ && owned.columns[k] < hi_ ? diag[i] : offd[i]);
  }
  if (!hypre(HYPRE_IJMatrixSetDiagOffdSizes(h_->A, diag.data(), offd.data()), "HYPRE_IJMatrixSetDiagOffdSizes"))
    return hypre.failure();
  if (!hypre(HYPRE_IJMatrixInitialize(h_->A), "HYPRE_IJMatrixInitialize")) return hypre.failure();
  if (rows > 0 && !hypre(HYPRE_IJMatrixSetValues(h_->A, rows, owned.columns_per_row.data(), row_ids.data(),
                                                 owned.columns.data(), owned.values.data()),
                         "HYPRE_IJMatrixSetValues"))
    return hypre.failure();
  if (!hypre(HYPRE_IJMatrixAssemble(h_->A), "HYPRE_IJMatrixAssemble")) return hypre.failure();
  if (!hypre(HYPRE_IJMatrixGetObject(h_->A, reinterpret_cast<void**>(&h_->A_par)), "HYPRE_IJMatrixGetObject"))
    return hypre.failure();

  if (!hypre(HYPRE_BoomerAMGCreate(&h_->amg), "HYPRE_BoomerAMGCreate")) return hypre.failure();
  if (!hypre(HYPRE_BoomerAMGSetPrintLevel(h_->amg, 0), "HYPRE_BoomerAMGSetPrintLevel")) return hypre.failure();
  if (!hypre(HYPRE_BoomerAMGSetCoarsenType(h_->amg, 10), "HYPRE_BoomerAMGSetCoarsenType"))
    return hypre.failure();  // HMIS
  if (!hypre(HYPRE_BoomerAMGSetInterpType(h_->amg, 6), "HYPRE_BoomerAMGSetInterpType"))
    return hypre.failure();  // extended+i, the usual partner of HMIS
  if (!hypre(HYPRE_BoomerAMGSetPMaxElmts(h_->amg, 4), "HYPRE_BoomerAMGSetPMaxElmts")) return hypre.failure();
  // Aggressive coarsening on the finest level: measured on a 1e5 3-D lattice, the setup (which dominates)
  // fell from 0.65 s to 0.19 s for 14 PCG iterations instead of 10.
  if (!hypre(HYPRE_BoomerAMGSetAggNumLevels(h_->amg, 1), "HYPRE_BoomerAMGSetAggNumLevels")) return hypre.failure();
  if (!hypre(HYPRE_BoomerAMGSetStrongThreshold(h_->amg, options_.strong_threshold),
             "HYPRE_BoomerAMGSetStrongThreshold"))
    return hypre.failure();
  if (!hypre(HYPRE_BoomerAMGSetRelaxType(h_->amg, 8), "HYPRE_BoomerAMGSetRelaxType"))
    return hypre.failure();  // symmetric l1-Gauss-Seidel: keeps the preconditioner SPD
  if (!hypre(HYPRE_BoomerAMGSetNumSweeps(h_->amg, 1), "HYPRE_BoomerAMGSetNumSweeps")) return hypre.failure();
  if (!hypre(HYPRE_BoomerAMGSetMaxIter(h_->amg, 1), "HYPRE_BoomerAMGSetMaxIter")) return hypre.failure();
  if (!hypre(HYPRE_BoomerAMGSetTol(h_->amg, 0.0), "HYPRE_BoomerAMGSetTol")) return hypre.failure();

  if (!hypre(HYPRE_ParCSRPCGCreate(comm, &h_->pcg), "HYPRE_ParCSRPCGCreate")) return hypre.failure();
  if (!hypre(HYPRE_PCGSetTol(h_->pcg, options_.tolerance), "HYPRE_PCGSetTol")) return hypre.failure();
  if (!hypre(HYPRE_PCGSetMaxIter(h_->pcg, options_.max_iterations), "HYPRE_PCGSetMaxIter")) return hypre.failure();
  if (!hypre(HYPRE_PCGSetTwoNorm(h_->pcg, 1), "HYPRE_PCGSetTwoNorm")) return hypre.failure();
  if (!hypre(HYPRE_PCGSetPrintLevel(h_->pcg, 0), "HYPRE_PCGSetPrintLevel")) return hypre.failure();
  if (!hypre(HYPRE_PCGSetLogging(h_->pcg, 1), "HYPRE_PCGSetLogging")) return hypre.failure();
  if (!hypre(HYPRE_PCGSetPrecond(h_->pcg, reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSolve),
                                 reinterpret_cast<HYPRE_PtrToSolverFcn>(HYPRE_BoomerAMGSetup), h_->amg),
             "HYPRE_PCGSetPrecond"))
    return hypre.failure();
  ready_ = true;
  return {};
}

LinearSolveSummary AmgSolver::solve(const std::vector<double>& rhs, std::vector<double>& x) {
  if (!ready_) return {SolveStatus::failed, "amg: solve before factorize"};
  const MPI_Comm comm = MPI_COMM_WORLD;
  const int rows = hi_ - lo_;
  std::vector<HYPRE_BigInt> ids(static_cast<std::size_t>(rows));
  for (int i = 0; i < rows; ++i) ids[i] = lo_ + i;
  struct Vectors {  // destroyed on every return
    HYPRE_IJVector b = nullptr, x = nullptr;
    ~Vectors() {
      if (b) HYPRE_IJVectorDestroy(b);
      if (x) HYPRE_IJVectorDestroy(x);
    }
  } vectors;
  HYPRE_IJVector& b = vectors.b;
  HYPRE_IJVector& xv = vectors.x;
  HYPRE_ParVector b_par = nullptr, x_par = nullptr;
  HypreCalls hypre;
  for (HYPRE_IJVector* v : {&b, &xv}) {
    if (!hypre(HYPRE_IJVectorCreate(comm, lo_, hi_ - 1, v), "HYPRE_IJVectorCreate")) return hypre.failure();
    if (!hypre(HYPRE_IJVectorSetObjectType(*v, HYPRE_PARCSR), "HYPRE_IJVectorSetObjectType")) return hypre.failure();
    if (!hypre(HYPRE_IJVectorInitialize(*v), "HYPRE_IJVectorInitialize")) return hypre.failure();
  }
  std::vector<double> zero(static_cast<std::size_t>(rows), 0.0);
  if (rows > 0) {
    if (!hypre(HYPRE_IJVectorSetValues(b, rows, ids.data(), rhs.data() + lo_), "HYPRE_IJVectorSetValues"))
      return hypre.failure();
    if (!hypre(HYPRE_IJVectorSetValues(xv, rows, ids.data(), zero.data()), "HYPRE_IJVectorSetValues"))
      return hypre.failure();
  }
  if (!hypre(HYPRE_IJVectorAssemble(b), "HYPRE_IJVectorAssemble")) return hypre.failure();
  if (!hypre(HYPRE_IJVectorAssemble(xv), "HYPRE_IJVectorAssemble")) return hypre.failure();
  if (!hypre(HYPRE_IJVectorGetObject(b, reinterpret_cast<void**>(&b_par)), "HYPRE_IJVectorGetObject"))
    return hypre.failure();
  if (!hypre(HYPRE_IJVectorGetObject(xv, reinterpret_cast<void**>(&x_par)), "HYPRE_IJVectorGetObject"))
    return hypre.failure();

  if (!hypre(HYPRE_ParCSRPCGSetup(h_->pcg, h_->A_par, b_par, x_par), "HYPRE_ParCSRPCGSetup")) return hypre.failure();
  if (!hypre(HYPRE_ParCSRPCGSolve(h_->pcg, h_->A_par, b_par, x_par), "HYPRE_ParCSRPCGSolve", HYPRE_ERROR_CONV))
    return hypre.failure();
  HYPRE_Int iterations = 0, converged = 0;
  HYPRE_Real residual = 0.0;
  if (!hypre(HYPRE_PCGGetNumIterations(h_->pcg, &iterations), "HYPRE_PCGGetNumIterations")) return hypre.failure();
  if (!hypre(HYPRE_PCGGetFinalRelativeResidualNorm(h_->pcg, &residual), "HYPRE_PCGGetFinalRelativeResidualNorm"))
    return hypre.failure();
  if (!hypre(HYPRE_PCGGetConverged(h_->pcg, &converged), "HYPRE_PCGGetConverged")) return hypre.failure();
  iterations_ = static_cast<int>(iterations);

  std::vector<double> mine(static_cast<std::size_t>(rows));
  if (rows > 0 && !hypre(HYPRE_IJVectorGetValues(xv, rows, ids.data(), mine.data()), "HYPRE_IJVectorGetValues"))
    return hypre.failure();

  // Every rank receives the whole solution.
  const int ranks = parallel::size();
  std::vector<int> counts(static_cast<std::size_t>(ranks)), displs(static_cast<std::size_t>(ranks));
  for (int r = 0; r < ranks; ++r) {
    displs[r] = static_cast<int>(static_cast<long long>(n_) * r / ranks);
    counts[r] = static_cast<int>(static_cast<long long>(n_) * (r + 1) / ranks) - displs[r];
  }
  x.assign(static_cast<std::size_t>(n_), 0.0);
  MPI_Allgatherv(mine.data(), rows, MPI_DOUBLE, x.data(), counts.data(), displs.data(), MPI_DOUBLE, comm);

  if (!converged || !std::isfinite(residual))
    return {SolveStatus::failed, "amg: PCG did not reach the relative residual " +
                                     detail::format_number(options_.tolerance, "%.3g") + " in " +
                                     std::to_string(iterations) + " iterations (reached " +
                                     detail::format_number(residual, "%.3g") + ")"};
  return {};
}

}  // namespace tpdnet
