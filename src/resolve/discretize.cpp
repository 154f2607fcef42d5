// The resolved solve's grid and face conductances (see discretize.hpp): cells are labelled by the one
// phase they hold (or as mixed), faces between two cells of one phase take its k directly, and the
// rest are sampled on lines along the face normal through the phase function of the spheres and necks
// near the face.
#include "resolve/discretize.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "resolve/film_face.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet::resolve {

namespace {

constexpr std::int32_t fluid_label = -1;
constexpr std::int32_t mixed_label = -2;
constexpr std::int32_t shell_label = -3;

double sq(double x) { return x * x; }

// Squared distances from a point to the nearest and the farthest point of the box [lo, hi].
struct BoxDistances2 {
  double nearest = 0.0, farthest = 0.0;
};
BoxDistances2 box_distances2(const Vec3& c, const Vec3& lo, const Vec3& hi) {
  BoxDistances2 out;
  for (int d = 0; d < 3; ++d) {
    const double dn = c[d] < lo[d] ? lo[d] - c[d] : c[d] > hi[d] ? c[d] - hi[d] : 0.0;
    const double df = std::max(std::abs(c[d] - lo[d]), std::abs(c[d] - hi[d]));
    out.nearest += dn * dn;
    out.farthest += df * df;
  }
  return out;
}

// A neck as the phase function tests it.
struct NeckShape {
  Vec3 start_m;     // sphere i's centre
  Vec3 unit;        // towards sphere j's centre
  double length_m;  // centre distance
  double radius2;   // contact radius squared
  double split_m;   // the radical plane's distance from sphere i's centre
  double k_i, k_j;  // the two halves' conductivities
  Box box;          // encloses the part outside both spheres
};

// A point where a segment along an axis is cut, and the axis's component |n_a| of the unit normal of the
// solid surface it crosses there (0: not a surface, a radical or split plane, an end).
struct Break {
  double t = 0.0;
  double normal_along_axis = 0.0;
  bool operator<(const Break& o) const { return t < o.t; }
};

// The phase at a point: its conductivity, the sphere holding it (-1: none) and whether it is solid.
struct Phase {
  double k = 0.0;
  std::int32_t sphere = -1;
  bool solid = false;
};

// What a segment along axis a that crosses a solid-gas surface adds to its resistance times area, in units of
// the surface's g / k_g: the jump g q_n / k_g over the flux q_a the face carries. Where the flux crosses the
// surface along its normal, as it does where k_s >> k_g (a nearly isothermal solid) and in the concentric
// spheres, q_n / q_a = 1 / |n_a|. Where the flux is not normal it is less: for a sphere in a gradient along the
// axis (Maxwell's field inside, uniform), q_n / q_a = n_a / (n_a^2 + beta (1 - n_a^2)) with beta = k_g / k_s,
// for segments along the mean gradient; that is 1 / n_a at beta -> 0 and n_a at k_s = k_f, where the first-
// order change of k_eff, -(solid fraction) g / r for any arrangement of spheres of radius r, is the exact
// energy of the uniform field (the 1 / n_a weight gives 3 times it). Segments across the mean gradient carry
// little flux at a surface; they keep 1 / n_a. A segment that grazes a sphere (|n_a| below about one over the
// cells per diameter) is nearly blocked by it at beta -> 0, a first-order error at the surface.
double jump_weight(double n_along_axis, double beta, bool along_mean_gradient) {
  const double n = n_along_axis;
  if (!along_mean_gradient) return 1.0 / n;
  return n / (n * n + beta * (1.0 - n * n));
}

// Spheres (and the necks on them) by bucket, for the objects near a box.
class Locator {
 public:
  Locator(const Geometry& g) : g_(g) {
    double r_max = 0.0;
    for (const auto& s : g.spheres) r_max = std::max(r_max, s.radius_m);
    edge_ = std::max(2.0 * r_max, 1e-300);
    lo_ = g.domain.lo;
    for (int d = 0; d < 3; ++d)
      n_[d] = std::max(1, static_cast<int>(std::ceil((g.domain.hi[d] - g.domain.lo[d]) / edge_)));
    std::vector<std::vector<std::int32_t>> lists(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2]);
    for (std::size_t s = 0; s < g.spheres.size(); ++s) {
      const auto& sp = g.spheres[s];
      std::array<int, 3> a{}, b{};
      bucket_range(sub(sp.centre_m, sp.radius_m), add(sp.centre_m, sp.radius_m), a, b);
      for (int k = a[2]; k <= b[2]; ++k)
        for (int j = a[1]; j <= b[1]; ++j)
          for (int i = a[0]; i <= b[0]; ++i) lists[bucket(i, j, k)].push_back(static_cast<std::int32_t>(s));
    }
    start_.assign(lists.size() + 1, 0);
    for (std::size_t c = 0; c < lists.size(); ++c) start_[c + 1] = start_[c] + lists[c].size();
    items_.reserve(start_.back());
    for (const auto& l : lists) items_.insert(items_.end(), l.begin(), l.end());

