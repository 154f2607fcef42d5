// Sub-grid contact necks as links between the spheres' cells (see neck_link.hpp).
#include "resolve/neck_link.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "base/format.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet::resolve {

namespace {

// exp(-x) I0(x), x >= 0: the function itself below 50, its asymptotic series above (relative error < 1e-12).
double scaled_bessel_i0(double x) {
  if (x < 50.0) return std::exp(-x) * std::cyl_bessel_i(0.0, x);
  const double u = 1.0 / (8.0 * x);
  const double series = 1.0 + u * (1.0 + u * (9.0 / 2.0 + u * (75.0 / 2.0 + u * (3675.0 / 8.0))));
  return series / std::sqrt(2.0 * std::numbers::pi * x);
}

// 20-point Gauss-Legendre nodes and weights on [-1, 1] (the positive half).
constexpr std::array<double, 10> gl_x{0.0765265211334973, 0.2277858511416451, 0.3737060887154195, 0.5108670019508271,
                                      0.6360536807265150, 0.7463319064601508, 0.8391169718222188, 0.9122344282513259,
                                      0.9639719272779138, 0.9931285991850949};
constexpr std::array<double, 10> gl_w{0.1527533871307258, 0.1491729864726037, 0.1420961093183820, 0.1316886384491766,
                                      0.1181945319615184, 0.1019301198172404, 0.0832767415767048, 0.0626720483341091,
                                      0.0406014298003869, 0.0176140071391521};

double sq(double x) { return x * x; }

// The index of the cell along `axis` holding x (clamped to the grid).
int cell_along(const Grid& grid, int axis, double x) {
  const auto& nodes = grid.nodes_m[static_cast<std::size_t>(axis)];
  const auto it = std::upper_bound(nodes.begin(), nodes.end(), x);
  return std::clamp(static_cast<int>(it - nodes.begin()) - 1, 0, grid.cells[static_cast<std::size_t>(axis)] - 1);
}

// Where one end of a link sits: its cell, its centre before wrapping, and the grid's rise there.
struct LinkEnd {
  std::size_t cell = 0;
  Vec3 centre_m{};
  int periods_along_axis = 0;
  double rise_K_per_W = 0.0;
  double depth_m = 0.0;  // under the contact plane
};

// The cell a depth of about `cells_deep` cells under the contact point p on sphere s's side (direction -u
// into the sphere), with the grid's own rise about it; false if that cell is not inside the sphere.
bool link_end(const Geometry& g, const Grid& grid, const SolidSphere& s, const Vec3& p, const Vec3& into,
              double cells_deep, LinkEnd& end) {
  const bool periodic = g.fixed_by == FixedBy::periodic;
  // The cell widths at the contact (the grid's local spacing).
  Vec3 in_cell = p;
  periodic_box(g).wrap(in_cell);
  Vec3 widths{};
  for (int d = 0; d < 3; ++d) widths[d] = grid.width(d, cell_along(grid, d, in_cell[d]));
  const double h = std::max({widths[0], widths[1], widths[2]});
  Vec3 q{};
  for (int d = 0; d < 3; ++d) q[d] = p[d] + cells_deep * h * into[d];
  std::array<int, 3> ijk{};
  Vec3 centre{};
  int periods = 0;
  for (int d = 0; d < 3; ++d) {
    double x = q[d];
    int m = 0;
    if (periodic) {
      const double L = g.domain.hi[d] - g.domain.lo[d];
      m = static_cast<int>(std::floor((x - g.domain.lo[d]) / L));
      x -= m * L;
    } else if (x < g.domain.lo[d] || x > g.domain.hi[d]) {
      return false;
    }
    ijk[d] = cell_along(grid, d, x);
    centre[d] = grid.mid(d, ijk[d]) + m * (g.domain.hi[d] - g.domain.lo[d]);
    if (d == g.axis) periods = m;
  }
  // Inside the sphere, and at least half a cell deep under the contact plane.
  double r2 = 0.0, depth = 0.0;
  for (int d = 0; d < 3; ++d) {
    r2 += sq(centre[d] - s.centre_m[d]);
    depth += (centre[d] - p[d]) * into[d];
  }
  if (r2 >= sq(s.radius_m) || depth < 0.5 * h) return false;
  Vec3 w{};
  for (int d = 0; d < 3; ++d) w[d] = grid.width(d, ijk[d]);
  end.cell = grid.index(ijk[0], ijk[1], ijk[2]);
  end.centre_m = centre;
  end.periods_along_axis = periods;
  const double k = s.conductivity_W_per_mK;
  end.rise_K_per_W = lattice_source_rise_K_per_W(w, k) + 1.0 / (8.0 * std::numbers::pi * k * depth);
  end.depth_m = depth;
  return true;
}

}  // namespace

