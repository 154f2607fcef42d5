// Hot and cold sets for slab and coaxial boundaries.
#include "tpdnet/boundary.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>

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

LayerRule layer_rule_from_string(std::string_view name) {
  if (name == "auto") return LayerRule::automatic;
  if (name == "plane") return LayerRule::plane;
  if (name == "surface") return LayerRule::surface;
  throw Error("layer_rule \"" + std::string(name) + "\"", "unknown rule (known: auto, plane, surface)");
}

std::string to_string(LayerRule rule) {
  switch (rule) {
    case LayerRule::automatic:
      return "auto";
    case LayerRule::plane:
      return "plane";
    case LayerRule::surface:
      return "surface";
  }
  return "?";
}

namespace {

// The two axes perpendicular to `axis`.
std::array<int, 2> cross_axes(int axis) { return {(axis + 1) % 3, (axis + 2) % 3}; }

// The fraction of the bed's footprint (the area all its spheres cover, seen along `axis`) that the
// spheres of the particles with `role` cover, by rasterizing the discs on a grid of up to 1024 x 1024
// cells over the spheres' bounding box.
double coverage(const Packing& packing, const std::vector<NodeRole>& roles, NodeRole role, int axis) {
  const auto [u, v] = cross_axes(axis);
  const Box box = sphere_bounding_box(packing);
  double r_min = std::numeric_limits<double>::infinity();
  for (const auto& p : packing.particles) r_min = std::min(r_min, p.radius_m);
  const double wu = box.hi[u] - box.lo[u], wv = box.hi[v] - box.lo[v];
  const int nu = static_cast<int>(std::clamp(std::ceil(wu / (r_min / 3.0)), 1.0, 1024.0));
  const int nv = static_cast<int>(std::clamp(std::ceil(wv / (r_min / 3.0)), 1.0, 1024.0));
  const double hu = wu / nu, hv = wv / nv;
  std::vector<unsigned char> covered(static_cast<std::size_t>(nu) * static_cast<std::size_t>(nv), 0);
  for (std::size_t i = 0; i < packing.size(); ++i) {
    const unsigned char mark = roles[i] == role ? 2 : 1;  // 2: the set's, 1: the rest of the footprint
    const Particle& p = packing.particles[i];
    const double cu = p.position_m[u] - box.lo[u], cv = p.position_m[v] - box.lo[v], r = p.radius_m;
    const int a0 = std::max(0, static_cast<int>((cu - r) / hu)), a1 = std::min(nu - 1, static_cast<int>((cu + r) / hu));
    const int b0 = std::max(0, static_cast<int>((cv - r) / hv)), b1 = std::min(nv - 1, static_cast<int>((cv + r) / hv));
    for (int b = b0; b <= b1; ++b)
      for (int a = a0; a <= a1; ++a) {
        const double du = (a + 0.5) * hu - cu, dv = (b + 0.5) * hv - cv;
        auto& cell = covered[static_cast<std::size_t>(b) * static_cast<std::size_t>(nu) + a];
        if (du * du + dv * dv <= r * r) cell = std::max(cell, mark);
      }
  }
  const auto footprint = covered.size() - static_cast<std::size_t>(std::count(covered.begin(), covered.end(), 0));
  return footprint ? static_cast<double>(std::count(covered.begin(), covered.end(), 2)) / static_cast<double>(footprint)
                   : 0.0;
}

// The extreme centre along the axis (lowest for the hot side, highest for the cold) of each particle's
// column: the cross-section cut into squares of `column_m`.
// `columns` gets the number of occupied columns.
std::vector<double> column_extremes(const Packing& packing, int axis, double column_m, bool lowest,
                                    std::size_t* columns = nullptr) {
  const auto [u, v] = cross_axes(axis);
  const Box box = sphere_bounding_box(packing);
  auto key = [&](const Particle& p) {
    return std::pair{static_cast<long long>(std::floor((p.position_m[u] - box.lo[u]) / column_m)),
                     static_cast<long long>(std::floor((p.position_m[v] - box.lo[v]) / column_m))};
  };
  std::map<std::pair<long long, long long>, double> extreme;
  for (const auto& p : packing.particles) {
    const auto k = key(p);
    const double x = p.position_m[axis];
    auto [it, inserted] = extreme.emplace(k, x);
    if (!inserted) it->second = lowest ? std::min(it->second, x) : std::max(it->second, x);
  }
  std::vector<double> out;
  out.reserve(packing.size());
  for (const auto& p : packing.particles) out.push_back(extreme.at(key(p)));
  if (columns) *columns = extreme.size();
  return out;
}

}  // namespace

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
    if (packing.box.periodic[static_cast<std::size_t>(ax)])
      throw Error("boundary", std::string("the slab axis ") + "xyz"[ax] +
                                  " is periodic in the packing's box: a periodic bed has no hot and cold end along it");
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, r_sum = 0.0;
    for (const auto& p : ps) {
      lo = std::min(lo, p.position_m[ax]);
      hi = std::max(hi, p.position_m[ax]);
      r_sum += p.radius_m;
    }
    const double r_mean = r_sum / static_cast<double>(ps.size());
    const double tol = spec.layer_tolerance_m > 0.0 ? spec.layer_tolerance_m : 0.5 * r_mean;
    out.summary.hot_layer_m = spec.hot_layer_m > 0.0 ? spec.hot_layer_m : tol;
    out.summary.cold_layer_m = spec.cold_layer_m > 0.0 ? spec.cold_layer_m : tol;
    if (hi - lo <= out.summary.hot_layer_m + out.summary.cold_layer_m)
      throw Error("boundary", "the bed is too thin along the slab axis: centres span " +
                                  detail::format_number(hi - lo, "%g") + " m, not more than the hot and cold layers (" +
                                  detail::format_number(out.summary.hot_layer_m, "%g") + " m + " +
                                  detail::format_number(out.summary.cold_layer_m, "%g") + " m)");
    // One side's set by a rule: within its layer of the plane's or of the column's extreme centre.
    const double column_m = 4.0 * r_mean;
    // A free surface has no spheres flattened to one height: the surface rule's default layer is one
    // mean diameter below each column's top (a given thickness applies as given).
    auto layer_of = [&](bool hot, LayerRule rule) {
      const double given = hot ? spec.hot_layer_m : spec.cold_layer_m;
      if (given > 0.0 || spec.layer_tolerance_m > 0.0 || rule != LayerRule::surface)
        return hot ? out.summary.hot_layer_m : out.summary.cold_layer_m;
      return 2.0 * r_mean;
    };
    auto side = [&](NodeRole role, LayerRule rule) {
      const bool hot = role == NodeRole::hot;
      const double layer = layer_of(hot, rule);
      std::vector<double> extreme;
      if (rule == LayerRule::surface) extreme = column_extremes(packing, ax, column_m, hot);
      std::vector<unsigned char> in(ps.size(), 0);
      for (std::size_t i = 0; i < ps.size(); ++i) {
        const double x = ps[i].position_m[ax];
        const double e = rule == LayerRule::surface ? extreme[i] : (hot ? lo : hi);
        in[i] = hot ? x <= e + layer : x >= e - layer;
      }
      return in;
    };
    // The surface rule needs a cross-section of several columns (a chain or a pillar is one column).
    std::size_t columns = 0;
    column_extremes(packing, ax, column_m, false, &columns);
    auto rules_for = [&](NodeRole role) {
      if (spec.layer_rule != LayerRule::automatic) return spec.layer_rule;
      if (columns < 3) return LayerRule::plane;
      // The plane where its layer covers at least half the bed's footprint, else the surface.
      const auto in = side(role, LayerRule::plane);
      std::vector<NodeRole> only(ps.size(), NodeRole::free);
      for (std::size_t i = 0; i < ps.size(); ++i)
        if (in[i]) only[i] = role;
      return coverage(packing, only, role, ax) >= min_layer_coverage ? LayerRule::plane : LayerRule::surface;
    };
    out.summary.hot_rule = rules_for(NodeRole::hot);
    out.summary.cold_rule = rules_for(NodeRole::cold);
    out.summary.hot_layer_m = layer_of(true, out.summary.hot_rule);
    out.summary.cold_layer_m = layer_of(false, out.summary.cold_rule);
    const auto hot_in = side(NodeRole::hot, out.summary.hot_rule),
               cold_in = side(NodeRole::cold, out.summary.cold_rule);
    for (std::size_t i = 0; i < ps.size(); ++i) {
      // A particle in both layers (a column one layer deep) goes to the side whose plane is nearer.
      if (hot_in[i] && cold_in[i])
        out.role[i] = ps[i].position_m[ax] - lo <= hi - ps[i].position_m[ax] ? NodeRole::hot : NodeRole::cold;
      else if (hot_in[i])
        out.role[i] = NodeRole::hot;
      else if (cold_in[i])
        out.role[i] = NodeRole::cold;
    }
    out.summary.hot_coverage = coverage(packing, out.role, NodeRole::hot, ax);
    out.summary.cold_coverage = coverage(packing, out.role, NodeRole::cold, ax);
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
    out.summary.hot_count += r == NodeRole::hot;
    out.summary.cold_count += r == NodeRole::cold;
  }
  if (out.summary.hot_count == 0) throw Error("boundary", "no particle falls in the hot set");
  if (out.summary.cold_count == 0) throw Error("boundary", "no particle falls in the cold set");
  return out;
}

}  // namespace tpdnet
