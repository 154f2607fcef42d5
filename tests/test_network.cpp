// Network assembly: capacities, pruning of rattlers and floating clusters, disconnected beds.
#include <gtest/gtest.h>

#include <numbers>

#include "test_support.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/bed/packing.hpp"
#include "tpdnet/network/bed_network.hpp"
#include "tpdnet/network/keff.hpp"

namespace tpdnet::test {
namespace {

// A 3 x 3 x 4 simple cubic block (hot at z = 0, cold at the top), written with extra particles.
std::string block_csv(const std::string& extra_rows) {
  std::string csv = "x_m,y_m,z_m,radius_m\n";
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) csv += num(2e-3 * i) + "," + num(2e-3 * j) + "," + num(2e-3 * k) + ",1e-3\n";
  return csv + extra_rows;
}

const std::string file_scene = scene_text("block_file_uniform_force");

TEST(Pruning, RattlerAndFloatingClusterAreRemovedAndCounted) {
  TempDir dir;
  // A rattler beside the block (x = 10 mm, mid-height) and a floating pair of touching spheres.
  dir.write("bed.csv", block_csv("10e-3,2e-3,3e-3,1e-3\n20e-3,0,3e-3,1e-3\n22e-3,0,3e-3,1e-3\n"));
  const RunResult with_extras = run_text(file_scene, dir.path());
  dir.write("bed.csv", block_csv(""));
  const RunResult plain = run_text(file_scene, dir.path());
  ASSERT_TRUE(with_extras.ok() && plain.ok());
  EXPECT_EQ(with_extras.packing->size(), 39u);
  EXPECT_EQ(with_extras.network.pruned.particles, 3u);
  EXPECT_EQ(with_extras.network.pruned.rattlers, 1u);
  EXPECT_EQ(with_extras.network.pruned.clusters, 1u);
  EXPECT_EQ(with_extras.network.node_count(), 36u);
  // The extras sit inside the bounding box's height and do not touch the bed, but widen the box along
  // x: the heat flow must be the same as without them.
  EXPECT_NEAR(with_extras.keff.heat_flow_W / plain.keff.heat_flow_W, 1.0, 1e-12);
}

TEST(Pruning, DisconnectedBedIsAnErrorThatSaysSo) {
  TempDir dir;
  // Two blocks one above the other with a 1 mm gap: the hot and cold layers are not connected.
  std::string csv = "x_m,y_m,z_m,radius_m\n";
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 3; ++i) csv += num(2e-3 * i) + ",0," + num(2e-3 * k + (k >= 2 ? 1e-3 : 0.0)) + ",1e-3\n";
  dir.write("bed.csv", csv);
  try {
    run_text(file_scene, dir.path());
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("not connected"), std::string::npos) << e.what();
  }
}

TEST(Network, CapacitiesAreRhoCV) {
  const RunResult r = run_text(lattice_scene("sc", "[2, 2, 3]", 3e-3, 1.0, "z", "glass"));
  ASSERT_TRUE(r.ok());
  const double expected = 2600.0 * 800.0 * 4.0 / 3.0 * std::numbers::pi * 27e-9;
  for (double c : r.network.capacity_J_per_K) EXPECT_NEAR(c / expected, 1.0, 1e-14);
  EXPECT_EQ(r.network.edges.size(), r.contacts->size());
}

TEST(Network, ZeroForceContactsConductNothingAndAreReported) {
  TempDir dir;
  // Spheres that only touch (no overlap, no contact file, no uniform force) carry no Hertz force: the
  // bed does not conduct in vacuum, and the error says why.
  dir.write("bed.csv", block_csv(""));
  const std::string scene = scene_text("block_file_no_force");
  EXPECT_THROW(run_text(scene, dir.path()), Error);
}

