// Network assembly from a bed, with pruning (union-find over conducting contacts).
#include "tpdnet/network/bed_network.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "tpdnet/base/error.hpp"

namespace tpdnet {

namespace {

class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t find(std::size_t x) {
    while (parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void join(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }

 private:
  std::vector<std::size_t> parent_;
};

}  // namespace

Network build_network(const Packing& packing, const std::vector<const Solid*>& solids,
                      const std::vector<Contact>& contacts, const ContactConductances& conductances,
                      const BoundaryAssignment& boundary, double hot_K, double cold_K, NetworkPart part) {
  const std::size_t n = packing.size();
  Network net;
  net.hot_K = hot_K;
  net.cold_K = cold_K;

  DisjointSets sets(n);
  std::vector<int> degree(n, 0);
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    if (!(conductances.per_contact[k].total_W_per_K() > 0.0)) {
      ++net.pruned.zero_contacts;
      continue;
    }
    sets.join(static_cast<std::size_t>(contacts[k].i), static_cast<std::size_t>(contacts[k].j));
    ++degree[static_cast<std::size_t>(contacts[k].i)];
    ++degree[static_cast<std::size_t>(contacts[k].j)];
  }

  // A component is kept when it holds a Dirichlet node; the run needs one that holds both kinds.
  std::vector<unsigned char> has_hot(n, 0), has_cold(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t root = sets.find(i);
    has_hot[root] |= boundary.role[i] == NodeRole::hot;
    has_cold[root] |= boundary.role[i] == NodeRole::cold;
  }
  bool connected = false;
  const bool periodic = boundary.periodic_axis >= 0;
  std::vector<int> node_of(n, -1);
  std::vector<unsigned char> counted_cluster(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t root = sets.find(i);
    connected = connected || (has_hot[root] && has_cold[root]) || (periodic && has_cold[root]);
    if (has_hot[root] || has_cold[root]) {
      node_of[i] = static_cast<int>(net.particle.size());
      net.particle.push_back(static_cast<int>(i));
      net.role.push_back(boundary.role[i]);
      const Particle& p = packing.particles[i];
      const Solid& s = *solids[static_cast<std::size_t>(p.material)];
      const double volume = sphere_volume_m3(p.radius_m);
      net.capacity_J_per_K.push_back(s.density_kg_per_m3 * s.heat_capacity_J_per_kgK * volume);
    } else {
      ++net.pruned.particles;
      if (degree[i] == 0) {
        ++net.pruned.rattlers;
      } else if (!counted_cluster[root]) {
        counted_cluster[root] = 1;
        ++net.pruned.clusters;
      }
    }
  }
  if (!connected)
    throw Error("network", "the hot and cold sets are not connected by any chain of conducting contacts (" +
                               std::to_string(boundary.summary.hot_count) + " hot, " +
                               std::to_string(boundary.summary.cold_count) + " cold particles, " +
                               std::to_string(contacts.size()) + " contacts)");

  if (part.parts > 1) {
    if (part.part < 0 || part.part >= part.parts)
      throw InternalError(
          "network", "part " + std::to_string(part.part) + " of " + std::to_string(part.parts) + " does not exist");
    // The part's block of free rows, [F p / P, F (p + 1) / P) as the AMG back end splits them, and the nodes
    // from its first free node to the next part's (the first part from node 0, the last to the end).
    std::vector<int> free_nodes;
    for (std::size_t v = 0; v < net.role.size(); ++v)
      if (net.role[v] == NodeRole::free) free_nodes.push_back(static_cast<int>(v));
    const auto free_n = static_cast<long long>(free_nodes.size());
    auto first_node_of_block = [&](int p) {
      if (p == 0) return 0;
      if (p == part.parts) return static_cast<int>(net.node_count());
      const auto row = static_cast<std::size_t>(free_n * p / part.parts);
      return row < free_nodes.size() ? free_nodes[row] : static_cast<int>(net.node_count());
    };
    net.part = part;
    net.owned_first = first_node_of_block(part.part);
    net.owned_end = first_node_of_block(part.part + 1);
  }
  const std::size_t conducting = contacts.size() - net.pruned.zero_contacts;  // at most the bed's edges
  net.edges.reserve(part.parts > 1 ? conducting / static_cast<std::size_t>(part.parts) + conducting / 16 : conducting);
  std::size_t bed_edges = 0;
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const EdgeConductance& H = conductances.per_contact[k];
    if (!(H.total_W_per_K() > 0.0)) continue;
    const int a = node_of[static_cast<std::size_t>(contacts[k].i)];
    const int b = node_of[static_cast<std::size_t>(contacts[k].j)];
    if (a < 0) continue;  // pruned component (both ends are in it)
    ++bed_edges;
    if (!net.owns(a) && !net.owns(b)) continue;  // another part's
    NetworkEdge edge{a, b, H, static_cast<int>(k)};
    if (periodic) {
      // Which image of j the contact is with: the minimum image's shift along the axis, in periods.
      const auto ax = static_cast<std::size_t>(boundary.periodic_axis);
      const Vec3& xi = packing.particles[static_cast<std::size_t>(contacts[k].i)].position_m;
      const Vec3& xj = packing.particles[static_cast<std::size_t>(contacts[k].j)].position_m;
      const double shift = (packing.box.displacement(xi, xj)[ax] - (xj[ax] - xi[ax])) / packing.box.length_m[ax];
      edge.crossing = static_cast<int>(std::lround(shift));
    }
    net.edges.push_back(edge);
  }
  if (periodic) net.period_jump_K = hot_K - cold_K;
  net.part_bed_edges = part.parts > 1 ? bed_edges : 0;
  return net;
}

}  // namespace tpdnet
