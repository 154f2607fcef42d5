// The gas film across a grid face between two spheres (see film_face.hpp).
#include "resolve/film_face.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace tpdnet::resolve {

namespace {

double sq(double x) { return x * x; }

// Where the face's line at lateral point (u, v) leaves the lower sphere and enters the upper one, along the
// face's axis (inside the box or not); `hit` false where it misses either.
struct LineEnds {
  double exit_lower_m = 0.0, entry_upper_m = 0.0;
  bool hit = false;
};
LineEnds line_ends(const FilmFace& face, const FilmPair& pair, double u_m, double v_m) {
  const int a = face.axis, a1 = (a + 1) % 3, a2 = (a + 2) % 3;
  const SolidSphere& lo = pair.lower;
  const SolidSphere& hi = pair.upper;
  const double rho_lo2 = sq(u_m - lo.centre_m[a1]) + sq(v_m - lo.centre_m[a2]);
  const double rho_hi2 = sq(u_m - hi.centre_m[a1]) + sq(v_m - hi.centre_m[a2]);
  LineEnds out;
  out.hit = rho_lo2 < sq(lo.radius_m) && rho_hi2 < sq(hi.radius_m);
  out.exit_lower_m = lo.centre_m[a] + std::sqrt(std::max(0.0, sq(lo.radius_m) - rho_lo2));
  out.entry_upper_m = hi.centre_m[a] - std::sqrt(std::max(0.0, sq(hi.radius_m) - rho_hi2));
  return out;
}

// 6-point Gauss-Legendre on [0, 1].
constexpr std::array<double, 6> gl_x{0.033765242898423975, 0.16939530676686776, 0.38069040695840156,
                                     0.61930959304159844,  0.83060469323313224, 0.96623475710157603};
constexpr std::array<double, 6> gl_w{0.085662246189585173, 0.18038078652406930, 0.23395696728634552,
                                     0.23395696728634552,  0.18038078652406930, 0.085662246189585173};

// Where the film's integrand is sharp, as radii about the polar origin: `focus_m`, where the gap is thinnest
// (0: the origin; an overlapping pair's overlap circle), graded towards from both sides down to `floor_m`;
// `break_m`, where it jumps (a neck's excluded radius), a cut. Negative: none.
struct RadialFeatures {
  double focus_m = 0.0, floor_m = 0.0, break_m = -1.0;
};

// The integral of f and of 1 over the rectangle between the corners (ou, ov) and (cu, cv) by polar
// Gauss-Legendre about (ou, ov), each ray's interval cut at the features and graded towards the focus (the
// second is the rule's own area: the mean it gives of a constant is that constant to round-off).
struct Integral {
  double of_f = 0.0, area = 0.0;
};
template <typename F>
Integral polar_about_corner(double ou, double ov, double cu, double cv, const RadialFeatures& at, const F& f) {
  const double X = std::abs(cu - ou), Y = std::abs(cv - ov);
  if (!(X > 0.0) || !(Y > 0.0)) return {};
  const double su = cu > ou ? 1.0 : -1.0, sv = cv > ov ? 1.0 : -1.0;
  const double split = std::atan2(Y, X);
  Integral total;
  for (int half = 0; half < 2; ++half) {
    const double th0 = half == 0 ? 0.0 : split, th1 = half == 0 ? split : 0.5 * std::numbers::pi;
    for (std::size_t m = 0; m < gl_x.size(); ++m) {
      const double th = th0 + (th1 - th0) * gl_x[m];
      const double c = std::cos(th), s = std::sin(th);
      const double r_max = half == 0 ? X / c : Y / s;
      auto piece = [&](double r0, double r1) {
        Integral sum;
        for (std::size_t q = 0; q < gl_x.size(); ++q) {
          const double r = r0 + (r1 - r0) * gl_x[q];
          sum.of_f += (r1 - r0) * gl_w[q] * r * f(ou + su * r * c, ov + sv * r * s);
          sum.area += (r1 - r0) * gl_w[q] * r;
        }
        return sum;
      };
      auto plus = [](Integral x, const Integral& y) {
        x.of_f += y.of_f;
        x.area += y.area;
        return x;
      };
      // [r0, r1] graded towards its end `towards` (r0 or r1) in pieces shrinking four-fold.
      auto graded = [&](double r0, double r1, bool towards_r0) {
        Integral sum;
        double lo = r0, hi = r1;
        for (int level = 0; level < 40 && hi - lo > 4.0 * at.floor_m; ++level) {
          const double cut = towards_r0 ? lo + 0.25 * (hi - lo) : hi - 0.25 * (hi - lo);
          sum = plus(sum, towards_r0 ? piece(cut, hi) : piece(lo, cut));
          (towards_r0 ? hi : lo) = cut;
        }
        return plus(sum, piece(lo, hi));
      };
      // The ray's cuts: 0, the focus and the break where they lie on it, r_max.
      std::array<double, 4> cuts{0.0, r_max, r_max, r_max};
      std::size_t n = 1;
      for (const double x : {at.focus_m, at.break_m})
        if (x > 0.0 && x < r_max) cuts[n++] = x;
      if (n == 3 && cuts[1] > cuts[2]) std::swap(cuts[1], cuts[2]);
      cuts[n++] = r_max;
      Integral radial;
      for (std::size_t k = 0; k + 1 < n; ++k) {
        const double r0 = cuts[k], r1 = cuts[k + 1];
        if (!(r1 > r0)) continue;
        const bool focus_lo = r0 == at.focus_m || (r0 == 0.0 && at.focus_m <= 0.0);
        const bool focus_hi = r1 == at.focus_m;
        if (focus_lo && focus_hi) {
          const double mid = 0.5 * (r0 + r1);
          radial = plus(radial, plus(graded(r0, mid, true), graded(mid, r1, false)));
        } else if (focus_lo || focus_hi) {
          radial = plus(radial, graded(r0, r1, focus_lo));
        } else {
          radial = plus(radial, piece(r0, r1));
        }
      }
      total.of_f += (th1 - th0) * gl_w[m] * radial.of_f;
      total.area += (th1 - th0) * gl_w[m] * radial.area;
    }
  }
  return total;
}

}  // namespace

