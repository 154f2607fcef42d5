// Hot and cold sets for slab and coaxial boundaries.
#include "tpdnet/geometry/boundary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "base/format.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet {

BoundaryKind boundary_kind_from_string(std::string_view name) {
  if (name == "slab") return BoundaryKind::slab;
  if (name == "coaxial") return BoundaryKind::coaxial;
  if (name == "periodic") return BoundaryKind::periodic;
  throw Error("boundary kind \"" + std::string(name) + "\"", "unknown kind (known: slab, coaxial, periodic)");
}

std::string to_string(BoundaryKind kind) {
  return kind == BoundaryKind::slab ? "slab" : kind == BoundaryKind::coaxial ? "coaxial" : "periodic";
}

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

// Exact floor and ceiling of x (|x| within int's range) without a library call: the grid loops below
// take one of each per row of every disc.
int floor_int(double x) {
  const int t = static_cast<int>(x);
  return t - (t > x);
}
int ceil_int(double x) {
  const int t = static_cast<int>(x);
  return t + (t < x);
}

// The bed seen along the slab axis, built once per assignment: its footprint (the area all its spheres
// cover), rasterized on a grid of up to 1024 x 1024 cells over the spheres' bounding box, and its
// columns (the cross-section cut into squares of `column_m`).
class CrossSection {
 public:
  CrossSection(const Packing& packing, int axis, double column_m) : packing_(packing), axis_(axis) {
    const Box box = sphere_bounding_box(packing);
    std::tie(u_, v_) = std::pair{(axis + 1) % 3, (axis + 2) % 3};
    lo_u_ = box.lo[u_], lo_v_ = box.lo[v_];
    double r_min = std::numeric_limits<double>::infinity();
    for (const auto& p : packing.particles) r_min = std::min(r_min, p.radius_m);
    const double wu = box.hi[u_] - lo_u_, wv = box.hi[v_] - lo_v_;
    nu_ = static_cast<int>(std::clamp(std::ceil(wu / (r_min / 3.0)), 1.0, 1024.0));
    nv_ = static_cast<int>(std::clamp(std::ceil(wv / (r_min / 3.0)), 1.0, 1024.0));
    hu_ = wu / nu_, hv_ = wv / nv_;
    std::vector<unsigned char> all(packing.size(), 1);
    footprint_cells_ = rasterize(all);
    // Each particle's column square, numbered in order of the squares' (u, v) keys (centres lie at least
    // a radius inside the box, so the quotients are positive and truncation is their floor).
    std::vector<std::pair<long long, long long>> square(packing.size());
    long long v_count = 1;
    for (std::size_t i = 0; i < packing.size(); ++i) {
      const Vec3& x = packing.particles[i].position_m;
      square[i] = {static_cast<long long>((x[u_] - lo_u_) / column_m),
                   static_cast<long long>((x[v_] - lo_v_) / column_m)};
      v_count = std::max(v_count, square[i].second + 1);
    }
    std::vector<std::pair<long long, int>> keyed(packing.size());
    for (std::size_t i = 0; i < packing.size(); ++i)
      keyed[i] = {square[i].first * v_count + square[i].second, static_cast<int>(i)};
    std::sort(keyed.begin(), keyed.end());
    column_.resize(packing.size());
    for (std::size_t k = 0; k < keyed.size(); ++k) {
      if (k > 0 && keyed[k].first != keyed[k - 1].first) ++columns_;
      column_[static_cast<std::size_t>(keyed[k].second)] = static_cast<int>(columns_);
    }
    columns_ = keyed.empty() ? 0 : columns_ + 1;
  }

  // The fraction of the footprint that the spheres of the particles with in[i] cover.
  double coverage(const std::vector<unsigned char>& in) const {
    return footprint_cells_ ? static_cast<double>(rasterize(in)) / static_cast<double>(footprint_cells_) : 0.0;
  }

  // The extreme centre along the axis (lowest for the hot side, highest for the cold) of each particle's column.
  std::vector<double> column_extremes(bool lowest) const {
    std::vector<double> extreme(
        columns_, lowest ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < packing_.size(); ++i) {
      double& e = extreme[static_cast<std::size_t>(column_[i])];
      const double x = packing_.particles[i].position_m[axis_];
      e = lowest ? std::min(e, x) : std::max(e, x);
    }
    std::vector<double> out(packing_.size());
    for (std::size_t i = 0; i < packing_.size(); ++i) out[i] = extreme[static_cast<std::size_t>(column_[i])];
    return out;
  }

  std::size_t columns() const { return columns_; }

