// IC(0)-preconditioned CG: Eigen builds the incomplete factor of the lower triangle; the CG loop is here
// (the symmetric product of SymmetricCsc, the relative residual of IterativeOptions).
#include "solvers/ic_pcg_solver.hpp"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <cmath>

#include "format.hpp"

namespace tpdnet {

struct IcPcgSolver::Eigen {
  using Matrix = ::Eigen::SparseMatrix<double, ::Eigen::ColMajor, int>;
  ::Eigen::IncompleteCholesky<double, ::Eigen::Lower, ::Eigen::AMDOrdering<int>> ic;
  Matrix lower;
};

IcPcgSolver::IcPcgSolver(const IterativeOptions& options) : options_(options), e_(std::make_unique<Eigen>()) {}
IcPcgSolver::~IcPcgSolver() = default;

namespace {
::Eigen::SparseMatrix<double, ::Eigen::ColMajor, int> to_eigen(const SymmetricCsc& m) {
  const auto nnz = static_cast<::Eigen::Index>(m.values.size());
  return ::Eigen::Map<const ::Eigen::SparseMatrix<double, ::Eigen::ColMajor, int>>(m.n, m.n, nnz, m.col_ptr.data(),
                                                                                   m.row_index.data(), m.values.data());
}
}  // namespace

LinearSolveSummary IcPcgSolver::analyze(const SymmetricCsc& m) {
  e_->lower = to_eigen(m);
  e_->ic.analyzePattern(e_->lower);
  ready_ = false;
  return {};
}

LinearSolveSummary IcPcgSolver::factorize(const SymmetricCsc& m) {
  ready_ = false;
  // Eigen's shifted factorization succeeds on any matrix: check first what CHOLMOD would refuse outright,
  // a diagonal entry that is not positive and finite (the rest shows as non-positive curvature in CG).
  if (const int c = m.nonpositive_diagonal(); c >= 0)
    return {SolveStatus::not_positive_definite,
            "pcg-ic: diagonal entry " + std::to_string(c) + " is " +
                detail::format_number(m.values[static_cast<std::size_t>(m.col_ptr[c])], "%.3g") +
                " (the matrix is not positive definite)"};
  matrix_ = m;
  e_->lower = to_eigen(m);
  e_->ic.factorize(e_->lower);
  ready_ = e_->ic.info() == ::Eigen::Success;
  if (!ready_) return {SolveStatus::not_positive_definite, "the incomplete Cholesky factorization failed"};
  return {};
}

LinearSolveSummary IcPcgSolver::solve(const std::vector<double>& rhs, std::vector<double>& x) {
  iterations_ = 0;
  if (!ready_) return {SolveStatus::failed, "solve before a successful factorize"};
  const auto n = static_cast<std::size_t>(matrix_.n);
  using Vector = ::Eigen::VectorXd;
  const ::Eigen::Map<const Vector> b(rhs.data(), matrix_.n);
  const double b_norm = b.norm();
  x.assign(n, 0.0);
  if (b_norm == 0.0) return {};
  ::Eigen::Map<Vector> xv(x.data(), matrix_.n);
  Vector r = b, z = e_->ic.solve(r), p = z, q(matrix_.n);
  double rz = r.dot(z);
  const double target = options_.tolerance * b_norm;
  for (int k = 0; k < options_.max_iterations; ++k) {
    matrix_.multiply(p.data(), q.data());
    const double pq = p.dot(q);
    if (!(pq > 0.0)) return {SolveStatus::not_positive_definite, "CG met a direction of non-positive curvature"};
    const double alpha = rz / pq;
    xv += alpha * p;
    r -= alpha * q;
    iterations_ = k + 1;
    if (r.norm() <= target) return {};
    z = e_->ic.solve(r);
    const double rz_next = r.dot(z);
    p = z + (rz_next / rz) * p;
    rz = rz_next;
  }
  return {SolveStatus::failed, "PCG did not reach a relative residual of " +
                                   detail::format_number(options_.tolerance, "%.3g") + " in " +
                                   std::to_string(options_.max_iterations) + " iterations (reached " +
                                   detail::format_number(r.norm() / b_norm, "%.3g") + ")"};
}

}  // namespace tpdnet