double film_gas_length_m(const FilmFace& face, const FilmPair& pair, double u_m, double v_m) {
  const int a = face.axis, a1 = (a + 1) % 3, a2 = (a + 2) % 3;
  const double length = face.hi_m[a] - face.lo_m[a];
  const SolidSphere& lo = pair.lower;
  const SolidSphere& hi = pair.upper;
  // Inside the box or not: the face is its column's one crossing from the lower sphere's cells to the upper
  // one's, so it carries the film of its whole cross-section wherever along the axis the gap lies (the solids
  // beside it are nearly isothermal where a film matters).
  const LineEnds ends = line_ends(face, pair, u_m, v_m);
  if (!ends.hit) return length;
  const double exit_lo = ends.exit_lower_m, entry_hi = ends.entry_upper_m;
  if (pair.excluded_radius_m > 0.0) {
    // Where the line crosses the gap (or the lens), its distance from the line of centres.
    Vec3 x{};
    x[a] = 0.5 * (exit_lo + entry_hi);
    x[a1] = u_m;
    x[a2] = v_m;
    Vec3 axis_dir{}, w{};
    double d2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      axis_dir[k] = hi.centre_m[k] - lo.centre_m[k];
      d2 += sq(axis_dir[k]);
      w[k] = x[k] - lo.centre_m[k];
    }
    const double along = (w[0] * axis_dir[0] + w[1] * axis_dir[1] + w[2] * axis_dir[2]) / std::sqrt(d2);
    const double off2 = sq(w[0]) + sq(w[1]) + sq(w[2]) - sq(along);
    if (off2 < sq(pair.excluded_radius_m)) return -1.0;
  }
  return std::abs(entry_hi - exit_lo);
}

CentreLine split_centre_line(const FilmFace& face, const FilmPair& pair, double resistance_m2K_per_W,
                             double k_gas_W_per_mK) {
  const int a = face.axis, a1 = (a + 1) % 3, a2 = (a + 2) % 3;
  const double t0 = face.lo_m[a], t1 = face.hi_m[a];
  const SolidSphere& lo = pair.lower;
  const SolidSphere& hi = pair.upper;
  const LineEnds ends =
      line_ends(face, pair, 0.5 * (face.lo_m[a1] + face.hi_m[a1]), 0.5 * (face.lo_m[a2] + face.hi_m[a2]));
  // The lower solid up to the gap (or the lens), the upper one beyond it.
  const double solid_lo = std::clamp(std::min(ends.exit_lower_m, ends.entry_upper_m), t0, t1) - t0;
  const double solid_hi = t1 - std::clamp(std::max(ends.exit_lower_m, ends.entry_upper_m), t0, t1);
  CentreLine out;
  out.solid_m2K_per_W = solid_lo / lo.conductivity_W_per_mK + solid_hi / hi.conductivity_W_per_mK;
  out.solid_length_m = solid_lo + solid_hi;
  const double gas = (t1 - t0) - out.solid_length_m;
  out.jumps_m2K_per_W = std::max(0.0, resistance_m2K_per_W - out.solid_m2K_per_W - gas / k_gas_W_per_mK);
  return out;
}

