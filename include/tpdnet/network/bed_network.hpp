// The network of a bed: particles become nodes (capacity from their material, role from the boundary
// sets), contacts and near pairs with their conductances become edges; unreachable parts are pruned.
#pragma once

#include <vector>

#include "tpdnet/bed/materials.hpp"
#include "tpdnet/bed/network.hpp"
#include "tpdnet/bed/packing.hpp"
#include "tpdnet/geometry/boundary.hpp"
#include "tpdnet/network/conductance.hpp"
#include "tpdnet/network/contacts.hpp"

namespace tpdnet {

// Builds the network, dropping zero-conductance contacts and pruning every connected component that
// holds no hot or cold node. Throws tpdnet::Error when no component joins the hot and the cold set.
// With `part` of several, the nodes and the pruning are the whole bed's but only the part's edges are kept.
Network build_network(const Packing& packing, const std::vector<const Solid*>& solids,
                      const std::vector<Contact>& contacts, const ContactConductances& conductances,
                      const BoundaryAssignment& boundary, double hot_K, double cold_K, NetworkPart part = {});

}  // namespace tpdnet
