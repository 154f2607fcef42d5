// Network assembly: capacities, pruning of rattlers and floating clusters, disconnected beds.
#include <gtest/gtest.h>

#include <numbers>

#include "test_support.hpp"
#include "tpdnet/error.hpp"
#include "tpdnet/packing.hpp"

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

}  // namespace
}  // namespace tpdnet::test
