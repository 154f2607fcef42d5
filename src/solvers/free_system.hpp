// Private: the heat operator: the network restricted to its free nodes, in the unknowns theta = T - T_cold, as
// L_ff (lower CSC), the couplings to the hot and cold sets (L_fb, edge by edge) with the right-hand side
// b = -L_fb theta_b, and the free nodes' capacities: C dtheta/dt = b - L_ff theta. The steady solve,
// CVODE and the explicit update all use it. The pattern is built once; fill() refills values.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "tpdnet/bed/network.hpp"
#include "tpdnet/solvers/sparse_spd_solver.hpp"
#include "tpdnet/solvers/steady.hpp"

namespace tpdnet {

// One edge from a free node to a hot or cold node.
struct BoundaryCoupling {
  int free = 0;  // free index
  NodeRole set = NodeRole::hot;
  double H_W_per_K = 0.0;
};

class FreeSystem {
 public:
  explicit FreeSystem(const Network& network, FreeOrdering ordering = FreeOrdering::natural);
  // Values of L_ff, b and capacities from `network`, which must have the topology given at construction.
  void fill(const Network& network);

  const SymmetricCsc& matrix() const { return matrix_; }
  const std::vector<double>& rhs() const { return rhs_; }
  const std::vector<double>& capacity_J_per_K() const { return capacity_; }
  const std::vector<BoundaryCoupling>& boundary_couplings() const { return couplings_; }
  double hot_rise_K() const { return hot_rise_K_; }  // theta of the hot set, T_hot - T_cold
  // The net heat flowing into each free node, b - L_ff theta (W), for theta on the free nodes.
  void heat_inflow_W(const double* theta, double* inflow_W) const;
  const std::vector<int>& free_nodes() const { return free_nodes_; }    // free index -> node
  int free_index(std::size_t node) const { return free_index_[node]; }  // -1 for Dirichlet nodes
  std::size_t size() const { return free_nodes_.size(); }
  // theta per network node from theta on the free nodes (Dirichlet nodes at Delta T or 0).
  std::vector<double> expand(const Network& network, const std::vector<double>& theta_free) const;

 private:
  std::vector<int> free_index_;
  std::vector<int> free_nodes_;
  std::vector<int> edge_slot_;      // edge -> position of its off-diagonal entry, or -1
  std::vector<int> edge_coupling_;  // edge -> index into couplings_, or -1
  std::vector<BoundaryCoupling> couplings_;
  double hot_rise_K_ = 0.0;
  std::size_t edge_count_ = 0;
  SymmetricCsc matrix_;
  std::vector<double> rhs_;
  std::vector<double> capacity_;
};

}  // namespace tpdnet
