// Porosity of the bed's region.
#include "tpdnet/geometry/porosity.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "base/format.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet {

namespace {

// The share of the rectangle spanned by the sphere centres, seen along `axis`, that lies outside their convex
// hull (Andrew's monotone chain): 0 for a bed or lattice that fills a box, 1 - pi/4 for a cylinder.
double empty_cross_section(const Packing& packing, int axis) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  std::vector<std::pair<double, double>> points;
  points.reserve(packing.particles.size());
  for (const auto& p : packing.particles) points.emplace_back(p.position_m[u], p.position_m[v]);
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return 0.0;
  auto cross = [](const auto& o, const auto& a, const auto& b) {
    return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
  };
  std::vector<std::pair<double, double>> hull(2 * points.size());
  std::size_t k = 0;
  for (const auto& p : points) {  // lower hull
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {  // upper hull
    while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  double area = 0.0, lo_u = points.front().first, hi_u = points.back().first, lo_v = points.front().second, hi_v = lo_v;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const auto& a = hull[i];
    const auto& b = hull[(i + 1) % hull.size()];
    area += a.first * b.second - b.first * a.second;
  }
  for (const auto& p : points) lo_v = std::min(lo_v, p.second), hi_v = std::max(hi_v, p.second);
  const double rectangle = (hi_u - lo_u) * (hi_v - lo_v);
  return rectangle > 0.0 ? std::max(0.0, 1.0 - 0.5 * std::abs(area) / rectangle) : 0.0;
}

}  // namespace

BedPorosity bed_porosity(const Packing& packing, const BoundarySpec& spec, const BoundaryAssignment& boundary,
                         int dimension) {
  BedPorosity out;
  if (packing.particles.empty()) return out;
  constexpr double pi = std::numbers::pi;
  double spheres_m3 = 0.0, circles_m2 = 0.0;
  for (const auto& p : packing.particles) {
    spheres_m3 += sphere_volume_m3(p.radius_m);
    circles_m2 += pi * p.radius_m * p.radius_m;
  }
  if (spec.kind == BoundaryKind::periodic) {
    double cell = 1.0;
    for (int d = 0; d < 3; ++d) cell *= packing.box.length_m[static_cast<std::size_t>(d)];
    out.porosity = 1.0 - spheres_m3 / cell;
    out.region = "the periodic cell";
    return out;
  }
  const Box box = sphere_bounding_box(packing);
  if (dimension == 2) {
    int flat = 0;
    Vec3 lo_c = packing.particles.front().position_m, hi_c = lo_c;
    for (const auto& p : packing.particles)
      for (int d = 0; d < 3; ++d)
        lo_c[d] = std::min(lo_c[d], p.position_m[d]), hi_c[d] = std::max(hi_c[d], p.position_m[d]);
    for (int d = 1; d < 3; ++d)
      if (hi_c[d] - lo_c[d] < hi_c[flat] - lo_c[flat]) flat = d;
    double area = 1.0;
    for (int d = 0; d < 3; ++d)
      if (d != flat) area *= box.hi[d] - box.lo[d];
    out.porosity = 1.0 - spheres_m3 / box.volume();
    out.area_porosity = 1.0 - circles_m2 / area;
    out.region =
        "2-D bed one particle deep: porosity is of the monolayer's box (depth one diameter); area_porosity is "
        "1 - the circles' area fraction in their bounding rectangle";
    return out;
  }
  if (spec.kind == BoundaryKind::coaxial) {
    double r_out = 0.0;
    for (const auto& p : packing.particles)
      r_out = std::max(r_out, radial_distance_m(p.position_m, boundary.axis_point_m, spec.axis) + p.radius_m);
    const double height = box.hi[spec.axis] - box.lo[spec.axis];
    out.porosity = 1.0 - spheres_m3 / (pi * r_out * r_out * height);
    out.region = "the cylinder about the bed's axis that reaches the outermost sphere surfaces";
    return out;
  }
  out.porosity = 1.0 - spheres_m3 / box.volume();
  out.region = "the bounding box of the sphere surfaces";
  out.empty_cross_section = empty_cross_section(packing, spec.axis);
  return out;
}

double cylinder_core_porosity(const Packing& packing, const Vec3& c, double radius_m, double z_lo, double z_hi) {
  constexpr double pi = std::numbers::pi;
  if (!(radius_m > 0.0) || !(z_hi > z_lo))
    throw Error("core porosity", "the core region is empty (radius " + detail::format_number(radius_m, "%g") +
                                     " m, height " + detail::format_number(z_hi - z_lo, "%g") +
                                     " m): the bed is too small");
  auto inside = [&](double x, double y, double z) {
    const double dx = x - c[0], dy = y - c[1];
    return dx * dx + dy * dy <= radius_m * radius_m && z >= z_lo && z <= z_hi;
  };
  double solid_m3 = 0.0;
  constexpr int per_diameter = 24;
  for (const auto& p : packing.particles) {
    const double r = p.radius_m, x = p.position_m[0], y = p.position_m[1], z = p.position_m[2];
    const double rho = std::hypot(x - c[0], y - c[1]);
    const double volume = 4.0 / 3.0 * pi * r * r * r;
    if (rho + r <= radius_m && z - r >= z_lo && z + r <= z_hi) {
      solid_m3 += volume;
      continue;
    }
    if (rho - r > radius_m || z + r < z_lo || z - r > z_hi) continue;
    // Cut by the surface: the fraction of a cube lattice of points in the sphere that lies in the core.
    const double h = 2.0 * r / per_diameter;
    long in_sphere = 0, in_both = 0;
    for (int i = 0; i < per_diameter; ++i)
      for (int j = 0; j < per_diameter; ++j)
        for (int k = 0; k < per_diameter; ++k) {
          const double u = -r + (i + 0.5) * h, v = -r + (j + 0.5) * h, w = -r + (k + 0.5) * h;
          if (u * u + v * v + w * w > r * r) continue;
          ++in_sphere;
          in_both += inside(x + u, y + v, z + w);
        }
    solid_m3 += volume * static_cast<double>(in_both) / static_cast<double>(in_sphere);
  }
  return 1.0 - solid_m3 / (pi * radius_m * radius_m * (z_hi - z_lo));
}

}  // namespace tpdnet