    necks_.reserve(g.necks.size());
    std::vector<std::vector<std::int32_t>> by_sphere(g.spheres.size());
    for (std::size_t n = 0; n < g.necks.size(); ++n) {
      const SolidNeck& nk = g.necks[n];
      const SolidSphere& a = g.spheres[static_cast<std::size_t>(nk.sphere_i)];
      const SolidSphere& b = g.spheres[static_cast<std::size_t>(nk.sphere_j)];
      NeckShape s;
      s.start_m = a.centre_m;
      double d = 0.0;
      for (int k = 0; k < 3; ++k) d += sq(b.centre_m[k] - a.centre_m[k]);
      d = std::sqrt(d);
      s.length_m = d;
      for (int k = 0; k < 3; ++k) s.unit[k] = (b.centre_m[k] - a.centre_m[k]) / d;
      s.radius2 = nk.linked ? 0.0 : sq(nk.radius_m);  // a linked neck is no solid: its link carries it
      s.split_m = radical_plane_distance_m(d, a.radius_m, b.radius_m);
      s.k_i = a.conductivity_W_per_mK;
      s.k_j = b.conductivity_W_per_mK;
      // Outside both spheres the cylinder spans t in [sqrt(r_i^2 - a^2), d - sqrt(r_j^2 - a^2)].
      const double t0 = std::sqrt(std::max(0.0, sq(a.radius_m) - s.radius2));
      const double t1 = d - std::sqrt(std::max(0.0, sq(b.radius_m) - s.radius2));
      // Overlapping spheres: the lens reaches out to the overlap circle (a cut lens is fluid there).
      const double x = s.split_m;
      const double lateral = std::max(nk.radius_m, std::sqrt(std::max(0.0, sq(a.radius_m) - x * x)));
      for (int k = 0; k < 3; ++k) {
        const double p0 = a.centre_m[k] + s.unit[k] * std::min({t0, t1, d - b.radius_m}),
                     p1 = a.centre_m[k] + s.unit[k] * std::max({t0, t1, a.radius_m});
        s.box.lo[k] = std::min(p0, p1) - lateral;
        s.box.hi[k] = std::max(p0, p1) + lateral;
      }
      by_sphere[static_cast<std::size_t>(nk.sphere_i)].push_back(static_cast<std::int32_t>(n));
      by_sphere[static_cast<std::size_t>(nk.sphere_j)].push_back(static_cast<std::int32_t>(n));
      necks_.push_back(s);
    }
    neck_start_.assign(g.spheres.size() + 1, 0);
    for (std::size_t s = 0; s < by_sphere.size(); ++s) neck_start_[s + 1] = neck_start_[s] + by_sphere[s].size();
    for (const auto& l : by_sphere) neck_items_.insert(neck_items_.end(), l.begin(), l.end());
  }

  // The spheres whose bounding box meets [lo, hi], and the necks on them whose box meets it (sorted, unique).
  void near(const Vec3& lo, const Vec3& hi, std::vector<std::int32_t>& spheres,
            std::vector<std::int32_t>& necks) const {
    spheres.clear();
    necks.clear();
    std::array<int, 3> a{}, b{};
    bucket_range(lo, hi, a, b);
    for (int k = a[2]; k <= b[2]; ++k)
      for (int j = a[1]; j <= b[1]; ++j)
        for (int i = a[0]; i <= b[0]; ++i) {
          const std::size_t c = bucket(i, j, k);
          for (std::size_t m = start_[c]; m < start_[c + 1]; ++m) {
            const auto& s = g_.spheres[static_cast<std::size_t>(items_[m])];
            bool meets = true;
            for (int d = 0; d < 3 && meets; ++d)
              meets = s.centre_m[d] + s.radius_m >= lo[d] && s.centre_m[d] - s.radius_m <= hi[d];
            if (meets) spheres.push_back(items_[m]);
          }
        }
    std::sort(spheres.begin(), spheres.end());
    spheres.erase(std::unique(spheres.begin(), spheres.end()), spheres.end());
    for (const std::int32_t s : spheres)
      for (std::size_t m = neck_start_[static_cast<std::size_t>(s)]; m < neck_start_[static_cast<std::size_t>(s) + 1];
           ++m) {
        const Box& nb = necks_[static_cast<std::size_t>(neck_items_[m])].box;
        bool meets = true;
        for (int d = 0; d < 3 && meets; ++d) meets = nb.hi[d] >= lo[d] && nb.lo[d] <= hi[d];
        if (meets) necks.push_back(neck_items_[m]);
      }
    std::sort(necks.begin(), necks.end());
    necks.erase(std::unique(necks.begin(), necks.end()), necks.end());
  }