double film_line_resistance_m2K_per_W(const FilmFace& face, const FilmPair& pair, const CentreLine& centre,
                                      double k_gas_W_per_mK, double u_m, double v_m) {
  const double length = face.hi_m[face.axis] - face.lo_m[face.axis];
  const double gas = film_gas_length_m(face, pair, u_m, v_m);
  if (gas < 0.0) return std::numeric_limits<double>::infinity();
  const double g = std::min(gas, length);
  const double solid =
      centre.solid_length_m > 0.0 ? centre.solid_m2K_per_W * (length - g) / centre.solid_length_m : 0.0;
  return solid + g / k_gas_W_per_mK + centre.jumps_m2K_per_W;
}

double film_face_conductivity_W_per_mK(const FilmFace& face, const FilmPair& pair, const CentreLine& centre,
                                       double k_gas_W_per_mK) {
  const int a = face.axis, a1 = (a + 1) % 3, a2 = (a + 2) % 3;
  const double length = face.hi_m[a] - face.lo_m[a];
  const double u0 = face.lo_m[a1], u1 = face.hi_m[a1], v0 = face.lo_m[a2], v1 = face.hi_m[a2];
  auto f = [&](double u, double v) {
    return length / film_line_resistance_m2K_per_W(face, pair, centre, k_gas_W_per_mK, u, v);
  };
  const double fixed_m2K_per_W = centre.solid_m2K_per_W + centre.jumps_m2K_per_W;
  // The thinnest gap lies about the two spheres' contact point (on their radical plane).
  const SolidSphere& lo = pair.lower;
  const SolidSphere& hi = pair.upper;
  Vec3 dir{};
  double d2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    dir[k] = hi.centre_m[k] - lo.centre_m[k];
    d2 += sq(dir[k]);
  }
  const double d = std::sqrt(d2);
  const double x = radical_plane_distance_m(d, lo.radius_m, hi.radius_m);
  const double pu = lo.centre_m[a1] + dir[a1] * x / d, pv = lo.centre_m[a2] + dir[a2] * x / d;
  const double ou = std::clamp(pu, u0, u1), ov = std::clamp(pv, v0, v1);
  const double offset = std::hypot(pu - ou, pv - ov);
  const double width = std::max(u1 - u0, v1 - v0);
  if (offset > 2.0 * width) {
    double sum = 0.0;
    for (std::size_t i = 0; i < gl_x.size(); ++i)
      for (std::size_t j = 0; j < gl_x.size(); ++j)
        sum += gl_w[i] * gl_w[j] * f(u0 + (u1 - u0) * gl_x[i], v0 + (v1 - v0) * gl_x[j]);
    return sum;
  }
  // The film's own width about its thinnest point, where gap / k_g reaches the fixed resistance: the gap rising
  // as rho^2 / (2 R_eff) about a point, or as (rho - b) b / R_eff about an overlapping pair's overlap circle b.
  const double r_eff = lo.radius_m * hi.radius_m / (lo.radius_m + hi.radius_m);
  const double overlap_circle = lo.radius_m + hi.radius_m > d ? std::sqrt(std::max(0.0, sq(lo.radius_m) - x * x)) : 0.0;
  RadialFeatures at;
  if (overlap_circle > 0.0) {
    at.focus_m = overlap_circle - offset;
    at.floor_m = 0.25 * std::max(r_eff * k_gas_W_per_mK * fixed_m2K_per_W / overlap_circle, 1e-6 * width);
  } else {
    const double gas_there = std::max(0.0, film_gas_length_m(face, pair, ou, ov));
    const double film_width = std::sqrt(2.0 * r_eff * (gas_there + k_gas_W_per_mK * fixed_m2K_per_W));
    at.floor_m = 0.25 * std::max({film_width, offset, 1e-6 * width});
  }
  at.break_m = pair.excluded_radius_m > 0.0 ? pair.excluded_radius_m - offset : -1.0;
  double of_f = 0.0, rule_area = 0.0;
  for (const double cu : {u0, u1})
    for (const double cv : {v0, v1}) {
      const Integral part = polar_about_corner(ou, ov, cu, cv, at, f);
      of_f += part.of_f;
      rule_area += part.area;
    }
  return of_f / rule_area;
}

}  // namespace tpdnet::resolve
