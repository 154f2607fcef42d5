// The Galerkin projection of A x = b onto earlier solutions (modified Gram-Schmidt, then a k x k Cholesky).
#include "solvers/galerkin_guess.hpp"

#include <cmath>
#include <cstddef>

namespace tpdnet {

namespace {
double dot(const std::vector<double>& u, const std::vector<double>& v) {
  double s = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) s += u[i] * v[i];
  return s;
}

// Solves G c = c in place for a symmetric positive definite k x k G (row-major, overwritten by its
// Cholesky factor); false when G is not numerically positive definite.
bool cholesky_solve(std::vector<double>& g, std::vector<double>& c) {
  const std::size_t k = c.size();
  for (std::size_t j = 0; j < k; ++j) {
    double d = g[j * k + j];
    for (std::size_t m = 0; m < j; ++m) d -= g[j * k + m] * g[j * k + m];
    if (!(d > 0.0)) return false;
    d = std::sqrt(d);
    g[j * k + j] = d;
    for (std::size_t i = j + 1; i < k; ++i) {
      double s = g[i * k + j];
      for (std::size_t m = 0; m < j; ++m) s -= g[i * k + m] * g[j * k + m];
      g[i * k + j] = s / d;
    }
  }
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t m = 0; m < i; ++m) c[i] -= g[i * k + m] * c[m];
    c[i] /= g[i * k + i];
  }
  for (std::size_t i = k; i-- > 0;) {
    for (std::size_t m = i + 1; m < k; ++m) c[i] -= g[m * k + i] * c[m];
    c[i] /= g[i * k + i];
  }
  return true;
}
}  // namespace

std::vector<double> galerkin_guess(const SymmetricCsc& a, const std::vector<double>& b,
                                   const std::vector<std::vector<double>>& earlier) {
  const std::size_t n = b.size();
  // A vector whose part outside the others' span is below this fraction of its length adds nothing that
  // double precision resolves.
  constexpr double dependent = 1e-10;
  std::vector<std::vector<double>> q;
  for (const std::vector<double>& e : earlier) {
    std::vector<double> v = e;
    const double length = std::sqrt(dot(v, v));
    for (const std::vector<double>& u : q) {
      const double c = dot(u, v);
      for (std::size_t i = 0; i < n; ++i) v[i] -= c * u[i];
    }
    const double rest = std::sqrt(dot(v, v));
    if (!(rest > dependent * length)) continue;
    for (double& x : v) x /= rest;
    q.push_back(std::move(v));
  }
  const std::size_t k = q.size();
  std::vector<double> g(k * k), c(k), aq(n);
  for (std::size_t j = 0; j < k; ++j) {
    a.multiply(q[j].data(), aq.data());
    for (std::size_t i = 0; i <= j; ++i) g[i * k + j] = g[j * k + i] = dot(q[i], aq);
    c[j] = dot(q[j], b);
  }
  if (!cholesky_solve(g, c)) return earlier.empty() ? std::vector<double>(n, 0.0) : earlier.back();
  std::vector<double> x(n, 0.0);
  for (std::size_t j = 0; j < k; ++j)
    for (std::size_t i = 0; i < n; ++i) x[i] += c[j] * q[j][i];
  return x;
}

}  // namespace tpdnet
