// Sub-grid contact necks as links between the spheres' cells (see neck_link.hpp).
#include "resolve/neck_link.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "base/format.hpp"
#include "resolve/contact_disc.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/base/spatial_index.hpp"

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

// lattice_source_rise_K_per_W by cell widths and conductivity, remembered (one thread's: a bed's cells are
// of one size and its spheres of few materials, and each rise is a thousand Bessel functions).
class RiseMemo {
 public:
  double operator()(const Vec3& widths_m, double k_W_per_mK) {
    for (const Entry& e : entries_)
      if (e.widths_m == widths_m && e.k == k_W_per_mK) return e.rise;
    const double rise = lattice_source_rise_K_per_W(widths_m, k_W_per_mK);
    if (entries_.size() < 64) entries_.push_back({widths_m, k_W_per_mK, rise});
    return rise;
  }

 private:
  struct Entry {
    Vec3 widths_m;
    double k, rise;
  };
  std::vector<Entry> entries_;
};

// The cell a depth of about `cells_deep` cells under the contact point p on sphere s's side (direction -u
// into the sphere), with the grid's own rise about it; false if that cell is not inside the sphere.
bool link_end(const Geometry& g, const Grid& grid, const SolidSphere& s, const Vec3& p, const Vec3& into,
              double cells_deep, RiseMemo& rise, LinkEnd& end) {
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
  end.rise_K_per_W = rise(w, k) + 1.0 / (8.0 * std::numbers::pi * k * depth);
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

namespace {

// A pair that gets a link: a linked neck (isothermal within neck_radius_m) or, in a gas, a narrow gap.
struct Candidate {
  std::int32_t i = 0, j = 0;
  double neck_radius_m = 0.0;
};

// The pairs of spheres apart by less than max_gap_m (not overlapping), each once (i < j), sorted.
std::vector<Candidate> narrow_gaps(const Geometry& g, double max_gap_m) {
  std::vector<Candidate> out;
  if (g.spheres.size() < 2) return out;
  double r_max = 0.0;
  std::vector<Point3> centres;
  centres.reserve(g.spheres.size());
  for (const auto& s : g.spheres) {
    r_max = std::max(r_max, s.radius_m);
    centres.push_back(s.centre_m);
  }
  const CellGrid cells(centres, 2.0 * r_max + max_gap_m);  // images are spheres of their own: no periodic axes
  cells.for_each_candidate_pair([&](int i, int j) {
    const SolidSphere& a = g.spheres[static_cast<std::size_t>(i)];
    const SolidSphere& b = g.spheres[static_cast<std::size_t>(j)];
    double d2 = 0.0;
    for (int m = 0; m < 3; ++m) d2 += sq(b.centre_m[m] - a.centre_m[m]);
    const double gap = std::sqrt(d2) - a.radius_m - b.radius_m;
    if (gap > 0.0 && gap < max_gap_m) out.push_back({i, j, 0.0});
  });
  std::sort(out.begin(), out.end(),
            [](const Candidate& x, const Candidate& y) { return x.i != y.i ? x.i < y.i : x.j < y.j; });
  return out;
}

// The gas's length along the pair's line of centres at a distance rho from it (the lens's thickness inside
// an overlap).
double gap_along_centres_m(const SolidSphere& a, const SolidSphere& b, double d_m, double rho_m) {
  const double rho2 = rho_m * rho_m;
  return std::abs(d_m - std::sqrt(std::max(0.0, sq(a.radius_m) - rho2)) -
                  std::sqrt(std::max(0.0, sq(b.radius_m) - rho2)));
}

// 8-point Gauss-Legendre on [-1, 1] (the positive half).
constexpr std::array<double, 4> gl8_x{0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
constexpr std::array<double, 4> gl8_w{0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

}  // namespace

ContactLinks contact_links(const Geometry& g, const Grid& grid, const FilmCoreOptions& films) {
  ContactLinks out;
  const bool periodic = g.fixed_by == FixedBy::periodic;
  const bool gas = films.enabled && !g.vacuum && g.fluid_conductivity_W_per_mK > 0.0;
  // The disc's model, two half-spaces joined over it under a plane that conducts little beyond it, needs solids
  // that conduct better than the gas (measured on a nearly touching sc lattice in air: the links halve the faces'
  // error or better from k_s/k_g = 3 up; at k_s = k_g the faces' lines are exact and a link is not).
  auto films_link = [&](const SolidSphere& a, const SolidSphere& b) {
    return gas && 2.0 / (1.0 / a.conductivity_W_per_mK + 1.0 / b.conductivity_W_per_mK) >=
                      films.min_solid_over_gas * g.fluid_conductivity_W_per_mK;
  };
  const double k_gas = g.fluid_conductivity_W_per_mK, jumps_m = 2.0 * g.wall_jump_m;
  std::vector<Candidate> candidates;
  for (const SolidNeck& nk : g.necks)
    if (nk.linked && nk.radius_m > 0.0)
      candidates.push_back({nk.sphere_i, nk.sphere_j, nk.radius_m});
    else if (gas && !(nk.radius_m > 0.0))  // an overlap whose lens is all fluid (no neck: --omit-necks)
      candidates.push_back({nk.sphere_i, nk.sphere_j, 0.0});
  if (gas) {
    // A pair with a neck of its own (linked or resolved) is not a gap.
    std::vector<LinkedDisc> necked;
    for (const SolidNeck& nk : g.necks)
      necked.push_back({std::min(nk.sphere_i, nk.sphere_j), std::max(nk.sphere_i, nk.sphere_j), 0.0});
    std::sort(necked.begin(), necked.end());
    for (const Candidate& c : narrow_gaps(g, films.film_gap_cells * grid.max_width()))
      if (!std::binary_search(necked.begin(), necked.end(), LinkedDisc{c.i, c.j, 0.0})) candidates.push_back(c);
  }
  struct Made {
    bool link = false, film = false;
    NeckLink value;
    double disc_radius_m = 0.0;
  };
  std::vector<Made> made(candidates.size());
  std::vector<std::string> failures(candidates.size());
#pragma omp parallel
  {
    RiseMemo rise;
#pragma omp for schedule(dynamic, 16)
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      const Candidate& cand = candidates[c];
      const SolidSphere& a = g.spheres[static_cast<std::size_t>(cand.i)];
      const SolidSphere& b = g.spheres[static_cast<std::size_t>(cand.j)];
      double d = 0.0;
      for (int k = 0; k < 3; ++k) d += sq(b.centre_m[k] - a.centre_m[k]);
      d = std::sqrt(d);
      Vec3 u{};
      for (int k = 0; k < 3; ++k) u[k] = (b.centre_m[k] - a.centre_m[k]) / d;
      const double split = radical_plane_distance_m(d, a.radius_m, b.radius_m);
      const Vec3 p = contact_point_m(g, SolidNeck{cand.i, cand.j, cand.neck_radius_m, true});
      // The disc: the neck, and in a gas its film out to film_core_cells of the cells at the contact.
      Vec3 in_cell = p;
      periodic_box(g).wrap(in_cell);
      double h = 0.0;
      for (int k = 0; k < 3; ++k) h = std::max(h, grid.width(k, cell_along(grid, k, in_cell[k])));
      const double gap0 = d - a.radius_m - b.radius_m;
      const bool film = films_link(a, b);
      if (cand.neck_radius_m <= 0.0 && (!film || gap0 >= films.film_gap_cells * h)) continue;  // the faces carry it
      double isothermal = cand.neck_radius_m;
      const double overlap_circle_m = gap0 < 0.0 ? std::sqrt(std::max(0.0, sq(a.radius_m) - split * split)) : 0.0;
      if (film && !g.cut_overlap_lenses)  // a solid lens out to the overlap circle
        isothermal = std::max(isothermal, overlap_circle_m);
      // The film's rim: film_core_cells of a cell beyond the neck, the fluid lens's rim (where the film is
      // thinnest) or the gap's axis, at most half a cell.
      const double thinnest = std::max(isothermal, g.cut_overlap_lenses ? overlap_circle_m : 0.0);
      const double outer = film ? std::max(isothermal, std::min({thinnest + films.film_core_cells * h, 0.5 * h,
                                                                 0.3 * std::min(a.radius_m, b.radius_m)}))
                                : isothermal;
      if (!(outer > 0.0)) continue;
      made[c].disc_radius_m = outer;
      made[c].film = outer > isothermal;
      bool inside = true;  // each contact once: where its point lies in the domain ([lo, hi) of a periodic cell)
      for (int k = 0; k < 3; ++k)
        inside = inside && p[k] >= g.domain.lo[k] && (periodic ? p[k] < g.domain.hi[k] : p[k] <= g.domain.hi[k]);
      if (!inside) continue;
      const double kappa = 1.0 / a.conductivity_W_per_mK + 1.0 / b.conductivity_W_per_mK;
      ContactDisc disc;  // all isothermal (a neck alone): (1/k_i + 1/k_j) / (4 a), the closed form
      disc.isothermal_m = isothermal;
      disc.outer_m = outer;
      disc.k_i_W_per_mK = a.conductivity_W_per_mK;
      disc.k_j_W_per_mK = b.conductivity_W_per_mK;
      if (made[c].film) {
        const double curvature_radius = a.radius_m * b.radius_m / (a.radius_m + b.radius_m);
        disc.core_m = std::max(isothermal, std::sqrt(2.0 * curvature_radius * (std::max(gap0, 0.0) + jumps_m)));
        disc.focus_m = overlap_circle_m;  // a cut lens thins to nothing there
        // The ring's film, pi times the integral over rho^2 of k_g / (gap + 2 g).
        disc.ring_conductance_W_per_K = [&](double r1, double r2) {
          const double lo2 = r1 * r1, hi2 = r2 * r2, mid = 0.5 * (lo2 + hi2), half = 0.5 * (hi2 - lo2);
          double sum = 0.0;
          for (std::size_t m = 0; m < gl8_x.size(); ++m)
            for (const double sign : {-1.0, 1.0})
              sum +=
                  gl8_w[m] * k_gas / (gap_along_centres_m(a, b, d, std::sqrt(mid + sign * half * gl8_x[m])) + jumps_m);
          return std::numbers::pi * half * sum;
        };
      }
      const double disc_resistance = contact_disc_resistance_K_per_W(disc, 32);
      const Vec3 into_i{-u[0], -u[1], -u[2]};
      LinkEnd ei, ej;
      bool found = false;
      for (const double deep : {2.0, 3.0, 1.5})
        if (link_end(g, grid, a, p, into_i, deep, rise, ei) && link_end(g, grid, b, p, u, deep, rise, ej)) {
          found = true;
          break;
        }
      if (!found) {
        failures[c] = "the contact at (" + detail::format_number(p[0], "%.4g") + ", " +
                      detail::format_number(p[1], "%.4g") + ", " + detail::format_number(p[2], "%.4g") +
                      ") m has no cell two cells deep in both spheres for its link: raise cells_per_diameter";
        continue;
      }
      // The sphere's curvature: an insulated sphere's Neumann function about a point of its surface holds
      // (1 / (4 pi k R)) ln(1 / rho) beside the half-space's 1 / (2 pi k rho), so each side adds that log from
      // the link end's depth (which the grid resolves) down to the disc's radius (an isothermal disc's of the
      // same resistance, between the neck and the film's rim).
      const double flux_radius = std::clamp(kappa / (4.0 * disc_resistance), std::max(isothermal, 1e-300), outer);
      auto curvature = [&](const SolidSphere& s, double depth) {
        return std::log(std::max(depth / flux_radius, 1.0)) /
               (4.0 * std::numbers::pi * s.conductivity_W_per_mK * s.radius_m);
      };
      const double constriction = disc_resistance + curvature(a, ei.depth_m) + curvature(b, ej.depth_m);
      const double resistance = constriction - ei.rise_K_per_W - ej.rise_K_per_W;
      if (!(resistance > 0.25 * constriction)) {
        failures[c] = "the contact of radius " + detail::format_number(flux_radius, "%.3g") +
                      " m is too wide for a link on cells of this size (the grid itself carries most of its "
                      "constriction): resolve it (a finer grid) or lower link_below_cells";
        continue;
      }
      NeckLink& link = made[c].value;
      link.cell_i = ei.cell;
      link.cell_j = ej.cell;
      link.conductance_W_per_K = 1.0 / resistance;
      link.axis_i_m = ei.centre_m[static_cast<std::size_t>(g.axis)];
      link.axis_j_m = ej.centre_m[static_cast<std::size_t>(g.axis)];
      link.periods_i = ei.periods_along_axis;
      link.periods_j = ej.periods_along_axis;
      made[c].link = true;
    }
  }
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    if (!failures[c].empty()) throw Error("resolve: necks", failures[c]);
    if (made[c].disc_radius_m > 0.0)
      out.discs.push_back({std::min(candidates[c].i, candidates[c].j), std::max(candidates[c].i, candidates[c].j),
                           made[c].disc_radius_m});
    if (!made[c].link) continue;
    out.links.push_back(made[c].value);
    ++(candidates[c].neck_radius_m > 0.0 ? out.neck_links : out.film_core_links);
  }
  std::sort(out.discs.begin(), out.discs.end());
  return out;
}

}  // namespace tpdnet::resolve