  // The phase at p among the listed objects (and the shell, which holds everything beyond its radius).
  Phase phase_at(const Vec3& p, const std::vector<std::int32_t>& spheres,
                 const std::vector<std::int32_t>& necks) const {
    const SolidShell& shell = g_.shell;
    if (shell.radius_m > 0.0 &&
        sq(p[0] - shell.centre_m[0]) + sq(p[1] - shell.centre_m[1]) + sq(p[2] - shell.centre_m[2]) > sq(shell.radius_m))
      return {shell.conductivity_W_per_mK, -1, true};
    std::int32_t sphere = -1;
    std::int32_t second = -1;
    double best_power = 0.0, second_power = 0.0;
    for (const std::int32_t s : spheres) {
      const auto& sp = g_.spheres[static_cast<std::size_t>(s)];
      const double power =
          sq(p[0] - sp.centre_m[0]) + sq(p[1] - sp.centre_m[1]) + sq(p[2] - sp.centre_m[2]) - sq(sp.radius_m);
      if (power < best_power) {  // inside; of two overlapping spheres, the one whose radical side holds p
        second_power = best_power, second = sphere;
        best_power = power;
        sphere = s;
      } else if (power < second_power) {
        second_power = power, second = s;
      }
    }
    if (sphere >= 0 && second >= 0 && g_.cut_overlap_lenses) {
      // Inside two spheres: in the lens of their overlap, solid only within their contact radius.
      for (const std::int32_t n : necks) {
        const SolidNeck& pair = g_.necks[static_cast<std::size_t>(n)];
        if (!((pair.sphere_i == sphere && pair.sphere_j == second) ||
              (pair.sphere_i == second && pair.sphere_j == sphere)))
          continue;
        const NeckShape& nk = necks_[static_cast<std::size_t>(n)];
        const Vec3 v{p[0] - nk.start_m[0], p[1] - nk.start_m[1], p[2] - nk.start_m[2]};
        const double t = v[0] * nk.unit[0] + v[1] * nk.unit[1] + v[2] * nk.unit[2];
        if (v[0] * v[0] + v[1] * v[1] + v[2] * v[2] - t * t > nk.radius2)
          return {g_.fluid_conductivity_W_per_mK, -1, false};
        break;
      }
    }
    if (sphere >= 0) return {g_.spheres[static_cast<std::size_t>(sphere)].conductivity_W_per_mK, sphere, true};
    for (const std::int32_t n : necks) {
      const NeckShape& s = necks_[static_cast<std::size_t>(n)];
      const Vec3 v{p[0] - s.start_m[0], p[1] - s.start_m[1], p[2] - s.start_m[2]};
      const double t = v[0] * s.unit[0] + v[1] * s.unit[1] + v[2] * s.unit[2];
      if (t <= 0.0 || t >= s.length_m) continue;
      const double rho2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2] - t * t;
      if (rho2 < s.radius2) return {t < s.split_m ? s.k_i : s.k_j, -1, true};
    }
    return {g_.fluid_conductivity_W_per_mK, -1, false};
  }

  // The resistance times area (m^2 K/W per unit area, i.e. the integral of 1/k) of the segment
  // p + t e_axis, t in [t0, t1], through the listed objects, exactly: the segment is cut where it enters
  // or leaves a sphere, a neck or the shell and where it crosses a radical plane or a neck's split plane,
  // and each piece takes the phase at its midpoint. Infinite where a piece is vacuum.
  //
  // With a temperature jump (wall_jump_m > 0) each crossing between solid and gas adds g / k_g times
  // jump_weight (see there).
  double line_resistance(Vec3 p, int axis, double t0, double t1, const std::vector<std::int32_t>& spheres,
                         const std::vector<std::int32_t>& necks, std::vector<Break>& breaks) const {
    breaks.clear();
    breaks.push_back({t0, 0.0});
    breaks.push_back({t1, 0.0});
    auto add = [&](double t, double normal_along_axis = 0.0) {
      if (t > t0 && t < t1) breaks.push_back({t, normal_along_axis});
    };
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    for (std::size_t m = 0; m < spheres.size(); ++m) {
      const auto& sp = g_.spheres[static_cast<std::size_t>(spheres[m])];
      const double rho2 = sq(p[a1] - sp.centre_m[a1]) + sq(p[a2] - sp.centre_m[a2]);
      const double r2 = sq(sp.radius_m);
      if (rho2 >= r2) continue;
      const double half = std::sqrt(r2 - rho2);
      add(sp.centre_m[axis] - half, half / sp.radius_m);
      add(sp.centre_m[axis] + half, half / sp.radius_m);
      // Radical planes with the other spheres, |x - c_a|^2 - r_a^2 = |x - c_b|^2 - r_b^2, linear in t:
      // 2 t (c_b - c_a)_axis = r_a^2 - r_b^2 - sum_(d != axis) 2 p_d (c_b - c_a)_d + sum_d (c_b,d^2 - c_a,d^2).
      for (std::size_t q = m + 1; q < spheres.size(); ++q) {
        const auto& other = g_.spheres[static_cast<std::size_t>(spheres[q])];
        const double slope = 2.0 * (other.centre_m[axis] - sp.centre_m[axis]);
        if (slope == 0.0) continue;
        double numerator = r2 - sq(other.radius_m);
        for (int d = 0; d < 3; ++d) {
          if (d != axis) numerator -= 2.0 * p[d] * (other.centre_m[d] - sp.centre_m[d]);
          numerator += sq(other.centre_m[d]) - sq(sp.centre_m[d]);
        }
        add(numerator / slope);
      }
    }
    for (const std::int32_t n : necks) {
      const NeckShape& nk = necks_[static_cast<std::size_t>(n)];
      Vec3 w0{p[0] - nk.start_m[0], p[1] - nk.start_m[1], p[2] - nk.start_m[2]};
      w0[axis] = t0 - nk.start_m[axis];
      const double w0u = w0[0] * nk.unit[0] + w0[1] * nk.unit[1] + w0[2] * nk.unit[2];
      const double eu = nk.unit[axis];
      Vec3 A{}, B{};
      for (int d = 0; d < 3; ++d) {
        A[d] = w0[d] - w0u * nk.unit[d];
        B[d] = (d == axis ? 1.0 : 0.0) - eu * nk.unit[d];
      }
      // |A + s B|^2 = a^2, s = t - t0
      const double qa = B[0] * B[0] + B[1] * B[1] + B[2] * B[2];
      const double qb = 2.0 * (A[0] * B[0] + A[1] * B[1] + A[2] * B[2]);
      const double qc = A[0] * A[0] + A[1] * A[1] + A[2] * A[2] - nk.radius2;
      if (qa > 0.0) {
        const double disc = qb * qb - 4.0 * qa * qc;
        if (disc > 0.0) {
          const double root = std::sqrt(disc), radius = std::sqrt(nk.radius2);
          for (const double s : {(-qb - root) / (2.0 * qa), (-qb + root) / (2.0 * qa)})
            add(t0 + s, std::abs(A[axis] + s * B[axis]) / radius);
        }
      }
      if (eu != 0.0) {  // the axial ends and the split plane: w0u + s eu = 0, length, split
        add(t0 - w0u / eu);
        add(t0 + (nk.length_m - w0u) / eu);
        add(t0 + (nk.split_m - w0u) / eu);
      }
    }
    const SolidShell& shell = g_.shell;
    if (shell.radius_m > 0.0) {
      const double rho2 = sq(p[a1] - shell.centre_m[a1]) + sq(p[a2] - shell.centre_m[a2]);
      const double r2 = sq(shell.radius_m);
      if (rho2 < r2) {
        const double half = std::sqrt(r2 - rho2);
        add(shell.centre_m[axis] - half, half / shell.radius_m);
        add(shell.centre_m[axis] + half, half / shell.radius_m);
      }
    }
    std::sort(breaks.begin(), breaks.end());
    const double jump_resistance =
        g_.fluid_conductivity_W_per_mK > 0.0 ? g_.wall_jump_m / g_.fluid_conductivity_W_per_mK : 0.0;
    // The mean gradient's axis where it has one (unit cells and slabs; a coaxial bed's is radial).
    const bool along_gradient = g_.cylinder_radius_m <= 0.0 && axis == g_.axis;
    double resistance = 0.0, normal_here = 0.0, previous_k = 0.0;
    bool have_previous = false, previous_solid = false;
    std::int32_t previous_sphere = -1;
    const bool vacuum = g_.vacuum || !(g_.fluid_conductivity_W_per_mK > 0.0);
    for (std::size_t m = 0; m + 1 < breaks.size(); ++m) {
      normal_here = std::max(normal_here, breaks[m].normal_along_axis);  // of the breaks where this piece starts
      const double len = breaks[m + 1].t - breaks[m].t;
      if (!(len > 0.0)) continue;
      p[axis] = 0.5 * (breaks[m].t + breaks[m + 1].t);
      const Phase phase = phase_at(p, spheres, necks);
      if (!(phase.k > 0.0)) return std::numeric_limits<double>::infinity();
      resistance += len / phase.k;
      // From one sphere straight into another that it does not overlap: the segment runs through their touching
      // point, where the gap between them has no length on it but covers all of the face beside it. A single
      // segment there made the whole face solid (a lattice's contact on a line of cell centres: 3 times the
      // contacts' heat on a slab of sc columns at 7 cells per diameter). In vacuum it conducts nothing (the
      // contact is a neck or a link); in a gas it crosses the vanishing gap's two jumps.
      if (have_previous && previous_sphere >= 0 && phase.sphere >= 0 && phase.sphere != previous_sphere &&
          !overlapping(previous_sphere, phase.sphere)) {
        if (vacuum) return std::numeric_limits<double>::infinity();
        resistance += 2.0 * jump_resistance;
      }
      if (jump_resistance > 0.0 && have_previous && phase.solid != previous_solid) {
        const double n = std::max(normal_here > 0.0 ? normal_here : 1.0, 1e-12);
        const double k_solid = phase.solid ? phase.k : previous_k;
        resistance += jump_resistance * jump_weight(n, g_.fluid_conductivity_W_per_mK / k_solid, along_gradient);
      }
      have_previous = true;
      previous_solid = phase.solid;
      previous_sphere = phase.sphere;
      previous_k = phase.k;
      normal_here = 0.0;
    }
    return resistance;
  }

  // Whether spheres s and t overlap (closer than touching, beyond round-off).
  bool overlapping(std::int32_t s, std::int32_t t) const {
    const auto& a = g_.spheres[static_cast<std::size_t>(s)];
    const auto& b = g_.spheres[static_cast<std::size_t>(t)];
    const double d2 =
        sq(a.centre_m[0] - b.centre_m[0]) + sq(a.centre_m[1] - b.centre_m[1]) + sq(a.centre_m[2] - b.centre_m[2]);
    return d2 < sq(a.radius_m + b.radius_m) * (1.0 - 1e-12);
  }

 private:
  static Vec3 sub(const Vec3& c, double r) { return {c[0] - r, c[1] - r, c[2] - r}; }
  static Vec3 add(const Vec3& c, double r) { return {c[0] + r, c[1] + r, c[2] + r}; }
  std::size_t bucket(int i, int j, int k) const {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(n_[0]) * (j + static_cast<std::size_t>(n_[1]) * k);
  }
  // The buckets a box meets, clamped to the buckets' grid: what lies beyond the domain goes to its edge buckets
  // (a periodic cell's faces at lo reach half a cell below it, into images that end there; those images were in
  // no bucket, and the faces saw fluid where their caps are).
  void bucket_range(const Vec3& lo, const Vec3& hi, std::array<int, 3>& a, std::array<int, 3>& b) const {
    for (int d = 0; d < 3; ++d) {
      auto index = [&](double x) {
        return static_cast<int>(std::clamp(std::floor((x - lo_[d]) / edge_), 0.0, static_cast<double>(n_[d] - 1)));
      };
      a[d] = index(lo[d]);
      b[d] = index(hi[d]);
    }
  }
  const Geometry& g_;
  double edge_ = 0.0;
  Vec3 lo_{};
  std::array<int, 3> n_{1, 1, 1};
  std::vector<std::size_t> start_;
  std::vector<std::int32_t> items_;
  std::vector<NeckShape> necks_;
  std::vector<std::size_t> neck_start_;
  std::vector<std::int32_t> neck_items_;
};