double lattice_source_rise_K_per_W(const Vec3& widths_m, double k_W_per_mK) {
  Vec3 c{};
  for (int d = 0; d < 3; ++d)
    c[d] = k_W_per_mK * widths_m[(d + 1) % 3] * widths_m[(d + 2) % 3] / widths_m[d];  // face conductances
  const double c_min = std::min({c[0], c[1], c[2]});
  auto f = [&](double t) {
    return scaled_bessel_i0(2.0 * c[0] * t) * scaled_bessel_i0(2.0 * c[1] * t) * scaled_bessel_i0(2.0 * c[2] * t);
  };
  auto piece = [&](double a, double b) {
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    double sum = 0.0;
    for (std::size_t m = 0; m < gl_x.size(); ++m) sum += gl_w[m] * (f(mid - half * gl_x[m]) + f(mid + half * gl_x[m]));
    return half * sum;
  };
  // [0, t0], then octaves to 2^24 t0, then the tail of f ~ A t^(-3/2) (1 + B / t).
  const double t0 = 1.0 / (2.0 * c_min);
  double total = piece(0.0, t0), t = t0;
  for (int octave = 0; octave < 24; ++octave, t *= 2.0) total += piece(t, 2.0 * t);
  double A = 1.0, B = 0.0;
  for (int d = 0; d < 3; ++d) {
    A /= std::sqrt(4.0 * std::numbers::pi * c[d]);
    B += 1.0 / (16.0 * c[d]);
  }
  total += A * (2.0 / std::sqrt(t) + (2.0 / 3.0) * B / (t * std::sqrt(t)));
  return total;
}

std::vector<NeckLink> neck_links(const Geometry& g, const Grid& grid) {
  std::vector<NeckLink> out;
  const bool periodic = g.fixed_by == FixedBy::periodic;
  for (const SolidNeck& nk : g.necks) {
    if (!nk.linked || !(nk.radius_m > 0.0)) continue;
    const SolidSphere& a = g.spheres[static_cast<std::size_t>(nk.sphere_i)];
    const SolidSphere& b = g.spheres[static_cast<std::size_t>(nk.sphere_j)];
    double d = 0.0;
    for (int k = 0; k < 3; ++k) d += sq(b.centre_m[k] - a.centre_m[k]);
    d = std::sqrt(d);
    Vec3 u{};
    for (int k = 0; k < 3; ++k) u[k] = (b.centre_m[k] - a.centre_m[k]) / d;
    const Vec3 p = contact_point_m(g, nk);
    bool inside = true;  // each contact once: where its point lies in the domain ([lo, hi) of a periodic cell)
    for (int k = 0; k < 3; ++k)
      inside = inside && p[k] >= g.domain.lo[k] && (periodic ? p[k] < g.domain.hi[k] : p[k] <= g.domain.hi[k]);
    if (!inside) continue;
    const Vec3 into_i{-u[0], -u[1], -u[2]};
    LinkEnd ei, ej;
    bool found = false;
    for (const double deep : {2.0, 3.0, 1.5})
      if (link_end(g, grid, a, p, into_i, deep, ei) && link_end(g, grid, b, p, u, deep, ej)) {
        found = true;
        break;
      }
    if (!found)
      throw Error("resolve: necks", "the contact at (" + detail::format_number(p[0], "%.4g") + ", " +
                                        detail::format_number(p[1], "%.4g") + ", " +
                                        detail::format_number(p[2], "%.4g") +
                                        ") m has no cell two cells deep in both spheres for its link: raise "
                                        "cells_per_diameter");
    // The sphere's curvature: an insulated sphere's Neumann function about a point of its surface holds
    // (1 / (4 pi k R)) ln(1 / rho) beside the half-space's 1 / (2 pi k rho), so each side adds that log from
    // the link end's depth (which the grid resolves) down to the contact's radius.
    auto curvature = [&](const SolidSphere& s, double depth) {
      return std::log(std::max(depth / nk.radius_m, 1.0)) /
             (4.0 * std::numbers::pi * s.conductivity_W_per_mK * s.radius_m);
    };
    const double constriction = (1.0 / a.conductivity_W_per_mK + 1.0 / b.conductivity_W_per_mK) / (4.0 * nk.radius_m) +
                                curvature(a, ei.depth_m) + curvature(b, ej.depth_m);
    const double resistance = constriction - ei.rise_K_per_W - ej.rise_K_per_W;
    if (!(resistance > 0.25 * constriction))
      throw Error("resolve: necks",
                  "the contact of radius " + detail::format_number(nk.radius_m, "%.3g") +
                      " m is too wide for a link on cells of this size (the grid itself carries most of its "
                      "constriction): resolve it (a finer grid) or lower link_below_cells");
    NeckLink link;
    link.cell_i = ei.cell;
    link.cell_j = ej.cell;
    link.conductance_W_per_K = 1.0 / resistance;
    link.axis_i_m = ei.centre_m[static_cast<std::size_t>(g.axis)];
    link.axis_j_m = ej.centre_m[static_cast<std::size_t>(g.axis)];
    link.periods_i = ei.periods_along_axis;
    link.periods_j = ej.periods_along_axis;
    out.push_back(link);
  }
  return out;
}

}  // namespace tpdnet::resolve
