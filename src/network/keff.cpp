// k_eff from the steady heat flows.
#include "tpdnet/network/keff.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "base/format.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet {

namespace {

// A periodic cell under a mean gradient along `ax`: Q is the heat through the period's face, carried by
// the edges across it; k = Q L / (A dT) with L the period along the axis and A the face's area. The
// pinned node takes in nothing at steady state: what it does take in is the balance.
KeffResult periodic_keff(const Packing& packing, const Network& network, const std::vector<double>& rise_K, int ax,
                         int dimension) {
  if (network.is_part()) throw InternalError("k_eff", "a periodic network is solved whole");
  KeffResult out;
  out.dimension = dimension;
  double q = 0.0, q_contact = 0.0, q_gas = 0.0, q_liquid = 0.0, pinned_in = 0.0;
  for (const NetworkEdge& e : network.edges) {
    // Heat from i to the image of j it touches.
    const double drop = rise_K[static_cast<std::size_t>(e.i)] - rise_K[static_cast<std::size_t>(e.j)] +
                        e.crossing * network.period_jump_K;
    if (network.role[static_cast<std::size_t>(e.i)] == NodeRole::cold) pinned_in -= e.H.total_W_per_K() * drop;
    if (network.role[static_cast<std::size_t>(e.j)] == NodeRole::cold) pinned_in += e.H.total_W_per_K() * drop;
    if (e.crossing == 0) continue;
    q += e.crossing * e.H.total_W_per_K() * drop;
    q_contact += e.crossing * e.H.contact_W_per_K * drop;
    q_gas += e.crossing * e.H.gas_W_per_K * drop;
    q_liquid += e.crossing * e.H.liquid_W_per_K * drop;
  }
  if (!(q > 0.0))
    throw Error("network", "no chain of conducting contacts crosses the period along the axis (heat flow " +
                               detail::format_number(q, "%g") + " W)");
  const auto a = static_cast<std::size_t>(ax);
  out.length_m = packing.box.length_m[a];
  out.cross_section_m2 = packing.box.length_m[(a + 1) % 3] * packing.box.length_m[(a + 2) % 3];
  out.heat_flow_W = q;
  out.heat_flow_cold_W = -q;
  out.energy_balance = std::abs(pinned_in) / q;
  out.breakdown = {q_contact / q, q_gas / q, q_liquid / q};
  out.k_eff_W_per_mK = q * out.length_m / (out.cross_section_m2 * network.period_jump_K);
  return out;
}

}  // namespace

