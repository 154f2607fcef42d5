// A contact's disc between two half-spaces, solved on rings (see contact_disc.hpp).
#include "resolve/contact_disc.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "tpdnet/base/error.hpp"

namespace tpdnet::resolve {

namespace {

// The complete elliptic integrals K(k) and E(k) of modulus k in [0, 1), by the arithmetic-geometric mean.
struct Elliptic {
  double K = 0.0, E = 0.0;
};
Elliptic complete_elliptic(double k) {
  double a = 1.0, b = std::sqrt((1.0 - k) * (1.0 + k)), c = k;
  double sum = 0.5 * c * c, power = 0.5;
  for (int n = 0; n < 40 && std::abs(c) > 1e-9 * a; ++n) {  // the sum takes c^2: 1e-18 of a^2 is round-off
    c = 0.5 * (a - b);
    const double next_b = std::sqrt(a * b);
    a = 0.5 * (a + b);
    b = next_b;
    power *= 2.0;
    sum += power * c * c;
  }
  const double K = std::numbers::pi / (2.0 * a);
  return {K, K * (1.0 - sum)};
}

// The integral over the disc of radius c of dA' / |r - r'| at a point of its plane a distance rho from its
// centre (the potential of a uniform unit density): 4 c E(rho/c) inside, 4 rho (E(c/rho) - (1 - c^2/rho^2)
// K(c/rho)) outside.
double disc_potential_m(double rho, double c) {
  if (c <= 0.0) return 0.0;
  if (rho < c) return 4.0 * c * complete_elliptic(rho / c).E;
  if (rho == c) return 4.0 * c;
  const double m = c / rho;
  const Elliptic e = complete_elliptic(m);
  return 4.0 * rho * (e.E - (1.0 - m * m) * e.K);
}

// Ring edges on [0, disc.outer_m]: the isothermal part graded towards its edge, the interface graded from its
// inner edge on the core's scale and towards the disc's rim.
std::vector<double> ring_edges(const ContactDisc& disc, int rings) {
  const double a = disc.isothermal_m, b = disc.outer_m;
  std::vector<double> edges{0.0};
  const int iso = a > 0.0 ? std::max(4, rings / 4) : 0;
  for (int m = 1; m <= iso; ++m) edges.push_back(a * std::sin(0.5 * std::numbers::pi * m / iso));
  const double span = b - a;
  const int rim = std::max(8, rings / 2);
  std::vector<double> film;
  for (int m = 1; m <= rim; ++m) film.push_back(a + span * std::sin(0.5 * std::numbers::pi * m / rim));
  const double core = std::clamp(disc.core_m, 1e-9 * span, span);
  for (double w = core / 8.0; w < span; w *= 2.0) film.push_back(a + w);
  if (a > 0.0)  // towards the neck's edge from outside too
    for (int m = 1; m < iso; ++m)
      film.push_back(a + std::min(span, a) * (1.0 - std::sin(0.5 * std::numbers::pi * m / iso)));
  if (disc.focus_m > a && disc.focus_m < b) {
    film.push_back(disc.focus_m);
    for (double w = 1e-2 * disc.focus_m; w < span; w *= 2.0)
      for (const double r : {disc.focus_m - w, disc.focus_m + w})
        if (r > a && r < b) film.push_back(r);
  }
  std::sort(film.begin(), film.end());
  for (const double r : film)
    if (r > edges.back() * (1.0 + 1e-6) + 1e-300 && r < b * (1.0 - 1e-6)) edges.push_back(r);
  edges.push_back(b);
  return edges;
}

}  // namespace

double contact_disc_resistance_K_per_W(const ContactDisc& disc, int rings) {
  const double kappa = 1.0 / disc.k_i_W_per_mK + 1.0 / disc.k_j_W_per_mK;
  if (!(disc.outer_m > 0.0) || !(disc.isothermal_m >= 0.0) || disc.isothermal_m > disc.outer_m || !(kappa > 0.0) ||
      !std::isfinite(kappa))
    throw InternalError("resolve: contact disc", "needs 0 <= isothermal <= outer, outer > 0 and k_i, k_j > 0");
  if (disc.isothermal_m >= disc.outer_m) return kappa / (4.0 * disc.outer_m);
  if (!disc.ring_conductance_W_per_K) throw InternalError("resolve: contact disc", "no interface conductance");
  const std::vector<double> edges = ring_edges(disc, rings);
  const int n = static_cast<int>(edges.size()) - 1;
  // Unknowns: each ring's heat flow Q_m (uniform over it). At each ring's mean radius rho_n:
  //   Q_n / C_n + kappa sum_m S_nm Q_m / A_m = 1 K  (C_n: the ring's interface conductance; none if isothermal),
  // S_nm = (psi(rho_n, r_m+1) - psi(rho_n, r_m)) / (2 pi): a half-space's surface rise per unit flux density.
  Eigen::MatrixXd A(n, n);
  std::vector<double> potential_at_edges(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i < n; ++i) {
    const double r1 = edges[static_cast<std::size_t>(i)], r2 = edges[static_cast<std::size_t>(i) + 1];
    const double rho = std::sqrt(0.5 * (r1 * r1 + r2 * r2));
    for (std::size_t e = 0; e < edges.size(); ++e) potential_at_edges[e] = disc_potential_m(rho, edges[e]);
    for (int m = 0; m < n; ++m) {
      const double area = std::numbers::pi * (edges[m + 1] * edges[m + 1] - edges[m] * edges[m]);
      A(i, m) = kappa * (potential_at_edges[m + 1] - potential_at_edges[m]) / (2.0 * std::numbers::pi * area);
    }
    if (r1 >= disc.isothermal_m) {
      const double c = disc.ring_conductance_W_per_K(r1, r2);
      if (!(c > 0.0) || !std::isfinite(c))
        throw InternalError("resolve: contact disc", "a ring's interface conductance is not positive and finite");
      A(i, i) += 1.0 / c;
    }
  }
  const Eigen::VectorXd q = A.partialPivLu().solve(Eigen::VectorXd::Ones(n));
  const double total = q.sum();
  if (!(total > 0.0) || !std::isfinite(total))
    throw InternalError("resolve: contact disc", "the rings' heat flows do not sum to a positive conductance");
  return 1.0 / total;
}

}  // namespace tpdnet::resolve