// The label of the cell [lo, hi]: the sphere that holds all of it, fluid when nothing meets it, else mixed.
std::int32_t cell_label(const Geometry& g, const Vec3& lo, const Vec3& hi, const std::vector<std::int32_t>& spheres,
                        const std::vector<std::int32_t>& necks) {
  if (g.shell.radius_m > 0.0) {
    const BoxDistances2 to = box_distances2(g.shell.centre_m, lo, hi);
    const double r2 = sq(g.shell.radius_m);
    if (to.nearest >= r2) return shell_label;  // all of it in the shell
    if (to.farthest > r2) return mixed_label;
  }
  if (spheres.empty()) return fluid_label;
  int meeting = 0;
  std::int32_t holder = fluid_label;
  for (const std::int32_t s : spheres) {
    const auto& sp = g.spheres[static_cast<std::size_t>(s)];
    const BoxDistances2 to = box_distances2(sp.centre_m, lo, hi);
    const double r2 = sq(sp.radius_m);
    if (to.nearest >= r2) continue;  // apart
    ++meeting;
    if (to.farthest <= r2) holder = s;  // all inside
  }
  if (meeting == 0) return necks.empty() ? fluid_label : mixed_label;
  if (meeting == 1 && holder >= 0) return holder;
  return mixed_label;
}

}  // namespace

