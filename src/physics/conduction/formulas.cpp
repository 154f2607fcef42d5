// The conduction models' formulas (MODELS.md sections 2-4); sources in conduction_formulas.hpp.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "tpdnet/base/error.hpp"
#include "tpdnet/physics/conduction_formulas.hpp"
#include "tpdnet/physics/conduction_model.hpp"

namespace tpdnet::conduction {

namespace {

constexpr double pi = std::numbers::pi;

// gap(r) + M in a form without cancellation: R - sqrt(R^2 - r^2) = r^2 / (R + sqrt(R^2 - r^2)).
double gap_plus_jump_m(double Ri, double Rj, double d, double r, double M) {
  const double wi = std::sqrt(std::max(0.0, Ri * Ri - r * r)), wj = std::sqrt(std::max(0.0, Rj * Rj - r * r));
  return (d - Ri - Rj) + r * r / (Ri + wi) + r * r / (Rj + wj) + M;
}

struct Simpson {
  double Ri, Rj, d, M;
  double f(double u) const { return pi / gap_plus_jump_m(Ri, Rj, d, std::sqrt(u), M); }  // integrand in u = r^2
  double adapt(double a, double b, double fa, double fm, double fb, double whole, double tol, int depth) const {
    const double m = 0.5 * (a + b), lm = 0.5 * (a + m), rm = 0.5 * (m + b);
    const double flm = f(lm), frm = f(rm);
    const double left = (m - a) / 6.0 * (fa + 4.0 * flm + fm), right = (b - m) / 6.0 * (fm + 4.0 * frm + fb);
    const double diff = left + right - whole;
    if (depth <= 0 || std::abs(diff) <= 15.0 * tol) return left + right + diff / 15.0;
    return adapt(a, m, fa, flm, fm, left, 0.5 * tol, depth - 1) + adapt(m, b, fm, frm, fb, right, 0.5 * tol, depth - 1);
  }
};

}  // namespace

double voronoi_face_radius_m(double mean_radius_m, double porosity) {
  return 0.56 * mean_radius_m * std::pow(1.0 - porosity, -1.0 / 3.0);
}

double voronoi_core_W_per_K(double R, double D, double a, double r_f, double r_c, double k_s, double k_f, double M) {
  const double A = (1.0 / r_c - 1.0 / R) / k_s + 1.0 / (k_f * R) + 0.5 * M / (k_f * R * R);
  const double B = 1.0 / (k_f * D);
  const double c0 = D / std::sqrt(r_f * r_f + D * D);
  const double c1 = D / std::sqrt(a * a + D * D);
  const double lo = A - B * c0, hi = A - B * c1;
  if (!(hi > 0.0) || !(lo > hi)) return 0.0;  // the face does not reach past the contact circle
  return pi / B * std::log(lo / hi);
}

double fluid_layer_radius_m(double Ri, double Rj, double d, double delta) {
  const double R_max = std::max(Ri, Rj), R_min = std::min(Ri, Rj);
  const double P = std::pow(R_max * (1.0 + delta), 2);
  if (d * d <= P - R_min * R_min) return R_min;
  const double x = (P - R_min * R_min + d * d) / (2.0 * d);
  return std::sqrt(std::max(0.0, P - x * x));
}

double gas_gap_quadrature_W_per_K(double Ri, double Rj, double d, double r_lo, double r_up, double k_f, double M,
                                  double relative_tolerance) {
  if (!(r_up > r_lo)) return 0.0;
  const double d_min = std::sqrt(Ri * Ri - r_lo * r_lo) + std::sqrt(Rj * Rj - r_lo * r_lo);
  const Simpson s{Ri, Rj, std::max(d, d_min), M};
  const double a = r_lo * r_lo, b = r_up * r_up, m = 0.5 * (a + b);
  const double fa = s.f(a), fm = s.f(m), fb = s.f(b);
  const double whole = (b - a) / 6.0 * (fa + 4.0 * fm + fb);
  // The integrand peaks where the gap closes: a first estimate sets the absolute tolerance.
  const double rough = s.adapt(a, b, fa, fm, fb, whole, 1e-3 * std::abs(whole), 30);
  return k_f * s.adapt(a, b, fa, fm, fb, whole, relative_tolerance * rough, 60);
}

double gas_gap_W_per_K(double Ri, double Rj, double d, double r_lo, double r_up, double k_f, double M) {
  if (!(r_up > r_lo)) return 0.0;
  if (Ri != Rj) return gas_gap_quadrature_W_per_K(Ri, Rj, d, r_lo, r_up, k_f, M);
  // Equal spheres: with w = sqrt(R^2 - r^2), r dr = -w dw and gap + M = c - 2w, c = d + M:
  //   H_g = 2 pi k_f [ (w_up - w_lo)/2 + (c/4) ln((c - 2 w_up)/(c - 2 w_lo)) ].
  const double R = Ri;
  const double w_lo = std::sqrt(R * R - r_lo * r_lo), w_up = std::sqrt(R * R - r_up * r_up);
  const double dd = std::max(d, 2.0 * w_lo);
  const double g_lo = gap_plus_jump_m(R, R, dd, r_lo, M), g_up = gap_plus_jump_m(R, R, dd, r_up, M);
  return 2.0 * pi * k_f * (0.5 * (w_up - w_lo) + 0.25 * (dd + M) * std::log(g_up / g_lo));
}

double batchelor_obrien_W_per_K(double r_eff, double h, double a, double k_s, double k_f) {
  const double alpha = k_s / k_f, ln_a2 = std::log(alpha * alpha);
  const double scale = pi * k_f * r_eff;
  if (a > 0.0 || h <= 0.0) {
    const double beta = alpha * a / r_eff;
    auto small = [&](double b) { return 0.17 * b * b + ln_a2; };
    auto large = [&](double b) { return 2.0 * b / pi - 2.0 * std::log(b) + ln_a2; };
    if (beta <= 1.0) return scale * small(beta);
    if (beta >= 100.0) return scale * large(beta);
    const double t = (beta - 1.0) / 99.0;
    return scale * ((1.0 - t) * small(1.0) + t * large(100.0));
  }
  const double lambda = alpha * alpha * h / r_eff;
  const double xi2 = interior_cylinder_xi * interior_cylinder_xi;
  auto far = [&](double gap) { return std::log(1.0 + xi2 * r_eff / gap); };
  if (lambda <= 0.01) return scale * ln_a2;
  if (lambda >= 100.0) return scale * far(h);
  const double t = (std::log(lambda) - std::log(0.01)) / (std::log(100.0) - std::log(0.01));
  return scale * ((1.0 - t) * ln_a2 + t * far(100.0 * r_eff / (alpha * alpha)));
}

double overlap_circle_radius_m(double Ri, double Rj, double d) {
  if (!(d < Ri + Rj) || !(d > 0.0)) return 0.0;
  // Heron-like form of the lens' circle: a^2 = R_i^2 - x^2, x = (d^2 + R_i^2 - R_j^2) / (2 d).
  const double x = (d * d + Ri * Ri - Rj * Rj) / (2.0 * d);
  return std::sqrt(std::max(0.0, Ri * Ri - x * x));
}

}  // namespace tpdnet::conduction
