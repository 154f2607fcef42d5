// Free-node assembly of the network.
#include "solvers/free_system.hpp"

#include <algorithm>

#include "tpdnet/base/error.hpp"

namespace tpdnet {

FreeOrdering free_ordering_from_string(std::string_view name) {
  if (name == "natural") return FreeOrdering::natural;
  if (name == "rcm") return FreeOrdering::rcm;
  throw Error("ordering \"" + std::string(name) + "\"", "unknown ordering (known: natural, rcm)");
}
std::string to_string(FreeOrdering ordering) { return ordering == FreeOrdering::natural ? "natural" : "rcm"; }

namespace {

// Reverse Cuthill-McKee order of the free nodes (Cuthill & McKee 1969; George & Liu 1981, ch. 4): per
// connected component, breadth-first from a pseudo-peripheral node, neighbours by increasing degree.
std::vector<int> rcm_order(const Network& network, const std::vector<int>& natural_index, int nf) {
  std::vector<int> degree(static_cast<std::size_t>(nf), 0);
  for (const auto& e : network.edges) {
    const int a = natural_index[static_cast<std::size_t>(e.i)], b = natural_index[static_cast<std::size_t>(e.j)];
    if (a >= 0 && b >= 0 && a != b) ++degree[a], ++degree[b];
  }
  std::vector<int> start(static_cast<std::size_t>(nf) + 1, 0);
  for (int v = 0; v < nf; ++v) start[v + 1] = start[v] + degree[v];
  std::vector<int> adj(static_cast<std::size_t>(start.back())), fill(start.begin(), start.end() - 1);
  for (const auto& e : network.edges) {
    const int a = natural_index[static_cast<std::size_t>(e.i)], b = natural_index[static_cast<std::size_t>(e.j)];
    if (a >= 0 && b >= 0 && a != b) adj[fill[a]++] = b, adj[fill[b]++] = a;
  }
  // Each list by (degree, index): a few entries, so by insertion.
  auto before = [&](int x, int y) { return degree[x] != degree[y] ? degree[x] < degree[y] : x < y; };
  for (int v = 0; v < nf; ++v)
    for (int k = start[v] + 1; k < start[v + 1]; ++k) {
      const int x = adj[k];
      int m = k;
      for (; m > start[v] && before(x, adj[m - 1]); --m) adj[m] = adj[m - 1];
      adj[m] = x;
    }
  // Breadth-first searches over preallocated queues: the order itself for the recorded one.
  std::vector<int> order(static_cast<std::size_t>(nf)), probe(static_cast<std::size_t>(nf));
  std::vector<char> seen(static_cast<std::size_t>(nf), 0);
  std::vector<int> level(static_cast<std::size_t>(nf), -1);
  std::size_t placed = 0;
  auto bfs = [&](int root, int* queue) {  // fills queue from its start; returns the count reached
    std::size_t tail = 0;
    queue[tail++] = root;
    level[root] = 0;
    for (std::size_t q = 0; q < tail; ++q) {
      const int v = queue[q];
      for (int k = start[v]; k < start[v + 1]; ++k)
        if (level[adj[k]] < 0) level[adj[k]] = level[v] + 1, queue[tail++] = adj[k];
    }
    for (std::size_t q = 0; q < tail; ++q) level[queue[q]] = -1;
    return tail;
  };
  for (int v = 0; v < nf; ++v) {
    if (seen[v]) continue;
    const std::size_t reached = bfs(v, probe.data());  // one sweep towards the periphery: its last node
    const std::size_t count = bfs(probe[reached - 1], order.data() + placed);
    for (std::size_t q = placed; q < placed + count; ++q) seen[order[q]] = 1;
    placed += count;
  }
  std::reverse(order.begin(), order.end());
  return order;
}

}  // namespace

FreeSystem::FreeSystem(const Network& network, FreeOrdering ordering) {
  const std::size_t n = network.node_count();
  free_index_.assign(n, -1);
  for (std::size_t v = 0; v < n; ++v)
    if (network.role[v] == NodeRole::free) {
      free_index_[v] = static_cast<int>(free_nodes_.size());
      free_nodes_.push_back(static_cast<int>(v));
    }
  const int nf = static_cast<int>(free_nodes_.size());
  if (ordering == FreeOrdering::rcm && nf > 1) {
    const std::vector<int> order = rcm_order(network, free_index_, nf);  // new position -> natural free index
    std::vector<int> nodes(static_cast<std::size_t>(nf));
    for (int p = 0; p < nf; ++p) nodes[p] = free_nodes_[order[p]];
    free_nodes_ = std::move(nodes);
    for (int p = 0; p < nf; ++p) free_index_[static_cast<std::size_t>(free_nodes_[p])] = p;
  }
  edge_count_ = network.edges.size();

  // Lower-triangle pattern: column c holds c itself and every free neighbour r > c. Counted, placed,
  // then each column sorted and any repeated row dropped, in one array.
  std::vector<int> start(static_cast<std::size_t>(nf) + 1, 0);
  for (int c = 0; c < nf; ++c) start[static_cast<std::size_t>(c) + 1] = 1;
  for (const auto& e : network.edges) {
    const int a = free_index_[static_cast<std::size_t>(e.i)], b = free_index_[static_cast<std::size_t>(e.j)];
    if (a >= 0 && b >= 0 && a != b) ++start[static_cast<std::size_t>(std::min(a, b)) + 1];
  }
  for (int c = 0; c < nf; ++c) start[static_cast<std::size_t>(c) + 1] += start[static_cast<std::size_t>(c)];
  std::vector<int> rows(static_cast<std::size_t>(start.back()));
  std::vector<int> next(start.begin(), start.end() - 1);
  for (int c = 0; c < nf; ++c) rows[static_cast<std::size_t>(next[static_cast<std::size_t>(c)]++)] = c;
  for (const auto& e : network.edges) {
    const int a = free_index_[static_cast<std::size_t>(e.i)], b = free_index_[static_cast<std::size_t>(e.j)];
    if (a >= 0 && b >= 0 && a != b)
      rows[static_cast<std::size_t>(next[static_cast<std::size_t>(std::min(a, b))]++)] = std::max(a, b);
  }
  matrix_.n = nf;
  matrix_.col_ptr.assign(static_cast<std::size_t>(nf) + 1, 0);
  std::size_t kept = 0;
  for (int c = 0; c < nf; ++c) {
    const auto first = rows.begin() + start[static_cast<std::size_t>(c)];
    const auto last = rows.begin() + start[static_cast<std::size_t>(c) + 1];
    std::sort(first + 1, last);
    const auto end = std::unique(first + 1, last);
    for (auto it = first; it != end; ++it) rows[kept++] = *it;  // kept never passes it
    matrix_.col_ptr[static_cast<std::size_t>(c) + 1] = static_cast<int>(kept);
  }
  rows.resize(kept);
  matrix_.row_index = std::move(rows);
  matrix_.values.assign(matrix_.row_index.size(), 0.0);

  edge_slot_.assign(edge_count_, -1);
  for (std::size_t k = 0; k < edge_count_; ++k) {
    const auto& e = network.edges[k];
    const int a = free_index_[static_cast<std::size_t>(e.i)], b = free_index_[static_cast<std::size_t>(e.j)];
    if (a < 0 || b < 0 || a == b) continue;
    const int c = std::min(a, b), r = std::max(a, b);
    const auto first = matrix_.row_index.begin() + matrix_.col_ptr[static_cast<std::size_t>(c)];
    const auto last = matrix_.row_index.begin() + matrix_.col_ptr[static_cast<std::size_t>(c) + 1];
    edge_slot_[k] = static_cast<int>(std::lower_bound(first + 1, last, r) - matrix_.row_index.begin());
  }
  edge_coupling_.assign(edge_count_, -1);
  for (std::size_t k = 0; k < edge_count_; ++k) {
    const auto& e = network.edges[k];
    const int a = free_index_[static_cast<std::size_t>(e.i)], b = free_index_[static_cast<std::size_t>(e.j)];
    if ((a >= 0) == (b >= 0)) continue;
    edge_coupling_[k] = static_cast<int>(couplings_.size());
    couplings_.push_back({a >= 0 ? a : b, network.role[static_cast<std::size_t>(a >= 0 ? e.j : e.i)], 0.0});
  }
  fill(network);
}

void FreeSystem::fill(const Network& network) {
  if (network.edges.size() != edge_count_ || network.node_count() != free_index_.size())
    throw InternalError("free system", "network topology differs from the one the problem was built for");
  std::fill(matrix_.values.begin(), matrix_.values.end(), 0.0);
  rhs_.assign(free_nodes_.size(), 0.0);
  capacity_.resize(free_nodes_.size());
  for (std::size_t f = 0; f < free_nodes_.size(); ++f)
    capacity_[f] = network.capacity_J_per_K[static_cast<std::size_t>(free_nodes_[f])];
  const double dT = network.hot_K - network.cold_K;
  hot_rise_K_ = dT;
  for (std::size_t k = 0; k < edge_count_; ++k) {
    const auto& e = network.edges[k];
    const double H = e.H.total_W_per_K();
    const int a = free_index_[static_cast<std::size_t>(e.i)], b = free_index_[static_cast<std::size_t>(e.j)];
    if (a >= 0) matrix_.values[static_cast<std::size_t>(matrix_.col_ptr[static_cast<std::size_t>(a)])] += H;
    if (b >= 0) matrix_.values[static_cast<std::size_t>(matrix_.col_ptr[static_cast<std::size_t>(b)])] += H;
    if (edge_slot_[k] >= 0) {
      matrix_.values[static_cast<std::size_t>(edge_slot_[k])] -= H;
    } else if (edge_coupling_[k] >= 0) {
      BoundaryCoupling& c = couplings_[static_cast<std::size_t>(edge_coupling_[k])];
      c.H_W_per_K = H;
      if (c.set == NodeRole::hot) rhs_[static_cast<std::size_t>(c.free)] += H * dT;
    }
    if (e.crossing != 0) {
      // Across the period the neighbour's image lies `crossing` periods up the axis, that many jumps colder.
      const double jump_W = H * e.crossing * network.period_jump_K;
      if (a >= 0) rhs_[static_cast<std::size_t>(a)] -= jump_W;
      if (b >= 0) rhs_[static_cast<std::size_t>(b)] += jump_W;
    }
  }
}

void FreeSystem::heat_inflow_W(const double* theta, double* inflow_W) const {
  matrix_.multiply(theta, inflow_W);
  for (std::size_t i = 0; i < rhs_.size(); ++i) inflow_W[i] = rhs_[i] - inflow_W[i];
}

std::vector<double> FreeSystem::expand(const Network& network, const std::vector<double>& theta_free) const {
  const double dT = network.hot_K - network.cold_K;
  std::vector<double> theta(network.node_count());
  for (std::size_t v = 0; v < theta.size(); ++v) {
    const int f = free_index_[v];
    theta[v] = f >= 0 ? theta_free[static_cast<std::size_t>(f)] : (network.role[v] == NodeRole::hot ? dT : 0.0);
  }
  return theta;
}

}  // namespace tpdnet
