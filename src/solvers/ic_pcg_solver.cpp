// IC(0)-preconditioned CG on the lower CSC pattern: a right-looking factorization that keeps only the
// matrix's own entries, column-oriented triangular solves, and the CG loop to IterativeOptions' relative
// residual.
#include "solvers/ic_pcg_solver.hpp"

#include <cmath>

#include "format.hpp"

namespace tpdnet {

namespace {

double dot(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
  return s;
}

}  // namespace

LinearSolveSummary IcPcgSolver::analyze(const SymmetricCsc& m) {
  // The pattern; the values come with each factorize.
  matrix_.n = m.n;
  matrix_.col_ptr = m.col_ptr;
  matrix_.row_index = m.row_index;
  matrix_.values.clear();
  ready_ = false;
  return {};
}

LinearSolveSummary IcPcgSolver::factorize(const SymmetricCsc& m) {
  ready_ = false;
  if (m.n != matrix_.n || m.row_index.size() != matrix_.row_index.size())
    return {SolveStatus::failed, "pcg-ic: the matrix pattern differs from the analysed one"};
  if (const LinearSolveSummary d = check_positive_diagonal(m, "pcg-ic"); !d.ok()) return d;
  matrix_.values = m.values;
  factor_ = m.values;
  const int n = matrix_.n;
  const auto& cp = matrix_.col_ptr;
  const auto& ri = matrix_.row_index;
  // Column j: its pivot, then its entries scaled; each product of two of them updates the entry (i, k)
  // of a later column k when the pattern has it (rows ascend in every column, so one merge per pair).
  for (int j = 0; j < n; ++j) {
    const int diag = cp[j];
    const double pivot = factor_[static_cast<std::size_t>(diag)];
    if (!(pivot > 0.0))
      return {SolveStatus::not_positive_definite,
              "pcg-ic: the incomplete factorization broke down at column " + std::to_string(j) + " (not an M-matrix?)"};
    const double d = std::sqrt(pivot);
    factor_[static_cast<std::size_t>(diag)] = d;
    for (int p = diag + 1; p < cp[j + 1]; ++p) factor_[static_cast<std::size_t>(p)] /= d;
    for (int q = diag + 1; q < cp[j + 1]; ++q) {
      const int k = ri[q];
      const double l_kj = factor_[static_cast<std::size_t>(q)];
      // Entries (i, k), i >= k, of column k against the rows i of column j from q on.
      int s = cp[k];
      for (int p = q; p < cp[j + 1]; ++p) {
        const int i = ri[p];
        while (s < cp[k + 1] && ri[s] < i) ++s;
        if (s == cp[k + 1]) break;
        if (ri[s] == i) factor_[static_cast<std::size_t>(s)] -= factor_[static_cast<std::size_t>(p)] * l_kj;
      }
    }
  }
  ready_ = true;
  return {};
}

void IcPcgSolver::precondition(const std::vector<double>& r, std::vector<double>& z) const {
  const int n = matrix_.n;
  const auto& cp = matrix_.col_ptr;
  const auto& ri = matrix_.row_index;
  z = r;
  for (int j = 0; j < n; ++j) {  // L y = r
    const double y = z[static_cast<std::size_t>(j)] /= factor_[static_cast<std::size_t>(cp[j])];
    for (int p = cp[j] + 1; p < cp[j + 1]; ++p)
      z[static_cast<std::size_t>(ri[p])] -= factor_[static_cast<std::size_t>(p)] * y;
  }
  for (int j = n - 1; j >= 0; --j) {  // L^T z = y
    double s = z[static_cast<std::size_t>(j)];
    for (int p = cp[j] + 1; p < cp[j + 1]; ++p)
      s -= factor_[static_cast<std::size_t>(p)] * z[static_cast<std::size_t>(ri[p])];
    z[static_cast<std::size_t>(j)] = s / factor_[static_cast<std::size_t>(cp[j])];
  }
}

LinearSolveSummary IcPcgSolver::solve(const std::vector<double>& rhs, std::vector<double>& x) {
  iterations_ = 0;
  if (!ready_) return {SolveStatus::failed, "pcg-ic: solve before a successful factorize"};
  const auto n = static_cast<std::size_t>(matrix_.n);
  const double b_norm = std::sqrt(dot(rhs, rhs));
  x.assign(n, 0.0);
  if (b_norm == 0.0) return {};
  std::vector<double> r = rhs, z, p, q(n);
  precondition(r, z);
  p = z;
  double rz = dot(r, z), r_norm = b_norm;
  const double target = options_.tolerance * b_norm;
  for (int k = 0; k < options_.max_iterations; ++k) {
    matrix_.multiply(p.data(), q.data());
    const double pq = dot(p, q);
    if (!(pq > 0.0))
      return {SolveStatus::not_positive_definite, "pcg-ic: CG met a direction of non-positive curvature"};
    const double alpha = rz / pq;
    double rr = 0.0;
    for (std::size_t v = 0; v < n; ++v) {
      x[v] += alpha * p[v];
      r[v] -= alpha * q[v];
      rr += r[v] * r[v];
    }
    iterations_ = k + 1;
    r_norm = std::sqrt(rr);
    if (r_norm <= target) return {};
    precondition(r, z);
    const double rz_next = dot(r, z);
    const double beta = rz_next / rz;
    for (std::size_t v = 0; v < n; ++v) p[v] = z[v] + beta * p[v];
    rz = rz_next;
  }
  return {SolveStatus::failed, "pcg-ic: PCG did not reach a relative residual of " +
                                   detail::format_number(options_.tolerance, "%.3g") + " in " +
                                   std::to_string(options_.max_iterations) + " iterations (reached " +
                                   detail::format_number(r_norm / b_norm, "%.3g") + ")"};
}

}  // namespace tpdnet
