// IC(0)-preconditioned CG on the lower CSC pattern: a right-looking factorization that keeps only the
// matrix's own entries, column-oriented triangular solves, and the CG loop to IterativeOptions' relative
// residual.
#include "solvers/ic_pcg_solver.hpp"

#include <cmath>

#include "format.hpp"

namespace tpdnet {

namespace {

// Four partial sums: one running sum would wait on every addition's latency.
double dot(const std::vector<double>& a, const std::vector<double>& b) {
  const std::size_t n = a.size(), n4 = n - n % 4;
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  for (std::size_t k = 0; k < n4; k += 4) {
    s0 += a[k] * b[k];
    s1 += a[k + 1] * b[k + 1];
    s2 += a[k + 2] * b[k + 2];
    s3 += a[k + 3] * b[k + 3];
  }
  for (std::size_t k = n4; k < n; ++k) s0 += a[k] * b[k];
  return (s0 + s1) + (s2 + s3);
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
  // The relaxed modified factor first; should a pivot fail (seen only on indefinite matrices), the plain
  // IC(0), which cannot break down on the M-matrices the networks give.
  if (incomplete_cholesky(options_.ic_relaxation) >= 0) {
    const int column = incomplete_cholesky(0.0);
    if (column >= 0)
      return {SolveStatus::not_positive_definite, "pcg-ic: the incomplete factorization broke down at column " +
                                                      std::to_string(column) + " (not an M-matrix?)"};
  }
  const int n = matrix_.n;
  inverse_diagonal_.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j)
    inverse_diagonal_[static_cast<std::size_t>(j)] = 1.0 / factor_[static_cast<std::size_t>(matrix_.col_ptr[j])];
  ready_ = true;
  return {};
}

int IcPcgSolver::incomplete_cholesky(double omega) {
  factor_ = matrix_.values;
  const int n = matrix_.n;
  const auto& cp = matrix_.col_ptr;
  const auto& ri = matrix_.row_index;
  // Column j: its pivot, then its entries scaled; each product of two of them updates the entry (i, k)
  // of a later column k when the pattern has it (rows ascend in every column, so one merge per pair),
  // and otherwise moves omega times the dropped fill onto the diagonals of rows i and k.
  for (int j = 0; j < n; ++j) {
    const int diag = cp[j];
    const double pivot = factor_[static_cast<std::size_t>(diag)];
    if (!(pivot > 0.0)) return j;
    const double d = std::sqrt(pivot);
    factor_[static_cast<std::size_t>(diag)] = d;
    for (int p = diag + 1; p < cp[j + 1]; ++p) factor_[static_cast<std::size_t>(p)] /= d;
    for (int q = diag + 1; q < cp[j + 1]; ++q) {
      const int k = ri[q];
      const double l_kj = factor_[static_cast<std::size_t>(q)];
      factor_[static_cast<std::size_t>(cp[k])] -= l_kj * l_kj;  // (k, k): always in the pattern
      // Entries (i, k), i > k, of column k against the rows i of column j after q.
      int s = cp[k] + 1;
      for (int p = q + 1; p < cp[j + 1]; ++p) {
        const int i = ri[p];
        while (s < cp[k + 1] && ri[s] < i) ++s;
        const double update = factor_[static_cast<std::size_t>(p)] * l_kj;
        if (s < cp[k + 1] && ri[s] == i) {
          factor_[static_cast<std::size_t>(s)] -= update;
        } else if (omega > 0.0) {
          factor_[static_cast<std::size_t>(cp[i])] -= omega * update;
          factor_[static_cast<std::size_t>(cp[k])] -= omega * update;
        }
      }
    }
  }
  return -1;
}

void IcPcgSolver::precondition(const std::vector<double>& r, std::vector<double>& z) const {
  const int n = matrix_.n;
  const int* cp = matrix_.col_ptr.data();
  const int* ri = matrix_.row_index.data();
  const double* l = factor_.data();
  const double* inv_d = inverse_diagonal_.data();
  z = r;
  double* y = z.data();
  for (int j = 0; j < n; ++j) {  // L y = r
    const double yj = y[j] *= inv_d[j];
    for (int p = cp[j] + 1; p < cp[j + 1]; ++p) y[ri[p]] -= l[p] * yj;
  }
  for (int j = n - 1; j >= 0; --j) {  // L^T z = y
    double s = y[j];
    for (int p = cp[j] + 1; p < cp[j + 1]; ++p) s -= l[p] * y[ri[p]];
    y[j] = s * inv_d[j];
  }
}

LinearSolveSummary IcPcgSolver::solve(const std::vector<double>& rhs, std::vector<double>& x) {
  x.assign(static_cast<std::size_t>(matrix_.n), 0.0);
  return solve_from(rhs, x);
}

LinearSolveSummary IcPcgSolver::solve_from(const std::vector<double>& rhs, std::vector<double>& x) {
  iterations_ = 0;
  if (!ready_) return {SolveStatus::failed, "pcg-ic: solve before a successful factorize"};
  const auto n = static_cast<std::size_t>(matrix_.n);
  if (x.size() != n) return {SolveStatus::failed, "pcg-ic: the starting guess has the wrong size"};
  const double b_norm = std::sqrt(dot(rhs, rhs));
  if (b_norm == 0.0) {
    x.assign(n, 0.0);
    return {};
  }
  std::vector<double> r(n), z, p, q(n);
  matrix_.multiply(x.data(), q.data());
  for (std::size_t v = 0; v < n; ++v) r[v] = rhs[v] - q[v];
  double r_norm = std::sqrt(dot(r, r));
  const double target = options_.tolerance * b_norm;
  if (r_norm <= target) return {};
  precondition(r, z);
  p = z;
  double rz = dot(r, z);
  for (int k = 0; k < options_.max_iterations; ++k) {
    matrix_.multiply(p.data(), q.data());
    const double pq = dot(p, q);
    if (!(pq > 0.0))
      return {SolveStatus::not_positive_definite, "pcg-ic: CG met a direction of non-positive curvature"};
    const double alpha = rz / pq;
    for (std::size_t v = 0; v < n; ++v) {
      x[v] += alpha * p[v];
      r[v] -= alpha * q[v];
    }
    iterations_ = k + 1;
    r_norm = std::sqrt(dot(r, r));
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
