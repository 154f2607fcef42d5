// The spatial index against brute force: candidate pairs, periodic minimum images, incremental
// insertion with neighbourhood queries, far-flung points, and the pair sort.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>

#include "tpdnet/base/error.hpp"
#include "tpdnet/base/spatial_index.hpp"

namespace tpdnet::test {
namespace {

std::vector<Point3> random_points(std::size_t n, const Point3& size, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<Point3> p(n);
  for (auto& x : p)
    for (int d = 0; d < 3; ++d) x[d] = std::uniform_real_distribution<double>(0.0, size[d])(rng);
  return p;
}

double distance(const PeriodicBox& box, const Point3& a, const Point3& b) {
  const Point3 d = box.displacement(a, b);
  return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

using PairSet = std::set<std::pair<int, int>>;

PairSet brute_pairs(const std::vector<Point3>& p, double cut, const PeriodicBox& box) {
  PairSet out;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      if (distance(box, p[i], p[j]) < cut) out.insert({static_cast<int>(i), static_cast<int>(j)});
  return out;
}

PairSet grid_pairs(const std::vector<Point3>& p, double cut, const PeriodicBox& box) {
  PairSet out;
  std::size_t candidates = 0;
  CellGrid(p, cut, box).for_each_candidate_pair([&](int i, int j) {
    EXPECT_LT(i, j);
    ++candidates;
    if (distance(box, p[static_cast<std::size_t>(i)], p[static_cast<std::size_t>(j)]) < cut) {
      EXPECT_TRUE(out.insert({i, j}).second) << "pair (" << i << ", " << j << ") emitted twice";
    }
  });
  return out;
}

TEST(SpatialIndex, CandidatePairsCoverEveryPairWithinTheCell) {
  for (unsigned seed : {1u, 2u}) {
    const auto p = random_points(1500, {0.1, 0.07, 0.05}, seed);
    const PairSet brute = brute_pairs(p, 6e-3, {});
    ASSERT_GT(brute.size(), 500u);
    EXPECT_EQ(grid_pairs(p, 6e-3, {}), brute);
    // Flat (one layer) and one point: no pair lost, none invented.
    auto flat = p;
    for (auto& x : flat) x[2] = 0.0;
    EXPECT_EQ(grid_pairs(flat, 4e-3, {}), brute_pairs(flat, 4e-3, {}));
    EXPECT_TRUE(grid_pairs({p[0]}, 4e-3, {}).empty());
  }
}

TEST(SpatialIndex, FarFlungPointsNeedNoMemoryForTheEmptySpace) {
  std::vector<Point3> p = random_points(200, {0.01, 0.01, 0.01}, 3);
  p.push_back({1e6, -1e6, 3e5});  // a sparse bed: a dense grid over this would hold 1e27 cells
  p.push_back({1e6 + 1e-3, -1e6, 3e5});
  const PairSet pairs = grid_pairs(p, 2e-3, {});
  EXPECT_EQ(pairs, brute_pairs(p, 2e-3, {}));
  EXPECT_TRUE(pairs.count({200, 201}));
  EXPECT_THROW(CellGrid(std::vector<Point3>{{0, 0, 0}, {1e9, 0, 0}}, 1e-6), Error);  // beyond 2^40 cells
}

TEST(SpatialIndex, PeriodicAxesUseTheMinimumImage) {
  PeriodicBox box;
  box.periodic = {true, true, false};
  box.lo_m = {-0.02, 0.0, 0.0};
  box.length_m = {0.05, 0.03, 0.0};
  auto p = random_points(1200, {0.05, 0.03, 0.04}, 4);
  for (auto& x : p) x[0] -= 0.02;
  const PairSet brute = brute_pairs(p, 4e-3, box);
  std::size_t across = 0;
  for (const auto& [i, j] : brute)
    across += std::abs(p[static_cast<std::size_t>(i)][0] - p[static_cast<std::size_t>(j)][0]) > 0.025;
  ASSERT_GT(across, 5u);  // the test must see pairs across the periodic boundary
  EXPECT_EQ(grid_pairs(p, 4e-3, box), brute);
  // A periodic axis only 2 to 3 cells long is one cell (every pair a candidate, none twice).
  EXPECT_EQ(grid_pairs(p, 1.2e-2, box), brute_pairs(p, 1.2e-2, box));
  // Shorter than two search distances: the minimum image is ambiguous.
  EXPECT_THROW(CellGrid(p, 0.02, box), Error);
}

TEST(SpatialIndex, InsertedPointsAreFoundByNeighbourhoodQueries) {
  const auto p = random_points(800, {0.04, 0.04, 0.04}, 5);
  const auto q = random_points(300, {0.04, 0.04, 0.04}, 6);
  CellGrid grid(3e-3, {-1.0, 2.0, 0.5});  // any origin: the cells are hashed
  for (const auto& x : p) grid.insert(x);
  const CellGrid built(p, 3e-3);
  for (const auto& x : q) {
    std::set<int> found, found_built, brute;
    grid.for_each_candidate_near(x, [&](int j) {
      if (distance({}, x, p[static_cast<std::size_t>(j)]) < 3e-3) {
        EXPECT_TRUE(found.insert(j).second);
      }
    });
    built.for_each_candidate_near(x, [&](int j) {
      if (distance({}, x, p[static_cast<std::size_t>(j)]) < 3e-3) found_built.insert(j);
    });
    for (std::size_t j = 0; j < p.size(); ++j)
      if (distance({}, x, p[j]) < 3e-3) brute.insert(static_cast<int>(j));
    EXPECT_EQ(found, brute);
    EXPECT_EQ(found_built, brute);
  }
  EXPECT_GT(grid.occupied_cells(), 100u);
}

TEST(SpatialIndex, SortByPairOrdersByFirstThenSecond) {
  std::vector<std::pair<int, int>> v{{3, 1}, {0, 9}, {3, 0}, {1, 2}, {0, 4}};
  sort_by_pair(
      v, 4, [](const auto& x) { return x.first; }, [](const auto& x) { return x.second; });
  const std::vector<std::pair<int, int>> expected{{0, 4}, {0, 9}, {1, 2}, {3, 0}, {3, 1}};
  EXPECT_EQ(v, expected);
}

}  // namespace
}  // namespace tpdnet::test
