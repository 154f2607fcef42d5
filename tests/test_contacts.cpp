// Neighbour search: the cell list against brute force, lattice coordination, contact forces.
#include <gtest/gtest.h>

#include <random>

#include "test_support.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/network/contacts.hpp"

namespace tpdnet::test {
namespace {

Packing random_polydisperse(std::size_t n, double box, bool flat, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, box), r(0.5e-3, 3e-3);
  Packing p;
  p.material_names = {"glass"};
  for (std::size_t i = 0; i < n; ++i) p.particles.push_back({{u(rng), u(rng), flat ? 0.0 : u(rng)}, r(rng), 0});
  return p;
}

void expect_same_pairs(const std::vector<Contact>& a, const std::vector<Contact>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].i, b[k].i);
    EXPECT_EQ(a[k].j, b[k].j);
    EXPECT_EQ(a[k].distance_m, b[k].distance_m);
  }
}

TEST(NeighbourSearch, CellListMatchesBruteForce) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const Packing p3 = random_polydisperse(2000, 0.05, false, seed);
    const auto brute = find_touching_pairs_brute_force(p3, 1e-6);
    ASSERT_GT(brute.size(), 100u);  // the test must exercise many contacts
    expect_same_pairs(find_touching_pairs(p3, 1e-6), brute);
    const Packing p2 = random_polydisperse(1500, 0.2, true, seed);
    expect_same_pairs(find_touching_pairs(p2, 0.0), find_touching_pairs_brute_force(p2, 0.0));
  }
}

// Near pairs: every pair apart whose gap is below a radius-dependent cutoff, without the contacts; checked
// against testing all pairs.
TEST(NeighbourSearch, NearPairsMatchBruteForce) {
  const Packing p = random_polydisperse(1500, 0.05, false, 7);
  const auto contacts = find_touching_pairs(p, 1e-6);
  auto cutoff = [](double ri, double rj) { return 0.4 * std::max(ri, rj); };
  const auto near = find_near_pairs(p, contacts, cutoff);
  std::vector<Contact> brute;
  const auto& ps = p.particles;
  for (std::size_t i = 0; i < ps.size(); ++i)
    for (std::size_t j = i + 1; j < ps.size(); ++j) {
      const double dx = ps[i].position_m[0] - ps[j].position_m[0], dy = ps[i].position_m[1] - ps[j].position_m[1],
                   dz = ps[i].position_m[2] - ps[j].position_m[2];
      const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double gap = d - ps[i].radius_m - ps[j].radius_m;
      const bool in_contacts = gap <= 1e-6 * (ps[i].radius_m + ps[j].radius_m);
      if (gap > 0.0 && !in_contacts && gap < cutoff(ps[i].radius_m, ps[j].radius_m))
        brute.push_back({static_cast<int>(i), static_cast<int>(j), d, -gap, 0.0});
    }
  ASSERT_GT(brute.size(), 100u);
  ASSERT_EQ(near.size(), brute.size());
  for (std::size_t k = 0; k < near.size(); ++k) {
    EXPECT_EQ(near[k].i, brute[k].i);
    EXPECT_EQ(near[k].j, brute[k].j);
    EXPECT_NEAR(near[k].distance_m, brute[k].distance_m, 1e-15);
    EXPECT_EQ(near[k].force_N, 0.0);
  }
}

TEST(NeighbourSearch, SparseBedWithFarOutlier) {
  // One particle a kilometre away must not blow up the cell grid.
  Packing p = make_lattice(LatticeKind::sc, {5, 5, 5}, 1e-3, "glass");
  p.particles.push_back({{1000.0, 1000.0, 1000.0}, 1e-3, 0});
  expect_same_pairs(find_touching_pairs(p, 1e-6), find_touching_pairs_brute_force(p, 1e-6));
}

TEST(NeighbourSearch, LatticeCoordination) {
  // Interior sites: sc 6, bcc 8, fcc 12, hex2d 6 neighbours. Count via edges per particle.
  struct Case {
    LatticeKind kind;
    int max_coordination;
  };
  for (const Case c :
       {Case{LatticeKind::sc, 6}, Case{LatticeKind::bcc, 8}, Case{LatticeKind::fcc, 12}, Case{LatticeKind::hex2d, 6}}) {
    const Packing p = make_lattice(c.kind, {5, 5, 5}, 1e-3, "glass");
    std::vector<int> z(p.size(), 0);
    for (const auto& e : find_touching_pairs(p, 1e-6)) ++z[e.i], ++z[e.j];
    EXPECT_EQ(*std::max_element(z.begin(), z.end()), c.max_coordination) << to_string(c.kind);
  }
}

TEST(ContactForces, FromOverlapByHertz) {
  // Two glass spheres of r = 1 mm overlapping by 1 um: F = (4/3) E* sqrt(R*) delta^1.5.
  Packing p;
  p.material_names = {"glass"};
  p.particles = {{{0, 0, 0}, 1e-3, 0}, {{2e-3 - 1e-6, 0, 0}, 1e-3, 0}};
  const MaterialLibrary lib = MaterialLibrary::builtin();
  const std::vector<const Solid*> solids{&lib.solid("glass")};
  const auto contacts = make_contacts(p, solids, ForceSource{}, 0.0);
  ASSERT_EQ(contacts.size(), 1u);
  const double E_star = glass_E / (2 * (1 - glass_nu * glass_nu));
  EXPECT_NEAR(contacts[0].force_N / (4.0 / 3.0 * E_star * std::sqrt(0.5e-3) * std::pow(1e-6, 1.5)), 1.0, 1e-9);
}

TEST(ContactForces, ContactFileDefinesThePairs) {
  Packing p = make_lattice(LatticeKind::sc, {3, 1, 1}, 1e-3, "glass");
  const MaterialLibrary lib = MaterialLibrary::builtin();
  const std::vector<const Solid*> solids{&lib.solid("glass")};
  ForceSource f;
  f.file = std::vector<ContactForce>{{1, 0, 2.0}, {1, 2, 3.0}};
  const auto contacts = make_contacts(p, solids, f, 1e-6);
  ASSERT_EQ(contacts.size(), 2u);
  EXPECT_EQ(contacts[0].i, 0);
  EXPECT_EQ(contacts[0].j, 1);
  EXPECT_EQ(contacts[1].force_N, 3.0);
  f.file = std::vector<ContactForce>{{0, 2, 1.0}};  // 4 mm apart: not touching
  EXPECT_THROW(make_contacts(p, solids, f, 1e-6), Error);
  f.file = std::vector<ContactForce>{{0, 1, 1.0}, {1, 0, 1.0}};
  EXPECT_THROW(make_contacts(p, solids, f, 1e-6), Error);
}

}  // namespace
}  // namespace tpdnet::test
