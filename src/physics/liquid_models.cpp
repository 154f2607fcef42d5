// Liquid-bridge geometry and volume.
#include "tpdnet/physics/liquid_models.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "base/format.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet {

namespace {
std::string fmt(double x) { return detail::format_number(x, "%.6g"); }
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
}  // namespace

namespace liquid {

double gap_area_m2(double r, double phi) {
  const double rc = r * std::sin(phi);
  return rc * r - (r * r * phi / 2.0 + rc * std::sqrt(r * r - rc * rc) / 2.0);
}

BridgeGeometry bridge_geometry(double r, double a, double phi) {
  constexpr double pi = std::numbers::pi;
  BridgeGeometry g;
  g.cap_radius_m = r * std::sin(phi);
  if (!(phi > 0.0 && phi < pi / 2.0))
    throw Error("liquid bridge", "filling angle " + fmt(phi * kDegPerRad) + " deg must lie in (0, 90) deg");
  if (!(g.cap_radius_m > a))
    throw Error("liquid bridge", "the wetted cap radius r sin(phi) = " + fmt(g.cap_radius_m) +
                                     " m does not exceed the contact radius a = " + fmt(a) +
                                     " m: the bridge is smaller than the contact spot (raise the filling angle)");
  const double c = std::cos(phi), t = std::tan(phi);
  g.liquid_area_m2 = 4.0 * pi * r * r * ((pi / 2.0 - phi) * t - (1.0 - c)) * ((1.0 - c) / c) - pi * a * a;
  if (!(g.liquid_area_m2 > 0.0))
    throw Error("liquid bridge", "eq. 14 gives a liquid area A_l = " + fmt(g.liquid_area_m2) +
                                     " m2 <= 0 at phi = " + fmt(phi * kDegPerRad) + " deg and a = " + fmt(a) +
                                     " m (the printed formula turns negative for small filling angles)");
  const double G = gap_area_m2(r, phi);
  g.liquid_length_m = G / (g.cap_radius_m - a);
  g.gas_area_m2 = 2.0 * pi * r * r - g.liquid_area_m2 - pi * a * a;
  g.gas_length_m = (r * r * (1.0 - pi / 4.0) - G) / (r - g.cap_radius_m);
  if (!(g.gas_area_m2 > 0.0 && g.gas_length_m > 0.0 && g.liquid_length_m > 0.0))
    throw Error("liquid bridge", "the bridge at phi = " + fmt(phi * kDegPerRad) + " deg leaves no gas gap (A_g = " +
                                     fmt(g.gas_area_m2) + " m2, l_g = " + fmt(g.gas_length_m) + " m)");
  return g;
}

double bridge_volume_m3(double r, double phi) {
  // Axis x from the contact point towards one sphere's centre (at x = r); the contact circle of the
  // wetted cap lies at X = r (1 - cos phi). Meniscus: circle of radius rho1 centred at (0, c),
  // c = rho1 + rho2 = r tan(phi), so y_m = c - sqrt(rho1^2 - x^2); sphere: y_s^2 = 2 r x - x^2.
  // Half volume = pi * int_0^X (y_m^2 - y_s^2) dx.
  const double rho1 = r * (1.0 / std::cos(phi) - 1.0);
  const double c = r * std::tan(phi);
  const double X = r * (1.0 - std::cos(phi));
  const double root = std::sqrt(std::max(0.0, rho1 * rho1 - X * X));
  const double int_sqrt = 0.5 * (X * root + rho1 * rho1 * std::asin(std::min(1.0, X / rho1)));
  const double half = std::numbers::pi * ((c * c + rho1 * rho1) * X - 2.0 * c * int_sqrt - r * X * X);
  return 2.0 * half;
}

double bridge_volume_quadrature_m3(double r, double phi, int intervals) {
  const double rho1 = r * (1.0 / std::cos(phi) - 1.0);
  const double c = r * std::tan(phi);
  const double X = r * (1.0 - std::cos(phi));
  auto f = [&](double x) {
    const double ym = c - std::sqrt(std::max(0.0, rho1 * rho1 - x * x));
    const double ys2 = 2.0 * r * x - x * x;
    return ym * ym - ys2;
  };
  const int n = intervals + (intervals % 2);
  const double h = X / n;
  double s = f(0.0) + f(X);
  for (int k = 1; k < n; ++k) s += (k % 2 ? 4.0 : 2.0) * f(k * h);
  return 2.0 * std::numbers::pi * s * h / 3.0;
}

double saturation_from_filling_angle(double phi, double r, double contacts, double void_volume_m3) {
  return contacts * bridge_volume_m3(r, phi) / void_volume_m3;
}

double filling_angle_from_saturation(double S, double r, double contacts, double void_volume_m3, double max_phi) {
  if (!(S > 0.0 && S <= 1.0)) throw Error("saturation", "must lie in (0, 1], got " + fmt(S));
  const double s_max = saturation_from_filling_angle(max_phi, r, contacts, void_volume_m3);
  if (S > s_max)
    throw Error("saturation", "S = " + fmt(S) + " needs a filling angle above the pendular limit " +
                                  fmt(max_phi * kDegPerRad) + " deg, which holds at most S = " + fmt(s_max) +
                                  " in this bed");
  double lo = 0.0, hi = max_phi;  // S(phi) increases monotonically from 0
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    (saturation_from_filling_angle(mid, r, contacts, void_volume_m3) < S ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace liquid
}  // namespace tpdnet