// The parts of a distributed set-up, against the whole network they come from: the parts' node ranges tile
// the nodes and hold the even blocks of the free numbering, every edge is in the part of each end it
// has there, and the heat flows and k_eff summed over the parts are the whole network's. Three parts of a
// coaxial bed in air (its radii are sums over nodes), without MPI: the sum is done here.
TEST(Network, PartsTogetherAreTheWholeNetwork) {
  std::string text = lattice_scene("sc", "[9, 8, 4]", 1e-3, 2.0, "z");
  text.replace(text.find("kind = \"slab\""), 13, "kind = \"coaxial\"\nR1_m = 0.002\nR2_m = 0.007");
  text += "[fluid]\ngas = \"air\"\npressure_Pa = 1000\n";
  const Scene scene = parse_scene(text, "test.toml", ".");
  const RunResult whole = run_scene(scene, MaterialLibrary::builtin());
  ASSERT_TRUE(whole.ok()) << whole.failure();
  const Packing& packing = *whole.packing;
  const BoundaryAssignment boundary = assign_boundary(packing, scene.boundary);
  const MaterialLibrary materials = MaterialLibrary::builtin();
  const std::vector<const Solid*> solids{&materials.solid("ss304")};
  const Network& net = whole.network;
  const std::vector<Contact>& pairs = *whole.contacts;  // no near pairs in this model
  ASSERT_EQ(whole.conductances.per_contact.size(), pairs.size());
  constexpr int parts = 3;
  std::vector<Network> part;
  for (int p = 0; p < parts; ++p)
    part.push_back(build_network(packing, solids, pairs, whole.conductances, boundary, 310.0, 300.0, {parts, p}));

  std::vector<int> free_nodes;
  for (std::size_t v = 0; v < net.node_count(); ++v)
    if (net.role[v] == NodeRole::free) free_nodes.push_back(static_cast<int>(v));
  const auto free_n = static_cast<long long>(free_nodes.size());
  for (int p = 0; p < parts; ++p) {
    const Network& q = part[static_cast<std::size_t>(p)];
    EXPECT_EQ(q.particle, net.particle);
    EXPECT_EQ(q.role, net.role);
    EXPECT_EQ(q.bed_edge_count(), net.edges.size());
    EXPECT_EQ(q.owned_first, p == 0 ? 0 : part[static_cast<std::size_t>(p - 1)].owned_end);
    if (p == parts - 1) {
      EXPECT_EQ(q.owned_end, static_cast<int>(net.node_count()));
    }
    // Its free nodes are the p-th block of the natural free numbering.
    const auto first_row = static_cast<std::size_t>(free_n * p / parts),
               end_row = static_cast<std::size_t>(free_n * (p + 1) / parts);
    for (std::size_t row = 0; row < free_nodes.size(); ++row)
      EXPECT_EQ(q.owns(free_nodes[row]), row >= first_row && row < end_row) << "part " << p << ", free row " << row;
    for (const NetworkEdge& e : q.edges) EXPECT_TRUE(q.owns(e.i) || q.owns(e.j));
  }
  // Each whole-network edge is held by the part of each of its ends (once if both ends are in one part).
  std::vector<int> by_contact(pairs.size(), -1);
  for (std::size_t k = 0; k < net.edges.size(); ++k)
    by_contact[static_cast<std::size_t>(net.edges[k].contact)] = static_cast<int>(k);
  for (const Network& q : part) {
    for (const NetworkEdge& e : q.edges) {
      const int k = by_contact[static_cast<std::size_t>(e.contact)];
      ASSERT_GE(k, 0);
      EXPECT_EQ(e.i, net.edges[static_cast<std::size_t>(k)].i);
      EXPECT_EQ(e.j, net.edges[static_cast<std::size_t>(k)].j);
    }
  }
  std::vector<int> held(net.edges.size(), 0);
  for (const Network& q : part)
    for (const NetworkEdge& e : q.edges)
      ++held[static_cast<std::size_t>(by_contact[static_cast<std::size_t>(e.contact)])];
  for (std::size_t k = 0; k < net.edges.size(); ++k) {
    const NetworkEdge& e = net.edges[k];
    int expected = 0;
    for (const Network& q : part) expected += q.owns(e.i) || q.owns(e.j);
    EXPECT_EQ(held[k], expected);
    EXPECT_GE(held[k], 1);
  }

  // Flows and k_eff: each part's sums, added up over the parts by a first pass that records them.
  std::vector<std::vector<std::vector<double>>> recorded(parts);  // part -> call -> values
  // (A part's own sums may leave it without a hot or cold node that touches a free one: that error
  // comes after both sums, which is all this pass needs.)
  for (int p = 0; p < parts; ++p) {
    try {
      compute_keff(packing, part[static_cast<std::size_t>(p)], whole.steady.rise_K, scene.boundary, boundary, 3,
                   [&](double* v, int n) { recorded[static_cast<std::size_t>(p)].emplace_back(v, v + n); });
    } catch (const Error&) {
    }
    ASSERT_EQ(recorded[static_cast<std::size_t>(p)].size(), 2u);  // the flows, the coaxial radii's sums
  }
  std::vector<std::vector<double>> total = recorded[0];
  for (int p = 1; p < parts; ++p)
    for (std::size_t call = 0; call < total.size(); ++call)
      for (std::size_t i = 0; i < total[call].size(); ++i)
        total[call][i] += recorded[static_cast<std::size_t>(p)][call][i];
  const KeffResult reference = compute_keff(packing, net, whole.steady.rise_K, scene.boundary, boundary, 3);
  for (int p = 0; p < parts; ++p) {
    std::size_t call = 0;
    const KeffResult k = compute_keff(packing, part[static_cast<std::size_t>(p)], whole.steady.rise_K, scene.boundary,
                                      boundary, 3, [&](double* v, int n) {
                                        for (int i = 0; i < n; ++i) v[i] = total[call][static_cast<std::size_t>(i)];
                                        ++call;
                                      });
    EXPECT_NEAR(k.heat_flow_W / reference.heat_flow_W, 1.0, 1e-13);
    EXPECT_NEAR(k.heat_flow_cold_W / reference.heat_flow_cold_W, 1.0, 1e-13);
    EXPECT_NEAR(k.inner_radius_m / reference.inner_radius_m, 1.0, 1e-13);
    EXPECT_NEAR(k.outer_radius_m / reference.outer_radius_m, 1.0, 1e-13);
    EXPECT_NEAR(k.k_eff_W_per_mK / reference.k_eff_W_per_mK, 1.0, 1e-13);
    EXPECT_NEAR(k.breakdown.gas, reference.breakdown.gas, 1e-13);
  }
  EXPECT_NEAR(reference.k_eff_W_per_mK / whole.keff.k_eff_W_per_mK, 1.0, 1e-14);
  // A part alone cannot give k_eff.
  EXPECT_THROW(compute_keff(packing, part[0], whole.steady.rise_K, scene.boundary, boundary, 3), InternalError);
}

}  // namespace
}  // namespace tpdnet::test
