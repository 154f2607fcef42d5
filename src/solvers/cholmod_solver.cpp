// CHOLMOD wrapper. The matrix is passed to CHOLMOD as a view of our arrays (no copy).
#include "solvers/cholmod_solver.hpp"

#include <cstring>

namespace tpdnet {

CholmodSolver::CholmodSolver() {
  cholmod_start(&common_);
  common_.supernodal = CHOLMOD_SUPERNODAL;
  common_.print = 0;  // errors come back through status codes, not stderr
  common_.error_handler = nullptr;
}

CholmodSolver::~CholmodSolver() {
  if (factor_) cholmod_free_factor(&factor_, &common_);
  cholmod_finish(&common_);
}

cholmod_sparse CholmodSolver::view(const SymmetricCsc& m) const {
  cholmod_sparse a;
  std::memset(&a, 0, sizeof a);
  a.nrow = static_cast<size_t>(m.n);
  a.ncol = static_cast<size_t>(m.n);
  a.nzmax = m.row_index.size();
  a.p = const_cast<int*>(m.col_ptr.data());
  a.i = const_cast<int*>(m.row_index.data());
  a.x = const_cast<double*>(m.values.data());
  a.stype = -1;  // lower triangle holds the matrix
  a.itype = CHOLMOD_INT;
  a.xtype = CHOLMOD_REAL;
  a.dtype = CHOLMOD_DOUBLE;
  a.sorted = 1;
  a.packed = 1;
  return a;
}

LinearSolveSummary CholmodSolver::status_summary(const char* call) const {
  if (common_.status == CHOLMOD_OK) return {};
  if (common_.status == CHOLMOD_NOT_POSDEF)
    return {SolveStatus::not_positive_definite, std::string(call) + ": matrix is not positive definite (column " +
                                                    std::to_string(factor_ ? factor_->minor : 0) + ")"};
  if (common_.status == CHOLMOD_OUT_OF_MEMORY) return {SolveStatus::failed, std::string(call) + ": out of memory"};
  if (common_.status < 0)
    return {SolveStatus::failed, std::string(call) + ": CHOLMOD error status " + std::to_string(common_.status)};
  return {};  // positive status codes are warnings that leave a usable result
}

LinearSolveSummary CholmodSolver::analyze(const SymmetricCsc& matrix) {
  if (factor_) cholmod_free_factor(&factor_, &common_);
  factorized_ = false;
  n_ = matrix.n;
  cholmod_sparse a = view(matrix);
  factor_ = cholmod_analyze(&a, &common_);
  if (!factor_) return {SolveStatus::failed, "cholmod_analyze failed with status " + std::to_string(common_.status)};
  return status_summary("cholmod_analyze");
}

LinearSolveSummary CholmodSolver::factorize(const SymmetricCsc& matrix) {
  if (!factor_ || matrix.n != n_) return {SolveStatus::failed, "cholmod: factorize() before analyze() of this pattern"};
  cholmod_sparse a = view(matrix);
  const int ok = cholmod_factorize(&a, factor_, &common_);
  factorized_ = ok && common_.status == CHOLMOD_OK;
  if (!ok) return {SolveStatus::failed, "cholmod_factorize failed with status " + std::to_string(common_.status)};
  return status_summary("cholmod_factorize");
}

LinearSolveSummary CholmodSolver::solve(const std::vector<double>& rhs, std::vector<double>& x) {
  if (!factorized_) return {SolveStatus::failed, "cholmod: solve() without a valid factorization"};
  cholmod_dense b;
  std::memset(&b, 0, sizeof b);
  b.nrow = static_cast<size_t>(n_);
  b.ncol = 1;
  b.nzmax = static_cast<size_t>(n_);
  b.d = static_cast<size_t>(n_);
  b.x = const_cast<double*>(rhs.data());
  b.xtype = CHOLMOD_REAL;
  b.dtype = CHOLMOD_DOUBLE;
  cholmod_dense* sol = cholmod_solve(CHOLMOD_A, factor_, &b, &common_);
  if (!sol) return {SolveStatus::failed, "cholmod_solve failed with status " + std::to_string(common_.status)};
  const double* xs = static_cast<const double*>(sol->x);
  x.assign(xs, xs + n_);
  cholmod_free_dense(&sol, &common_);
  return status_summary("cholmod_solve");
}

}  // namespace tpdnet