double Grid::min_width() const {
  double w = std::numeric_limits<double>::infinity();
  for (int d = 0; d < 3; ++d)
    for (int i = 0; i < cells[d]; ++i) w = std::min(w, width(d, i));
  return w;
}

double Grid::max_width() const {
  double w = 0.0;
  for (int d = 0; d < 3; ++d)
    for (int i = 0; i < cells[d]; ++i) w = std::max(w, width(d, i));
  return w;
}

Grid make_grid(const Geometry& g, double cells_per_diameter, const Grading& grading, double scale) {
  if (!(cells_per_diameter > 0.0) || !std::isfinite(cells_per_diameter))
    throw Error("resolve", "cells_per_diameter must be positive and finite");
  Grid grid;
  const double h = g.mean_diameter_m / cells_per_diameter;  // coarse spacing of this level
  for (int d = 0; d < 3; ++d) {
    const double lo = g.domain.lo[d], length = g.domain.hi[d] - lo;
    if (!(length > 0.0)) throw Error("resolve", "the domain has no extent along axis " + std::to_string(d));
    std::vector<double>& x = grid.nodes_m[d];
    const auto& foci = grading.foci_m[d];
    if (grading.grading <= 1.0 || foci.empty()) {
      // A periodic cell's axes in multiples of 8 cells: PFMG coarsens a periodic axis only while its length
      // halves evenly (measured on an sc cell of 27 spheres: 31 CG iterations at 64 cells a side, 335 at 63,
      // 344 at 65, 63 at 72).
      const double n = g.fixed_by == FixedBy::periodic ? std::max(8.0, 8.0 * std::round(length / h / 8.0))
                                                       : std::max(1.0, std::round(length / h));
      if (n > 1e5) throw Error("resolve", "more than 1e5 cells along one axis");
      grid.cells[d] = static_cast<int>(n);
      x.resize(static_cast<std::size_t>(n) + 1);
      for (std::size_t i = 0; i < x.size(); ++i) x[i] = lo + length * static_cast<double>(i) / n;
      continue;
    }
    grid.uniform = false;
    // The spacing function of the finest level scaled by `scale`; its integral of 1/h counts the cells, and
    // nodes sit where that integral passes whole numbers (after rounding the count), so that every level
    // maps the same density.
    const double h_fine = h / grading.grading, growth = grading.growth * scale;
    auto spacing = [&](double xx) {
      double dist = std::numeric_limits<double>::infinity();
      for (const double f : foci) dist = std::min(dist, std::abs(xx - f));
      return std::min(h, h_fine + growth * dist);
    };
    constexpr int samples = 20000;
    std::vector<double> cumulative(samples + 1, 0.0);
    for (int s = 0; s < samples; ++s) {
      const double xa = lo + length * s / samples, xb = lo + length * (s + 1) / samples;
      cumulative[s + 1] = cumulative[s] + (xb - xa) * 0.5 * (1.0 / spacing(xa) + 1.0 / spacing(xb));
    }
    const double n = std::max(1.0, std::round(cumulative.back()));
    if (n > 1e5) throw Error("resolve", "more than 1e5 cells along one axis");
    grid.cells[d] = static_cast<int>(n);
    x.assign(static_cast<std::size_t>(n) + 1, lo);
    int s = 0;
    for (int i = 1; i < grid.cells[d]; ++i) {
      const double target = cumulative.back() * i / n;
      while (cumulative[s + 1] < target) ++s;
      const double t = (target - cumulative[s]) / (cumulative[s + 1] - cumulative[s]);
      x[static_cast<std::size_t>(i)] = lo + length * (s + t) / samples;
    }
    x.back() = lo + length;
  }
  return grid;
}

