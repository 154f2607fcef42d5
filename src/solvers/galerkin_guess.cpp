// The Galerkin projection of A x = b onto earlier solutions (modified Gram-Schmidt, then Eigen's k x k LLT).
#include "solvers/galerkin_guess.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <cstddef>

namespace tpdnet {

namespace {
double dot(const std::vector<double>& u, const std::vector<double>& v) {
  double s = 0.0;
  for (std::size_t i = 0; i < u.size(); ++i) s += u[i] * v[i];
  return s;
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
  const auto kk = static_cast<Eigen::Index>(k);
  Eigen::MatrixXd g(kk, kk);
  Eigen::VectorXd c(kk);
  std::vector<double> aq(n);
  for (Eigen::Index j = 0; j < kk; ++j) {
    a.multiply(q[j].data(), aq.data());
    for (Eigen::Index i = 0; i <= j; ++i) g(i, j) = g(j, i) = dot(q[i], aq);
    c(j) = dot(q[j], b);
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(g);
  if (llt.info() != Eigen::Success) return earlier.empty() ? std::vector<double>(n, 0.0) : earlier.back();
  c = llt.solve(c);
  std::vector<double> x(n, 0.0);
  for (Eigen::Index j = 0; j < kk; ++j)
    for (std::size_t i = 0; i < n; ++i) x[i] += c(j) * q[j][i];
  return x;
}

}  // namespace tpdnet
