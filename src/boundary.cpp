// Hot and cold sets for slab and coaxial boundaries.
#include "tpdnet/boundary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "format.hpp"
#include "tpdnet/error.hpp"

namespace tpdnet {

BoundaryKind boundary_kind_from_string(std::string_view name) {
  if (name == "slab") return BoundaryKind::slab;
  if (name == "coaxial") return BoundaryKind::coaxial;
  throw Error("boundary kind \"" + std::string(name) + "\"", "unknown kind (known: slab, coaxial)");
}

std::string to_string(BoundaryKind kind) { return kind == BoundaryKind::slab ? "slab" : "coaxial"; }

int axis_from_string(std::string_view name) {
  if (name == "x") return 0;
  if (name == "y") return 1;
  if (name == "z") return 2;
  throw Error("axis \"" + std::string(name) + "\"", "unknown axis (known: x, y, z)");
}

double radial_distance_m(const Vec3& p, const Vec3& axis_point, int axis) {
  double s = 0.0;
  for (int d = 0; d < 3; ++d)
    if (d != axis) s += (p[d] - axis_point[d]) * (p[d] - axis_point[d]);
  return std::sqrt(s);
}

BoundaryAssignment assign_boundary(const Packing& packing, const BoundarySpec& spec) {
  if (!(spec.hot_K > spec.cold_K))
    throw Error("boundary", "hot_K (" + detail::format_number(spec.hot_K, "%g") + ") must exceed cold_K (" +
                                detail::format_number(spec.cold_K, "%g") + ")");
  if (spec.axis < 0 || spec.axis > 2) throw Error("boundary", "axis must be x, y or z");
  const auto& ps = packing.particles;
  BoundaryAssignment out;
  out.role.assign(ps.size(), NodeRole::free);
  const int ax = spec.axis;

  if (spec.kind == BoundaryKind::slab) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, r_sum = 0.0;
    for (const auto& p : ps) {
      lo = std::min(lo, p.position_m[ax]);
      hi = std::max(hi, p.position_m[ax]);
      r_sum += p.radius_m;
    }
    const double tol =
        spec.layer_tolerance_m > 0.0 ? spec.layer_tolerance_m : 0.5 * r_sum / static_cast<double>(ps.size());
    out.layer_tolerance_m = tol;
    if (hi - lo <= 2.0 * tol)
      throw Error("boundary",
                  "the bed is too thin along the slab axis: centres span " + detail::format_number(hi - lo, "%g") +
                      " m, not more than twice the layer tolerance " + detail::format_number(tol, "%g") + " m");
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const double x = ps[i].position_m[ax];
      if (x <= lo + tol)
        out.role[i] = NodeRole::hot;
      else if (x >= hi - tol)
        out.role[i] = NodeRole::cold;
    }
  } else {
    if (!(spec.R1_m > 0.0 && spec.R2_m > spec.R1_m))
      throw Error("boundary", "coaxial needs 0 < R1_m < R2_m, got R1_m = " + detail::format_number(spec.R1_m, "%g") +
                                  ", R2_m = " + detail::format_number(spec.R2_m, "%g"));
    out.axis_point_m = sphere_bounding_box(packing).centre();
    for (std::size_t i = 0; i < ps.size(); ++i) {
      const double r = radial_distance_m(ps[i].position_m, out.axis_point_m, ax);
      if (r < spec.R1_m)
        out.role[i] = NodeRole::hot;
      else if (r > spec.R2_m)
        out.role[i] = NodeRole::cold;
    }
  }
  for (NodeRole r : out.role) {
    out.hot_count += r == NodeRole::hot;
    out.cold_count += r == NodeRole::cold;
  }
  if (out.hot_count == 0) throw Error("boundary", "no particle falls in the hot set");
  if (out.cold_count == 0) throw Error("boundary", "no particle falls in the cold set");
  return out;
}

}  // namespace tpdnet
