// Packings: lattice generators, CSV round trip, and bad CSV input.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "test_support.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/bed/packing.hpp"

namespace tpdnet::test {
namespace {

TEST(Lattice, CountsAndSpacing) {
  EXPECT_EQ(make_lattice(LatticeKind::sc, {4, 5, 6}, 1e-3, "glass").size(), 120u);
  EXPECT_EQ(make_lattice(LatticeKind::bcc, {2, 3, 4}, 1e-3, "glass").size(), 3u * 4 * 5 + 2 * 3 * 4);
  EXPECT_EQ(make_lattice(LatticeKind::hex2d, {7, 9, 1}, 1e-3, "glass").size(), 63u);
  // fcc: sites of the half-cell grid (2n+1)^3 with an even index sum.
  EXPECT_EQ(make_lattice(LatticeKind::fcc, {1, 1, 1}, 1e-3, "glass").size(), 14u);
  for (LatticeKind k : {LatticeKind::sc, LatticeKind::bcc, LatticeKind::fcc, LatticeKind::hex2d}) {
    const Packing p = make_lattice(k, {3, 3, 3}, 2e-3, "ss304");
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        double s = 0;
        for (int d = 0; d < 3; ++d) s += std::pow(p.particles[i].position_m[d] - p.particles[j].position_m[d], 2);
        nearest = std::min(nearest, std::sqrt(s));
      }
    EXPECT_NEAR(nearest, 4e-3, 1e-15) << to_string(k) << ": neighbours must just touch";
  }
  EXPECT_THROW(lattice_kind_from_string("hcp"), Error);
  EXPECT_THROW(make_lattice(LatticeKind::sc, {0, 1, 1}, 1e-3, "glass"), Error);
  EXPECT_THROW(make_lattice(LatticeKind::sc, {100000, 100000, 100000}, 1e-3, "glass"), Error);  // 1e15 particles
}

TEST(Packing, BedDimensionUsesTheStatedTolerance) {
  Packing bed = make_lattice(LatticeKind::sc, {4, 4, 1}, 1e-3, "glass");
  EXPECT_EQ(bed_dimension(bed), 2);
  bed.particles[3].position_m[2] += 0.4e-3;  // within half a mean radius: still one particle deep
  EXPECT_EQ(bed_dimension(bed), 2);
  EXPECT_EQ(bed_dimension(bed, 0.3), 3);
  EXPECT_EQ(bed_dimension(make_lattice(LatticeKind::sc, {3, 3, 3}, 1e-3, "glass")), 3);
}

TEST(PackingCsv, RoundTripIsExact) {
  TempDir dir;
  Packing p;
  p.material_names = {"ss304", "glass"};
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i)
    p.particles.push_back({{u(rng), u(rng) * 1e-7, u(rng) * 1e5}, 1e-3 * (1.5 + u(rng)), i % 2});
  const auto path = dir.path() / "bed.csv";
  write_packing_csv(p, path);
  const Packing q = read_packing_csv(path, "ss304");
  ASSERT_EQ(q.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (int d = 0; d < 3; ++d) EXPECT_EQ(q.particles[i].position_m[d], p.particles[i].position_m[d]);
    EXPECT_EQ(q.particles[i].radius_m, p.particles[i].radius_m);
    EXPECT_EQ(q.material_of(i), p.material_of(i));
  }
}

TEST(PackingCsv, ColumnsInAnyOrderAndDefaultMaterial) {
  TempDir dir;
  const auto path = dir.write("bed.csv", "# a comment\nradius_m,z_m,y_m,x_m\n1e-3,3,2,1\n\n2e-3,6,5,4\n");
  const Packing p = read_packing_csv(path, "glass");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p.particles[1].position_m[0], 4.0);
  EXPECT_EQ(p.particles[1].position_m[2], 6.0);
  EXPECT_EQ(p.material_of(0), "glass");
}

std::string read_error(const TempDir& dir, const std::string& text) {
  const auto path = dir.write("bad.csv", text);
  try {
    read_packing_csv(path, "glass");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

TEST(PackingCsv, BadInputNamesTheProblemAndLine) {
  TempDir dir;
  const std::string h = "x_m,y_m,z_m,radius_m\n";
  std::string m = read_error(dir, h + "0,0,0,1e-3\n0,0,1,-1e-3\n");
  EXPECT_NE(m.find("bad.csv:3"), std::string::npos) << m;
  EXPECT_NE(m.find("radius_m"), std::string::npos) << m;
  m = read_error(dir, h + "0,0,0,nan\n");
  EXPECT_NE(m.find("radius_m"), std::string::npos) << m;
  EXPECT_NE(m.find(":2"), std::string::npos) << m;
  m = read_error(dir, h + "0,0,inf,1e-3\n");
  EXPECT_NE(m.find("z_m"), std::string::npos) << m;
  m = read_error(dir, h + "0,0,0\n");
  EXPECT_NE(m.find("fields"), std::string::npos) << m;
  m = read_error(dir, h + "0,abc,0,1e-3\n");
  EXPECT_NE(m.find("y_m = \"abc\""), std::string::npos) << m;
  m = read_error(dir, "x_m,y_m,radius_m\n0,0,1\n");
  EXPECT_NE(m.find("z_m"), std::string::npos) << m;
  m = read_error(dir, "x_m,y_m,z_m,radius_m,colour\n0,0,0,1,red\n");
  EXPECT_NE(m.find("unknown column \"colour\""), std::string::npos) << m;
  m = read_error(dir, "");
  EXPECT_NE(m.find("header"), std::string::npos) << m;
  m = read_error(dir, h);
  EXPECT_NE(m.find("no particles"), std::string::npos) << m;
  EXPECT_THROW(read_packing_csv(dir.path() / "missing.csv", "glass"), Error);
}

TEST(ContactCsv, ReadsAndValidates) {
  TempDir dir;
  const auto ok = dir.write("c.csv", "i,j,force_N\n0,1,2.5\n2,1,0\n");
  const auto forces = read_contact_forces_csv(ok, 3);
  ASSERT_EQ(forces.size(), 2u);
  EXPECT_EQ(forces[0].force_N, 2.5);
  EXPECT_EQ(forces[1].i, 2);
  auto error = [&](const std::string& text) {
    try {
      read_contact_forces_csv(dir.write("c.csv", text), 3);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("i,j,force_N\n0,3,1\n").find("out of range"), std::string::npos);
  EXPECT_NE(error("i,j,force_N\n1,1,1\n").find("itself"), std::string::npos);
  EXPECT_NE(error("i,j,force_N\n0,1,-2\n").find("force_N"), std::string::npos);
  EXPECT_NE(error("i,j,force_N\n0.5,1,2\n").find("not an integer"), std::string::npos);
}

}  // namespace
}  // namespace tpdnet::test
