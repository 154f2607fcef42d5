// The network's counts and its boundary heat flows.
#include "tpdnet/bed/network.hpp"

#include <algorithm>

namespace tpdnet {

std::size_t Network::free_count() const {
  return static_cast<std::size_t>(std::count(role.begin(), role.end(), NodeRole::free));
}

BoundaryHeatFlows boundary_heat_flows(const Network& network, const std::vector<double>& rise_K) {
  // An edge from a hot node to a cold node counts in both sets; an edge inside one set carries nothing.
  BoundaryHeatFlows f;
  for (const auto& e : network.edges) {
    const NodeRole ri = network.role[static_cast<std::size_t>(e.i)], rj = network.role[static_cast<std::size_t>(e.j)];
    if (ri == rj || !network.owns(std::min(e.i, e.j))) continue;
    const double drop = rise_K[static_cast<std::size_t>(e.i)] - rise_K[static_cast<std::size_t>(e.j)];  // i -> j
    auto leave = [&](NodeRole from, double sign) {
      const double d = sign * drop;
      if (from == NodeRole::hot) {
        f.hot_W += e.H.total_W_per_K() * d;
        f.contact_W += e.H.contact_W_per_K * d;
        f.gas_W += e.H.gas_W_per_K * d;
        f.liquid_W += e.H.liquid_W_per_K * d;
      } else if (from == NodeRole::cold) {
        f.cold_W += e.H.total_W_per_K() * d;
      }
    };
    leave(ri, 1.0);
    leave(rj, -1.0);
  }
  return f;
}

}  // namespace tpdnet
