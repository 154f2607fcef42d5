// DIC-preconditioned CG on the lower CSC pattern: pivots in one pass over the columns, CG on the split-
// preconditioned system by Eisenstat's trick, the true residual checked against IterativeOptions' relative
// tolerance.
#include "solvers/ic_pcg_solver.hpp"

#include <cmath>

#include "base/format.hpp"

namespace tpdnet {

namespace {

// Four partial sums: one running sum would wait on every addition's latency.
double dot(const double* a, const double* b, std::size_t n) {
  const std::size_t n4 = n - n % 4;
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

double dot(const std::vector<double>& a, const std::vector<double>& b) { return dot(a.data(), b.data(), a.size()); }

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
  // The relaxed pivots first; should one fail (seen only on indefinite matrices), plain DIC, whose pivots
  // stay positive on the diagonally dominant M-matrices the networks give.
  if (diagonal_pivots(options_.ic_relaxation) >= 0) {
    const int column = diagonal_pivots(0.0);
    if (column >= 0)
      return {SolveStatus::not_positive_definite, "pcg-ic: the incomplete factorization broke down at column " +
                                                      std::to_string(column) + " (not an M-matrix?)"};
  }
  ready_ = true;
  return {};
}

int IcPcgSolver::diagonal_pivots(double omega) {
  const int n = matrix_.n;
  const int* cp = matrix_.col_ptr.data();
  const int* ri = matrix_.row_index.data();
  const double* a = matrix_.values.data();
  std::vector<double> pivot(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) pivot[static_cast<std::size_t>(j)] = a[cp[j]];
  // Column j, once its pivot d_j is final, updates the later pivots: d_i -= a_ij^2 / d_j, the product of
  // L's entries (i, j) and (j, j)^-1 (j, i). Every product a_ij a_kj / d_j of two entries of the column
  // would update the entry (i, k); DIC keeps L's off-diagonals as A's, so it is dropped and omega times
  // it is moved onto d_i and d_k (modified IC: with omega = 1, L D^-1 L^T keeps A's row sums). Summed
  // over k != i that is omega a_ij (s_j - a_ij) / d_j, s_j the column's off-diagonal sum.
  for (int j = 0; j < n; ++j) {
    const double d = pivot[static_cast<std::size_t>(j)];
    if (!(d > 0.0) || !std::isfinite(d)) return j;
    double column_sum = 0.0;
    for (int p = cp[j] + 1; p < cp[j + 1]; ++p) column_sum += a[p];
    for (int p = cp[j] + 1; p < cp[j + 1]; ++p)
      pivot[static_cast<std::size_t>(ri[p])] -= a[p] * (a[p] + omega * (column_sum - a[p])) / d;
  }
  inverse_pivot_.resize(static_cast<std::size_t>(n));
  sqrt_pivot_.resize(static_cast<std::size_t>(n));
  splitting_diag_.resize(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) {
    const auto v = static_cast<std::size_t>(j);
    inverse_pivot_[v] = 1.0 / pivot[v];
    sqrt_pivot_[v] = std::sqrt(pivot[v]);
    splitting_diag_[v] = a[cp[j]] - 2.0 * pivot[v];
  }
  return -1;
}

void IcPcgSolver::forward_solve(double* y) const {
  const int n = matrix_.n;
  const int* cp = matrix_.col_ptr.data();
  const int* ri = matrix_.row_index.data();
  const double* a = matrix_.values.data();
  const double* inv_d = inverse_pivot_.data();
  for (int j = 0; j < n; ++j) {
    const double yj = y[j] *= inv_d[j];
    for (int p = cp[j] + 1; p < cp[j + 1]; ++p) y[ri[p]] -= a[p] * yj;
  }
}

void IcPcgSolver::backward_solve(double* y) const {
  const int* cp = matrix_.col_ptr.data();
  const int* ri = matrix_.row_index.data();
  const double* a = matrix_.values.data();
  const double* inv_d = inverse_pivot_.data();
  for (int j = matrix_.n - 1; j >= 0; --j) {
    double s = y[j];
    for (int p = cp[j] + 1; p < cp[j + 1]; ++p) s -= a[p] * y[ri[p]];
    y[j] = s * inv_d[j];
  }
}

void IcPcgSolver::apply_preconditioned(const double* v, double* q, double* t, double* w) const {
  // With u = S v and t = P^-T u: A t = P t + u + K t (K = diag(A) - 2 D), so
  // S P^-1 A P^-T S v = S (t + P^-1 (u + K t)). (Folding the scalings into the solves' loops measured
  // no faster.)
  const auto n = static_cast<std::size_t>(matrix_.n);
  const double* s = sqrt_pivot_.data();
  const double* k = splitting_diag_.data();
  for (std::size_t i = 0; i < n; ++i) t[i] = s[i] * v[i];
  backward_solve(t);
  for (std::size_t i = 0; i < n; ++i) w[i] = s[i] * v[i] + k[i] * t[i];
  forward_solve(w);
  for (std::size_t i = 0; i < n; ++i) q[i] = s[i] * (t[i] + w[i]);
}

void IcPcgSolver::unscale_residual(const double* v, double* y) const {
  // y = (D + L) g with g = S^-1 v; D g = S v.
  const int n = matrix_.n;
  const int* cp = matrix_.col_ptr.data();
  const int* ri = matrix_.row_index.data();
  const double* a = matrix_.values.data();
  const double* s = sqrt_pivot_.data();
  for (int j = 0; j < n; ++j) y[j] = s[j] * v[j];
  for (int j = 0; j < n; ++j) {
    const double gj = v[j] / s[j];
    for (int p = cp[j] + 1; p < cp[j + 1]; ++p) y[ri[p]] += a[p] * gj;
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
  // The correction to x solves A e = r0. In split form: (S P^-1 A P^-T S) y = S P^-1 r0, e = P^-T S y.
  std::vector<double> r(n), q(n), t(n), w(n), y(n, 0.0), d;
  matrix_.multiply(x.data(), q.data());
  for (std::size_t v = 0; v < n; ++v) r[v] = rhs[v] - q[v];
  double r_norm = std::sqrt(dot(r, r));
  const double target = options_.tolerance * b_norm;
  if (r_norm <= target) return {};
  const double r0_norm = r_norm;
  forward_solve(r.data());
  for (std::size_t v = 0; v < n; ++v) r[v] *= sqrt_pivot_[v];
  double rr = dot(r, r);
  // The true residual is P S^-1 r: it is formed only once the split one, scaled by the two's starting
  // ratio, predicts a residual within 10x of the target (a check per iteration from then on).
  const double predict = r0_norm / std::sqrt(rr);
  auto finish = [&] {
    for (std::size_t v = 0; v < n; ++v) y[v] *= sqrt_pivot_[v];
    backward_solve(y.data());
    for (std::size_t v = 0; v < n; ++v) x[v] += y[v];
  };
  d = r;
  for (int k = 0; k < options_.max_iterations; ++k) {
    apply_preconditioned(d.data(), q.data(), t.data(), w.data());
    const double dq = dot(d, q);
    if (!(dq > 0.0))
      return {SolveStatus::not_positive_definite, "pcg-ic: CG met a direction of non-positive curvature"};
    const double alpha = rr / dq;
    double rr_next = 0.0;
    for (std::size_t v = 0; v < n; ++v) {
      y[v] += alpha * d[v];
      r[v] -= alpha * q[v];
      rr_next += r[v] * r[v];
    }
    iterations_ = k + 1;
    r_norm = predict * std::sqrt(rr_next);
    if (r_norm <= 10.0 * target) {
      unscale_residual(r.data(), t.data());
      r_norm = std::sqrt(dot(t, t));
      if (r_norm <= target) {
        finish();
        return {};
      }
    }
    const double beta = rr_next / rr;
    for (std::size_t v = 0; v < n; ++v) d[v] = r[v] + beta * d[v];
    rr = rr_next;
  }
  finish();
  return {SolveStatus::failed, "pcg-ic: PCG did not reach a relative residual of " +
                                   detail::format_number(options_.tolerance, "%.3g") + " in " +
                                   std::to_string(options_.max_iterations) + " iterations (reached " +
                                   detail::format_number(r_norm / b_norm, "%.3g") + ")"};
}

}  // namespace tpdnet
