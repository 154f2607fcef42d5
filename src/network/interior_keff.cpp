// The interior k_eff of a bounded bed (see interior_keff.hpp): a least-squares line through the free
// particles' temperatures against z (slab) or ln r (coaxial), away from the sets and walls.
#include "tpdnet/network/interior_keff.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "base/format.hpp"

namespace tpdnet {

InteriorKeff interior_keff(const Packing& packing, const Network& network, const std::vector<double>& rise_K,
                           const KeffResult& keff, const BoundarySpec& spec, const BoundaryAssignment& boundary,
                           double margin_diameters, const SumOverParts& sum_over_parts) {
  InteriorKeff out;
  if (boundary.periodic_axis >= 0) {
    out.note = "a periodic cell's k_eff is the bed's own";
    return out;
  }
  const int ax = spec.axis;
  const bool coaxial = spec.kind == BoundaryKind::coaxial;
  double mean_radius_m = 0.0;
  for (const auto& p : packing.particles) mean_radius_m += p.radius_m;
  mean_radius_m /= static_cast<double>(std::max<std::size_t>(packing.particles.size(), 1));
  // A lattice's layers sit exactly at the margin: a part in 1e9 of a diameter keeps them in.
  const double margin_m = margin_diameters * 2.0 * mean_radius_m * (1.0 - 1e-9);
  // The coordinate along the gradient: z for a slab, r for a coaxial bed.
  auto along = [&](const Vec3& x) { return coaxial ? radial_distance_m(x, boundary.axis_point_m, ax) : x[ax]; };
  // The sets' reach along the gradient: the interior lies between the set nearer each end, by a margin.
  double hot_lo = std::numeric_limits<double>::infinity(), hot_hi = -hot_lo, cold_lo = hot_lo, cold_hi = -hot_lo;
  for (std::size_t v = 0; v < network.node_count(); ++v) {
    if (network.role[v] == NodeRole::free) continue;
    const double s = along(packing.particles[static_cast<std::size_t>(network.particle[v])].position_m);
    if (network.role[v] == NodeRole::hot) hot_lo = std::min(hot_lo, s), hot_hi = std::max(hot_hi, s);
    if (network.role[v] == NodeRole::cold) cold_lo = std::min(cold_lo, s), cold_hi = std::max(cold_hi, s);
  }
  const bool hot_first = hot_hi < cold_lo;
  if (!hot_first && !(cold_hi < hot_lo)) {
    out.note = "the hot and cold sets overlap along the gradient: no interior between them";
    return out;
  }
  out.from_m = (hot_first ? hot_hi : cold_hi) + margin_m;
  out.to_m = (hot_first ? cold_lo : hot_lo) - margin_m;
  // Walls: a coaxial bed's ends along its axis; a slab's lateral sides.
  const Box box = sphere_bounding_box(packing, network.particle);
  auto near_wall = [&](const Vec3& x) {
    for (int d = 0; d < 3; ++d) {
      if (coaxial ? d != ax : d == ax) continue;
      if (keff.dimension == 2 && box.hi[d] - box.lo[d] < 4.0 * mean_radius_m) continue;  // a monolayer's depth
      if (x[d] - box.lo[d] < margin_m || box.hi[d] - x[d] < margin_m) return true;
    }
    return false;
  };
  // Least squares of T - T_cold against s (slab) or ln s (coaxial): n, sums of x, y, xx, xy, yy.
  double sums[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (std::size_t v = 0; v < network.node_count(); ++v) {
    if (network.role[v] != NodeRole::free || !network.owns(static_cast<int>(v))) continue;
    const Vec3& x = packing.particles[static_cast<std::size_t>(network.particle[v])].position_m;
    const double s = along(x);
    if (s < out.from_m || s > out.to_m || near_wall(x)) continue;
    const double u = coaxial ? std::log(s) : s, y = rise_K[v];
    sums[0] += 1.0, sums[1] += u, sums[2] += y, sums[3] += u * u, sums[4] += u * y, sums[5] += y * y;
  }
  if (sum_over_parts) sum_over_parts(sums, 6);
  const double n = sums[0];
  out.particles = static_cast<std::size_t>(n);
  if (n < 10.0 || !(out.to_m > out.from_m)) {
    out.note = "fewer than 10 free particles lie " + detail::format_number(margin_diameters, "%g") +
               " diameters from the sets and walls (" + detail::format_number(n, "%g") +
               "): no interior to fit; the bed is too thin for an interior k_eff";
    return out;
  }
  const double mu = sums[1] / n, my = sums[2] / n;
  const double sxx = sums[3] - n * mu * mu, sxy = sums[4] - n * mu * my, syy = sums[5] - n * my * my;
  if (!(sxx > 0.0)) {
    out.note = "the interior particles lie at one position along the gradient: no slope to fit";
    return out;
  }
  const double slope = sxy / sxx;  // K per m (slab) or K per unit ln r (coaxial)
  const double residual = std::max(0.0, syy - slope * sxy);
  const double slope_error = std::sqrt(residual / std::max(n - 2.0, 1.0) / sxx);
  const double q = 0.5 * (keff.heat_flow_W - keff.heat_flow_cold_W);
  const double denominator = coaxial ? 2.0 * std::numbers::pi * keff.height_m : keff.cross_section_m2;
  if (!(std::abs(slope) > 0.0) || !(denominator > 0.0)) {
    out.note = "no temperature gradient in the interior";
    return out;
  }
  out.k_eff_W_per_mK = q / (denominator * std::abs(slope));
  out.standard_error_W_per_mK = out.k_eff_W_per_mK * slope_error / std::abs(slope);
  out.available = true;
  out.note = std::string("heat flow over the mean gradient fitted to ") + std::to_string(out.particles) +
             " free particles " + detail::format_number(margin_diameters, "%g") +
             " diameters or more from the sets and walls (" + (coaxial ? "T against ln r" : "T against the axis") + ")";
  return out;
}

}  // namespace tpdnet