KeffResult compute_keff(const Packing& packing, const Network& network, const std::vector<double>& rise_K,
                        const BoundarySpec& spec, const BoundaryAssignment& boundary, int dimension,
                        const SumOverParts& sum_over_parts) {
  if (network.is_part() && !sum_over_parts) throw InternalError("k_eff", "a network part needs the sum over the parts");
  auto sum = [&](double* values, int count) {
    if (network.is_part()) sum_over_parts(values, count);
  };
  KeffResult out;
  const double dT = network.hot_K - network.cold_K;
  if (boundary.periodic_axis >= 0) return periodic_keff(packing, network, rise_K, boundary.periodic_axis, dimension);

  BoundaryHeatFlows flows = boundary_heat_flows(network, rise_K);
  double parts[5] = {flows.hot_W, flows.cold_W, flows.contact_W, flows.gas_W, flows.liquid_W};
  sum(parts, 5);
  flows = {parts[0], parts[1], parts[2], parts[3], parts[4]};
  const double q_hot = flows.hot_W, q_cold = flows.cold_W;
  out.heat_flow_W = q_hot;
  out.heat_flow_cold_W = q_cold;
  out.energy_balance =
      q_hot != 0.0 ? std::abs(q_hot + q_cold) / std::abs(q_hot) : std::numeric_limits<double>::infinity();
  if (q_hot != 0.0) out.breakdown = {flows.contact_W / q_hot, flows.gas_W / q_hot, flows.liquid_W / q_hot};

  // Bounding box of the spheres of the network's particles.
  const Box box = sphere_bounding_box(packing, network.particle);
  out.dimension = dimension;
  const Vec3& lo = box.lo;
  const Vec3& hi = box.hi;

  const int ax = spec.axis;
  if (spec.kind == BoundaryKind::slab) {
    double hot_sum = 0.0, cold_sum = 0.0;
    std::size_t hot_n = 0, cold_n = 0;
    for (std::size_t v = 0; v < network.node_count(); ++v) {
      const double x = packing.particles[static_cast<std::size_t>(network.particle[v])].position_m[ax];
      if (network.role[v] == NodeRole::hot) hot_sum += x, ++hot_n;
      if (network.role[v] == NodeRole::cold) cold_sum += x, ++cold_n;
    }
    out.length_m = cold_sum / static_cast<double>(cold_n) - hot_sum / static_cast<double>(hot_n);
    out.cross_section_m2 = 1.0;
    for (int d = 0; d < 3; ++d)
      if (d != ax) out.cross_section_m2 *= hi[d] - lo[d];
    out.k_eff_W_per_mK = q_hot * out.length_m / (out.cross_section_m2 * dT);
  } else {
    // Effective isotherm radii: the mean radial position of the Dirichlet particles that touch a free
    // particle (the layer the heat actually leaves from or enters): by the bed's contacts where the sets'
    // layers are marked (mark_set_layers), on each side that has such a particle; else by the network's edges.
    std::vector<unsigned char> by_edges(network.node_count(), 0);
    for (const auto& e : network.edges) {
      if (network.role[static_cast<std::size_t>(e.j)] == NodeRole::free) by_edges[static_cast<std::size_t>(e.i)] = 1;
      if (network.role[static_cast<std::size_t>(e.i)] == NodeRole::free) by_edges[static_cast<std::size_t>(e.j)] = 1;
    }
    // Each part counts its own nodes (whose edges it holds all of); the parts add up.
    // r_hot, n_hot, r_cold, n_cold by the contacts, then the same by the edges
    double sums[8] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    for (std::size_t v = 0; v < network.node_count(); ++v) {
      if (!network.owns(static_cast<int>(v)) || network.role[v] == NodeRole::free) continue;
      const auto particle = static_cast<std::size_t>(network.particle[v]);
      const double r = radial_distance_m(packing.particles[particle].position_m, boundary.axis_point_m, ax);
      const int side = network.role[v] == NodeRole::hot ? 0 : 2;
      if (!boundary.touches_free.empty() && boundary.touches_free[particle]) sums[side] += r, sums[side + 1] += 1.0;
      if (by_edges[v]) sums[4 + side] += r, sums[4 + side + 1] += 1.0;
    }
    sum(sums, 8);
    const bool hot_by_contacts = sums[1] > 0.0, cold_by_contacts = sums[3] > 0.0;
    const double r_hot = hot_by_contacts ? sums[0] : sums[4], n_hot = hot_by_contacts ? sums[1] : sums[5];
    const double r_cold = cold_by_contacts ? sums[2] : sums[6], n_cold = cold_by_contacts ? sums[3] : sums[7];
    if (n_hot == 0 || n_cold == 0)
      throw Error("coaxial k_eff", "no free particle lies between the hot core and the cold shell");
    out.inner_radius_m = r_hot / n_hot;
    out.outer_radius_m = r_cold / n_cold;
    if (!(out.outer_radius_m > out.inner_radius_m) || !(out.inner_radius_m > 0.0))
      throw Error("coaxial k_eff", "the effective radii of the hot core and cold shell are not ordered (R1 = " +
                                       detail::format_number(out.inner_radius_m, "%g") +
                                       " m, R2 = " + detail::format_number(out.outer_radius_m, "%g") + " m)");
    out.height_m = hi[ax] - lo[ax];
    out.k_eff_W_per_mK =
        q_hot * std::log(out.outer_radius_m / out.inner_radius_m) / (2.0 * std::numbers::pi * out.height_m * dT);
  }
  return out;
}

void mark_set_layers(BoundaryAssignment& assignment, const std::vector<Contact>& contacts) {
  assignment.touches_free.assign(assignment.role.size(), 0);
  for (const Contact& c : contacts) {
    const auto i = static_cast<std::size_t>(c.i), j = static_cast<std::size_t>(c.j);
    if (assignment.role[i] != NodeRole::free && assignment.role[j] == NodeRole::free) assignment.touches_free[i] = 1;
    if (assignment.role[j] != NodeRole::free && assignment.role[i] == NodeRole::free) assignment.touches_free[j] = 1;
  }
}

}  // namespace tpdnet
