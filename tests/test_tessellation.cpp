// The radical (Laguerre) tessellation against what it must be: a periodic sc lattice's cells are its
// cubes; a random polydisperse bed's cells fill the box, and every face lies on its pair's radical
// plane, perpendicular to the centre line (what makes k A / d exact for a uniform medium).
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "tpdnet/base/error.hpp"
#include "tpdnet/bed/packing.hpp"
#include "tpdnet/tessellation/laguerre.hpp"

namespace {

using namespace tpdnet;
using namespace tpdnet::tessellation;

TEST(Laguerre, PeriodicSimpleCubicCellsAreItsCubes) {
  const Packing p = make_periodic_lattice(LatticeKind::sc, {3, 3, 3}, 1e-3, "ss304", 2.2e-3);
  Region region;
  for (int d = 0; d < 3; ++d) {
    region.box.lo[d] = p.box.lo_m[static_cast<std::size_t>(d)];
    region.box.hi[d] = region.box.lo[d] + p.box.length_m[static_cast<std::size_t>(d)];
    region.periodic[static_cast<std::size_t>(d)] = true;
  }
  const LaguerreTessellation t = laguerre_tessellation(p, region);
  ASSERT_EQ(t.cells, 27u);
  const double a = 2.2e-3;
  for (const double v : t.volume_m3) EXPECT_NEAR(v / (a * a * a), 1.0, 1e-12);
  ASSERT_EQ(t.faces.size(), 81u);  // 27 cells x 6 faces, each pair once
  for (const auto& f : t.faces) {
    EXPECT_GE(f.j, 0);
    EXPECT_NEAR(f.area_m2 / (a * a), 1.0, 1e-12);
    EXPECT_NEAR(f.distance_i_m / (0.5 * a), 1.0, 1e-12);
    EXPECT_NEAR(f.centre_distance_m / a, 1.0, 1e-12);
  }
}

// `count` spheres of radii 0.3-0.7 mm at uniformly random centres in the box [0, size_m], and that box.
std::pair<Packing, Region> random_polydisperse(int count, const Vec3& size_m, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Packing p;
  p.material_names = {"glass"};
  for (int k = 0; k < count; ++k)
    p.particles.push_back({{size_m[0] * u(rng), size_m[1] * u(rng), size_m[2] * u(rng)}, 3e-4 + 4e-4 * u(rng), 0});
  Region region;
  region.box.lo = {0.0, 0.0, 0.0};
  region.box.hi = {size_m[0], size_m[1], size_m[2]};
  return {p, region};
}

TEST(Laguerre, PolydisperseCellsFillTheBoxOnRadicalPlanes) {
  const auto [p, region] = random_polydisperse(300, {0.01, 0.01, 0.02}, 7);
  const LaguerreTessellation t = laguerre_tessellation(p, region);
  double total = 0.0;
  for (const double v : t.volume_m3) total += v;
  EXPECT_NEAR(total / region.box.volume(), 1.0, 1e-10);
  int pairs = 0, walls = 0;
  for (const auto& f : t.faces) {
    if (f.j < 0) {
      ++walls;
      continue;
    }
    ++pairs;
    const Particle& a = p.particles[static_cast<std::size_t>(f.i)];
    const Particle& b = p.particles[static_cast<std::size_t>(f.j)];
    Vec3 d{};
    for (int k = 0; k < 3; ++k) d[k] = (b.position_m[k] - a.position_m[k]) / f.centre_distance_m;
    // The face's normal is the centre line's direction, and each vertex has equal power to both spheres.
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(f.normal[k], d[k], 1e-9);
    for (const Vec3& v : f.polygon_m) {
      double pa = -a.radius_m * a.radius_m, pb = -b.radius_m * b.radius_m;
      for (int k = 0; k < 3; ++k)
        pa += (v[k] - a.position_m[k]) * (v[k] - a.position_m[k]),
            pb += (v[k] - b.position_m[k]) * (v[k] - b.position_m[k]);
      EXPECT_NEAR(pa, pb, 1e-15);  // m^2, against distances squared of ~1e-5
    }
    EXPECT_GT(f.area_m2, 0.0);
  }
  EXPECT_GT(pairs, 600);
  EXPECT_GT(walls, 100);
}

TEST(Laguerre, TwoThreadsGiveTheOneThreadsFacesBitForBit) {
  // The cells are computed in parallel (a voro++ container per thread) and gathered in the serial loop's order:
  // the faces, their order and every number in them must not depend on the thread count (the suite otherwise
  // runs on one thread). 1500 polydisperse spheres, periodic along x and y.
  auto [p, region] = random_polydisperse(1500, {0.02, 0.02, 0.02}, 11);
  region.periodic = {true, true, false};
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const LaguerreTessellation one = laguerre_tessellation(p, region);
  omp_set_num_threads(2);
  const LaguerreTessellation two = laguerre_tessellation(p, region);
  omp_set_num_threads(before);
  ASSERT_GT(one.cells, 1400u);  // a small sphere among large ones may have no power cell at all
  EXPECT_EQ(one.cells, two.cells);
  EXPECT_EQ(one.volume_m3, two.volume_m3);
  ASSERT_EQ(one.faces.size(), two.faces.size());
  for (std::size_t k = 0; k < one.faces.size(); ++k) {
    const LaguerreFace &a = one.faces[k], &b = two.faces[k];
    ASSERT_EQ(a.i, b.i) << k;
    ASSERT_EQ(a.j, b.j) << k;
    EXPECT_EQ(a.area_m2, b.area_m2) << k;
    EXPECT_EQ(a.normal, b.normal) << k;
    EXPECT_EQ(a.foot_m, b.foot_m) << k;
    EXPECT_EQ(a.polygon_m, b.polygon_m) << k;
  }
}

TEST(Laguerre, CylinderWallBoundsTheCells) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Packing p;
  p.material_names = {"glass"};
  const double R = 0.01, H = 0.02;
  while (p.particles.size() < 400) {
    const double x = R * u(rng), y = R * u(rng);
    if (x * x + y * y < 0.9 * R * R) p.particles.push_back({{x, y, 0.5 * H * (1.0 + u(rng))}, 5e-4, 0});
  }
  Region region;
  region.box.lo = {-R, -R, 0.0};
  region.box.hi = {R, R, H};
  region.cylinder_radius_m = R;
  const LaguerreTessellation t = laguerre_tessellation(p, region);
  double total = 0.0;
  for (const double v : t.volume_m3) total += v;
  // voro++ cuts each cell by the cylinder's tangent plane: the cells hold slightly more than the cylinder.
  EXPECT_NEAR(total / (std::numbers::pi * R * R * H), 1.0, 0.02);
  EXPECT_TRUE(std::any_of(t.faces.begin(), t.faces.end(), [](const LaguerreFace& f) { return f.j == -7; }));
}

TEST(Laguerre, RefusesParticlesOutsideTheRegion) {
  Packing p;
  p.material_names = {"glass"};
  p.particles.push_back({{0.5, 0.5, 0.5}, 0.1, 0});
  p.particles.push_back({{1.5, 0.5, 0.5}, 0.1, 0});
  Region region;
  region.box.lo = {0.0, 0.0, 0.0};
  region.box.hi = {1.0, 1.0, 1.0};
  EXPECT_THROW(laguerre_tessellation(p, region), Error);
}

}  // namespace