double linked_disc_radius_m(const std::vector<LinkedDisc>& discs, std::int32_t a, std::int32_t b) {
  const LinkedDisc key{std::min(a, b), std::max(a, b), 0.0};
  const auto it = std::lower_bound(discs.begin(), discs.end(), key);
  return it != discs.end() && it->sphere_i == key.sphere_i && it->sphere_j == key.sphere_j ? it->radius_m : 0.0;
}

Discretization discretize(const Geometry& g, const Grid& grid, int samples, bool face_films,
                          const std::vector<LinkedDisc>& discs) {
  if (samples < 1) throw Error("resolve", "samples must be at least 1");
  const Locator locator(g);
  const std::size_t n = grid.size();
  const int nx = grid.cells[0], ny = grid.cells[1], nz = grid.cells[2];
  Discretization out;
  std::vector<std::int32_t> label(n, fluid_label);
  std::vector<std::uint8_t> solid_centre(n, 0);  // the cell's centre lies in a solid (a sphere, a neck, the shell)
  out.sphere_at.assign(n, -1);
  out.active.assign(n, 1);
  out.fixed.assign(n, 0);

  // 1. Cell labels, the sphere at each centre, the region.
#pragma omp parallel for schedule(dynamic, 1)
  for (int k = 0; k < nz; ++k) {
    std::vector<std::int32_t> spheres, necks;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t c = grid.index(i, j, k);
        const Vec3 lo{grid.nodes_m[0][i], grid.nodes_m[1][j], grid.nodes_m[2][k]};
        const Vec3 hi{grid.nodes_m[0][i + 1], grid.nodes_m[1][j + 1], grid.nodes_m[2][k + 1]};
        locator.near(lo, hi, spheres, necks);
        label[c] = cell_label(g, lo, hi, spheres, necks);
        const Phase at = locator.phase_at(grid.centre(i, j, k), spheres, {});
        out.sphere_at[c] = at.sphere;
        solid_centre[c] =
            at.solid || (label[c] == mixed_label && locator.phase_at(grid.centre(i, j, k), spheres, necks).solid);
        if (g.fixed_by == FixedBy::spheres) {
          if (at.sphere >= 0)
            out.fixed[c] = static_cast<std::int8_t>(g.spheres[static_cast<std::size_t>(at.sphere)].fixed);
          else if (at.solid)  // the shell
            out.fixed[c] = static_cast<std::int8_t>(g.shell.fixed);
        }
        if (g.cylinder_radius_m > 0.0) {
          const Vec3 p = grid.centre(i, j, k);
          double rho2 = 0.0;
          for (int d = 0; d < 3; ++d)
            if (d != g.axis) rho2 += sq(p[d] - g.cylinder_axis_point_m[d]);
          if (rho2 > sq(g.cylinder_radius_m)) out.active[c] = 0;
        }
      }
  }

  auto uniform_k = [&](std::int32_t l) {
    return l == fluid_label   ? g.fluid_conductivity_W_per_mK
           : l == shell_label ? g.shell.conductivity_W_per_mK
                              : g.spheres[static_cast<std::size_t>(l)].conductivity_W_per_mK;
  };
  // The conductivity of a face for flux along `axis` from the box [lo, hi] between two cell centres: the
  // exact harmonic mean along `samples` x `samples` segments parallel to the axis (one: the segment joining
  // the two centres), averaged over the segments. One segment is the default: it takes the phases where
  // the two nodes' temperatures are, as the ghost-fluid treatment of jumps does (Liu, Fedkiw & Kang, J.
  // Comput. Phys. 160 (2000) 151); segments beside it that run through solid short-circuit a node in the
  // fluid at large k_s/k_f.
  // Two different spheres (not two copies of one in a periodic cell).
  const PeriodicBox cell_box = periodic_box(g);
  auto two_bodies = [&](std::int32_t s, std::int32_t t) {
    if (s < 0 || t < 0 || s == t) return false;
    const Vec3 off = cell_box.displacement(g.spheres[static_cast<std::size_t>(s)].centre_m,
                                           g.spheres[static_cast<std::size_t>(t)].centre_m);
    return std::max({std::abs(off[0]), std::abs(off[1]), std::abs(off[2])}) > 1e-9 * g.mean_diameter_m;
  };
  // The two spheres a face's centre line p joins across a gas gap, if the face's box meets no other body and
  // no resolved neck (a linked neck of the two excludes its radius from the film: the link carries it), and
  // their overlap, if any, is a fluid lens (cut_overlap_lenses; a solid lens is no film).
  const bool film = face_films && !g.vacuum && g.fluid_conductivity_W_per_mK > 0.0;
  auto film_pair_of = [&](Vec3 p, const Vec3& lo, const Vec3& hi, int axis, const std::vector<std::int32_t>& spheres,
                          const std::vector<std::int32_t>& necks) -> std::optional<FilmPair> {
    auto holding = [&](const Vec3& x) {
      std::int32_t found = -1;
      for (const std::int32_t s : spheres) {
        const auto& sp = g.spheres[static_cast<std::size_t>(s)];
        if (sq(x[0] - sp.centre_m[0]) + sq(x[1] - sp.centre_m[1]) + sq(x[2] - sp.centre_m[2]) < sq(sp.radius_m)) {
          if (found >= 0) return std::int32_t{-2};  // in a lens
          found = s;
        }
      }
      return found;
    };
    p[axis] = lo[axis];
    const std::int32_t lower = holding(p);
    p[axis] = hi[axis];
    const std::int32_t upper = holding(p);
    if (lower < 0 || upper < 0 || !two_bodies(lower, upper)) return std::nullopt;
    const SolidSphere& a = g.spheres[static_cast<std::size_t>(lower)];
    const SolidSphere& b = g.spheres[static_cast<std::size_t>(upper)];
    if (!g.cut_overlap_lenses && locator.overlapping(lower, upper)) return std::nullopt;
    for (const std::int32_t s : spheres) {
      if (s == lower || s == upper) continue;
      const auto& sp = g.spheres[static_cast<std::size_t>(s)];
      if (box_distances2(sp.centre_m, lo, hi).nearest < sq(sp.radius_m)) return std::nullopt;
    }
    FilmPair pair{a, b, linked_disc_radius_m(discs, lower, upper)};
    for (const std::int32_t m : necks) {
      const SolidNeck& nk = g.necks[static_cast<std::size_t>(m)];
      const bool theirs =
          (nk.sphere_i == lower && nk.sphere_j == upper) || (nk.sphere_i == upper && nk.sphere_j == lower);
      if (!nk.linked && nk.radius_m > 0.0) return std::nullopt;
      if (theirs) pair.excluded_radius_m = std::max(pair.excluded_radius_m, nk.radius_m);
    }
    return pair;
  };
  auto sampled_k = [&](const Vec3& lo, const Vec3& hi, int axis, std::vector<std::int32_t>& spheres,
                       std::vector<std::int32_t>& necks, std::vector<Break>& breaks, int per_axis) {
    locator.near(lo, hi, spheres, necks);
    // Segments beside the centre line average one body's surface across the face. Where two spheres meet the
    // face's box they can join one to the other's node: across an inclined contact the staircase puts much of
    // a cell of sphere j, or of the vacuum between, in sphere i, and such segments conducted between touching
    // spheres in vacuum where only their neck may (measured: a touching fcc cell without necks or links,
    // 0.16 W/(m K) at k_s = 1 against the 1e-16 of its vacuum). Such a face takes the centre line alone,
    // which crosses from one node's phase to the other's through whatever lies between.
    std::int32_t first = -1;
    for (const std::int32_t s : spheres) {
      if (per_axis == 1) break;
      const auto& sp = g.spheres[static_cast<std::size_t>(s)];
      if (box_distances2(sp.centre_m, lo, hi).nearest >= sq(sp.radius_m)) continue;
      if (first < 0)
        first = s;
      else if (two_bodies(first, s))
        per_axis = 1;
    }
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    const double length = hi[axis] - lo[axis];
    double sum = 0.0;
    Vec3 p{};
    for (int u = 0; u < per_axis; ++u)
      for (int v = 0; v < per_axis; ++v) {
        p[a1] = lo[a1] + (u + 0.5) / per_axis * (hi[a1] - lo[a1]);
        p[a2] = lo[a2] + (v + 0.5) / per_axis * (hi[a2] - lo[a2]);
        const double resistance = locator.line_resistance(p, axis, lo[axis], hi[axis], spheres, necks, breaks);
        if (std::isfinite(resistance)) sum += length / resistance;
        // A centre line from one sphere across a gas gap into another: the film integrated over the face.
        if (per_axis == 1 && film && std::isfinite(resistance)) {
          const std::optional<FilmPair> pair = film_pair_of(p, lo, hi, axis, spheres, necks);
          if (!pair) continue;
          const FilmFace face{lo, hi, axis};
          const CentreLine centre = split_centre_line(face, *pair, resistance, g.fluid_conductivity_W_per_mK);
          if (centre.solid_length_m > 0.0)
            return film_face_conductivity_W_per_mK(face, *pair, centre, g.fluid_conductivity_W_per_mK);
        }
      }
    return sum / (per_axis * per_axis);
  };

  // 2. Faces between cells.
  out.west.assign(n, 0.0);
  out.south.assign(n, 0.0);
  out.down.assign(n, 0.0);
  std::vector<double>* faces[3] = {&out.west, &out.south, &out.down};
  const bool periodic = g.fixed_by == FixedBy::periodic;
  Vec3 period{};
  for (int d = 0; d < 3; ++d) period[d] = g.domain.hi[d] - g.domain.lo[d];
  long long sampled = 0;
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : sampled)
  for (int k = 0; k < nz; ++k) {
    std::vector<std::int32_t> spheres, necks;
    std::vector<Break> cuts;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t c = grid.index(i, j, k);
        const std::array<int, 3> ijk{i, j, k};
        for (int axis = 0; axis < 3; ++axis) {
          // A periodic cell's first layer meets its last across the face at lo: the last layer's image
          // lies one period lower.
          const bool wraps = ijk[axis] == 0;
          if (wraps && !periodic) continue;
          std::array<int, 3> m = ijk;
          m[axis] = wraps ? grid.cells[axis] - 1 : m[axis] - 1;
          const std::size_t b = grid.index(m[0], m[1], m[2]);
          if (!out.active[c] || !out.active[b]) continue;
          const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
          const double below = grid.mid(axis, m[axis]) - (wraps ? period[axis] : 0.0);
          const double area_over_length =
              grid.width(a1, ijk[a1]) * grid.width(a2, ijk[a2]) / (grid.mid(axis, ijk[axis]) - below);
          double k_face = 0.0;
          if (label[c] == label[b] && label[c] != mixed_label) {
            k_face = uniform_k(label[c]);
          } else {
            Vec3 lo{grid.nodes_m[0][i], grid.nodes_m[1][j], grid.nodes_m[2][k]};
            Vec3 hi{grid.nodes_m[0][i + 1], grid.nodes_m[1][j + 1], grid.nodes_m[2][k + 1]};
            lo[axis] = below;
            hi[axis] = grid.mid(axis, ijk[axis]);
            // Segments beside the centre line only between two nodes in solid: from a node in the fluid
            // they run through the solid beside it and make the node a bridge between bodies (see sampled_k).
            k_face = sampled_k(lo, hi, axis, spheres, necks, cuts, solid_centre[c] && solid_centre[b] ? samples : 1);
            ++sampled;
          }
          (*faces[axis])[c] = k_face * area_over_length;
        }
      }
  }
  out.sampled_faces = sampled;

  // 3. The fixed planes of a unit cell: half a cell between each centre and the face.
  if (g.fixed_by == FixedBy::planes) {
    const int axis = g.axis, a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    const std::size_t layer = layer_size(grid, axis);
    out.low_plane.assign(layer, 0.0);
    out.high_plane.assign(layer, 0.0);
    std::vector<std::int32_t> spheres, necks;
    std::vector<Break> cuts;
    for (int side = 0; side < 2; ++side)
      for (int v = 0; v < grid.cells[a2]; ++v)
        for (int u = 0; u < grid.cells[a1]; ++u) {
          std::array<int, 3> ijk{};
          ijk[a1] = u;
          ijk[a2] = v;
          ijk[axis] = side == 0 ? 0 : grid.cells[axis] - 1;
          const std::size_t c = grid.index(ijk[0], ijk[1], ijk[2]);
          if (!out.active[c]) continue;
          const double area_over_length = grid.width(a1, u) * grid.width(a2, v) / (0.5 * grid.width(axis, ijk[axis]));
          double k_face = 0.0;
          if (label[c] != mixed_label) {
            k_face = uniform_k(label[c]);
          } else {
            Vec3 lo{}, hi{};
            for (int d = 0; d < 3; ++d) {
              lo[d] = grid.nodes_m[d][ijk[d]];
              hi[d] = grid.nodes_m[d][ijk[d] + 1];
            }
            if (side == 0)
              hi[axis] = grid.mid(axis, ijk[axis]);
            else
              lo[axis] = grid.mid(axis, ijk[axis]);
            k_face = sampled_k(lo, hi, axis, spheres, necks, cuts, samples);
            ++out.sampled_faces;
          }
          const std::size_t slot = static_cast<std::size_t>(u) + static_cast<std::size_t>(grid.cells[a1]) * v;
          (side == 0 ? out.low_plane : out.high_plane)[slot] = k_face * area_over_length;
        }
  }
  return out;
}

}  // namespace tpdnet::resolve