 private:
  // The number of grid cells whose centre lies inside the disc of a particle with in[i]: each disc marks
  // the run of cells its chord covers in every grid row it crosses, then the marked cells are counted.
  std::size_t rasterize(const std::vector<unsigned char>& in) const {
    std::vector<unsigned char> covered(static_cast<std::size_t>(nu_) * static_cast<std::size_t>(nv_), 0);
    for (std::size_t i = 0; i < packing_.size(); ++i) {
      if (!in[i]) continue;
      const Particle& p = packing_.particles[i];
      const double cu = p.position_m[u_] - lo_u_, cv = p.position_m[v_] - lo_v_, r = p.radius_m;
      const int b0 = std::max(0, static_cast<int>((cv - r) / hv_)),
                b1 = std::min(nv_ - 1, static_cast<int>((cv + r) / hv_));
      for (int b = b0; b <= b1; ++b) {
        const double dv = (b + 0.5) * hv_ - cv, chord2 = r * r - dv * dv;
        if (chord2 < 0.0) continue;
        // Cells a whose centre (a + 0.5) hu lies within the half chord of cu.
        const double half = std::sqrt(chord2);
        const int a0 = std::max(0, ceil_int((cu - half) / hu_ - 0.5)),
                  a1 = std::min(nu_ - 1, floor_int((cu + half) / hu_ - 0.5));
        if (a0 <= a1)
          std::fill_n(covered.begin() + static_cast<std::ptrdiff_t>(b) * nu_ + a0, a1 - a0 + 1,
                      static_cast<unsigned char>(1));
      }
    }
    return static_cast<std::size_t>(std::count(covered.begin(), covered.end(), static_cast<unsigned char>(1)));
  }

  const Packing& packing_;
  int axis_ = 2, u_ = 0, v_ = 1;
  double lo_u_ = 0.0, lo_v_ = 0.0, hu_ = 1.0, hv_ = 1.0;
  int nu_ = 1, nv_ = 1;
  std::size_t footprint_cells_ = 0;
  std::vector<int> column_;  // per particle
  std::size_t columns_ = 0;
};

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
  if (spec.kind == BoundaryKind::periodic) {
    // A periodic cell under a mean gradient along the axis: every particle free but one, pinned at cold_K
    // (the jump across the period sets the rest).
    for (int d = 0; d < 3; ++d)
      if (!packing.box.periodic[static_cast<std::size_t>(d)])
        throw Error("[boundary] kind", std::string("periodic needs a packing periodic on all three axes, and ") +
                                           "xyz"[d] +
                                           " is not (a lattice, a LIGGGHTS/LAMMPS dump whose BOX BOUNDS say pp pp "
                                           "pp, or a CSV bed with [packing] periodic_box_m)");
    BoundaryAssignment out;
    out.role.assign(packing.size(), NodeRole::free);
    if (packing.size() == 0) throw Error("boundary", "the packing is empty");
    out.role[0] = NodeRole::cold;
    out.summary.cold_count = 1;
    out.periodic_axis = spec.axis;
    return out;
  }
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
    const CrossSection section(packing, ax, column_m);
    auto side = [&](NodeRole role, LayerRule rule) {
      const bool hot = role == NodeRole::hot;
      const double layer = layer_of(hot, rule);
      std::vector<double> extreme;
      if (rule == LayerRule::surface) extreme = section.column_extremes(hot);
      std::vector<unsigned char> in(ps.size(), 0);
      for (std::size_t i = 0; i < ps.size(); ++i) {
        const double x = ps[i].position_m[ax];
        const double e = rule == LayerRule::surface ? extreme[i] : (hot ? lo : hi);
        in[i] = hot ? x <= e + layer : x >= e - layer;
      }
      return in;
    };
    // Automatic: the plane where its layer covers at least half the bed's footprint, else the surface;
    // the plane on a cross-section of fewer than three columns (a chain or a pillar).
    auto rule_for = [&](NodeRole role, std::vector<unsigned char>& plane_in) {
      if (spec.layer_rule != LayerRule::automatic) return spec.layer_rule;
      if (section.columns() < 3) return LayerRule::plane;
      plane_in = side(role, LayerRule::plane);
      return section.coverage(plane_in) >= min_layer_coverage ? LayerRule::plane : LayerRule::surface;
    };
    std::vector<unsigned char> hot_in, cold_in;
    out.summary.hot_rule = rule_for(NodeRole::hot, hot_in);
    out.summary.cold_rule = rule_for(NodeRole::cold, cold_in);
    out.summary.hot_layer_m = layer_of(true, out.summary.hot_rule);
    out.summary.cold_layer_m = layer_of(false, out.summary.cold_rule);
    // The plane sets already found stand; the others are found by their rule.
    if (hot_in.empty() || out.summary.hot_rule != LayerRule::plane) hot_in = side(NodeRole::hot, out.summary.hot_rule);
    if (cold_in.empty() || out.summary.cold_rule != LayerRule::plane)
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
    std::vector<unsigned char> is_hot(ps.size()), is_cold(ps.size());
    for (std::size_t i = 0; i < ps.size(); ++i)
      is_hot[i] = out.role[i] == NodeRole::hot, is_cold[i] = out.role[i] == NodeRole::cold;
    out.summary.hot_coverage = section.coverage(is_hot);
    out.summary.cold_coverage = section.coverage(is_cold);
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
