// The conductance graph that every solver uses, as numbers: nodes are particles (capacity rho c V, a
// role: free, hot or cold), edges carry H_t and its parts; and the heat flows through its hot and cold
// sets. Built from a bed by bed_network.hpp; knows no physics.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace tpdnet {

enum class NodeRole : std::uint8_t { free, hot, cold };

// The parts of one contact's conductance, in W/K.
struct EdgeConductance {
  double contact_W_per_K = 0.0;
  double gas_W_per_K = 0.0;
  double liquid_W_per_K = 0.0;
  double total_W_per_K() const { return contact_W_per_K + gas_W_per_K + liquid_W_per_K; }
};

struct NetworkEdge {
  int i = 0;  // node indices
  int j = 0;
  EdgeConductance H;
  int contact = 0;  // index into the contact list the network was built from
  // A periodic network's edge across the period along the axis: j's image as i sees it lies `crossing`
  // periods up the axis (+1, -1), its temperature period_jump_K lower per period; 0 elsewhere.
  int crossing = 0;
};

struct PruneReport {
  std::size_t rattlers = 0;       // free particles with no conducting contact
  std::size_t clusters = 0;       // connected groups of 2+ free particles that touch no hot or cold node
  std::size_t particles = 0;      // all pruned particles (rattlers + cluster members)
  std::size_t zero_contacts = 0;  // contacts dropped because their conductance is zero
};

// One process's share of a network whose set-up is distributed over `parts` processes (mpirun): part p
// holds the nodes [first, end) whose free nodes are the p-th of `parts` even blocks of the free numbering
// (the AMG back end's rows), and only the edges with an end among them. Every node is known to every part.
struct NetworkPart {
  int parts = 1;
  int part = 0;
  bool operator==(const NetworkPart&) const = default;
};

struct Network {
  std::vector<int> particle;             // node -> particle index in the packing
  std::vector<NodeRole> role;            // node -> free, hot or cold
  std::vector<double> capacity_J_per_K;  // node -> rho c V
  std::vector<NetworkEdge> edges;        // all of them, or a part's (see `part`)
  double hot_K = 0.0;
  double cold_K = 0.0;
  // Periodic along an axis under a mean gradient: the temperature drop over one period (hot_K - cold_K);
  // one node is pinned as the cold set. 0 for a bed with hot and cold sets.
  double period_jump_K = 0.0;
  PruneReport pruned;
  NetworkPart part;
  // The nodes whose edges are all here, [owned_first, owned_end): every node unless the network is a part.
  int owned_first = 0;
  int owned_end = std::numeric_limits<int>::max();
  std::size_t part_bed_edges = 0;  // a part's count of the whole bed's edges

  std::size_t node_count() const { return particle.size(); }
  std::size_t free_count() const;
  bool is_part() const { return part.parts > 1; }
  bool owns(int node) const { return node >= owned_first && node < owned_end; }
  std::size_t bed_edge_count() const { return is_part() ? part_bed_edges : edges.size(); }
};

// Heat leaving the hot and the cold set, and the parts of the hot set's, for temperatures rise_K
// (T - T_cold per node). A part counts the edges whose lower node it owns, so that the parts' flows sum
// to the bed's.
struct BoundaryHeatFlows {
  double hot_W = 0.0;
  double cold_W = 0.0;
  double contact_W = 0.0;
  double gas_W = 0.0;
  double liquid_W = 0.0;
};
BoundaryHeatFlows boundary_heat_flows(const Network& network, const std::vector<double>& rise_K);

}  // namespace tpdnet
