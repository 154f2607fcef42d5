// The k_eff tensor of a periodic cell: isotropic on cubic lattices, the chains' direction on a bed that
// touches along one axis only, and symmetric (Onsager) on a random bed where its off-diagonal terms are not 0.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <random>

#include "cli_support.hpp"
#include "tpdnet/run/keff_tensor.hpp"

namespace tpdnet::test {
namespace {

// n^3 spheres on a grid of spacings (sx, s, s), jittered by up to `jitter` and with radii in [r_lo, 1 mm], as a
// LIGGGHTS dump in a pp pp pp box.
std::string grid_dump(int n, double sx, double s, double jitter, double r_lo, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> shift(-jitter, jitter), radius(r_lo, 1e-3);
  const double Lx = n * sx, L = n * s;
  std::string out = "ITEM: TIMESTEP\n1\nITEM: NUMBER OF ATOMS\n" + std::to_string(n * n * n) +
                    "\nITEM: BOX BOUNDS pp pp pp\n0 " + num(Lx) + "\n0 " + num(L) + "\n0 " + num(L) +
                    "\nITEM: ATOMS id type x y z radius\n";
  for (int id = 1, k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i, ++id) {
        const double x = std::fmod(sx * (i + 0.5) + shift(random) + Lx, Lx);
        const double y = std::fmod(s * (j + 0.5) + shift(random) + L, L);
        const double z = std::fmod(s * (k + 0.5) + shift(random) + L, L);
        out += std::to_string(id) + " 1 " + num(x) + " " + num(y) + " " + num(z) + " " + num(radius(random)) + "\n";
      }
  return out;
}

std::string dump_scene(const std::string& solid_k, const std::string& pressure_Pa) {
  return "[solid]\nmaterial = \"glass\"\n" + solid_k +
         "[conduction]\nmodel = \"radical_face\"\n[fluid]\ngas = \"air\"\n" + "pressure_Pa = " + pressure_Pa +
         "\n[boundary]\nkind = \"periodic\"\naxis = \"z\"\n[packing]\nsource = \"file\"\nformat = \"liggghts\"\n"
         "path = \"bed.dump\"\ncontact_force_N = 1.0\n";
}

KeffTensor tensor_of(const std::string& toml, const std::filesystem::path& dir) {
  const Scene scene = parse_scene(toml, "t.toml", dir);
  const RunResult along = run_scene(scene, MaterialLibrary::builtin());
  EXPECT_TRUE(along.ok());
  return periodic_keff_tensor(scene, MaterialLibrary::builtin(), along);
}

TEST(KeffTensor, IsotropicOnACubicLattice) {
  const std::string sc =
      "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [4, 4, 4]\nradius_m = 1e-3\ncontact_force_N = 1.0\n"
      "[solid]\nmaterial = \"glass\"\n[conduction]\nmodel = \"radical_face\"\n[fluid]\ngas = \"air\"\n"
      "pressure_Pa = 101325\n[boundary]\nkind = \"periodic\"\naxis = \"z\"\n";
  const RunResult along = run_text(sc);
  const KeffTensor t = tensor_of(sc, ".");
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t b = 0; b < 3; ++b)
      EXPECT_NEAR(t.k_W_per_mK[b][a] / along.keff.k_eff_W_per_mK, a == b ? 1.0 : 0.0, 1e-10) << b << a;
  EXPECT_NEAR(t.anisotropy, 1.0, 1e-10);
}

TEST(KeffTensor, ChainsAlongOneAxisMakeItTheLargest) {
  // Touching along x (spacing 2r), 2.4 mm apart along y and z: k_xx carries the contacts, k_yy = k_zz by the
  // symmetry of y and z, and nothing couples the axes.
  TempDir dir;
  dir.write("bed.dump", grid_dump(6, 2e-3, 2.4e-3, 0.0, 1e-3, 1));
  const KeffTensor t = tensor_of(dump_scene("", "101325"), dir.path());
  EXPECT_NEAR(t.k_W_per_mK[1][1] / t.k_W_per_mK[2][2], 1.0, 1e-9);
  EXPECT_GT(t.k_W_per_mK[0][0], 2.0 * t.k_W_per_mK[1][1]);
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t b = 0; b < 3; ++b)
      if (a != b) {
        EXPECT_LT(std::abs(t.k_W_per_mK[b][a]), 1e-10 * t.k_W_per_mK[0][0]);
      }
  EXPECT_NEAR(t.eigenvalues_W_per_mK[2], t.k_W_per_mK[0][0], 1e-12 * t.k_W_per_mK[0][0]);
  EXPECT_NEAR(t.anisotropy, t.k_W_per_mK[0][0] / t.k_W_per_mK[1][1], 1e-9);
}

TEST(KeffTensor, SymmetricOnARandomBed) {
  // Onsager: the network's conductances are symmetric, so is its effective tensor, to the solve's accuracy,
  // on a jittered polydisperse bed (k_s/k_f = 100, continuum air) whose off-diagonal terms are not small.
  TempDir dir;
  dir.write("bed.dump", grid_dump(6, 2.4e-3, 2.4e-3, 1.5e-4, 0.95e-3, 7));
  const KeffTensor t = tensor_of(dump_scene("conductivity_W_per_mK = 2.62\n", "1e7"), dir.path());
  double off = 0.0;
  for (std::size_t a = 0; a < 3; ++a)
    for (std::size_t b = 0; b < 3; ++b)
      if (a != b) {
        off = std::max(off, std::abs(t.k_W_per_mK[b][a]) / t.k_W_per_mK[2][2]);
      }
  EXPECT_GT(off, 1e-4);
  EXPECT_LT(t.asymmetry, 1e-9);
  EXPECT_LE(t.eigenvalues_W_per_mK[0], t.eigenvalues_W_per_mK[1]);
  EXPECT_LE(t.eigenvalues_W_per_mK[1], t.eigenvalues_W_per_mK[2]);
}

TEST(KeffTensor, EachColumnIsTheRunAlongItsAxis) {
  // The tensor solves the other two axes on the first run's network with one factorization; each diagonal term
  // must be what a whole run along that axis gives (its own tessellation, conductances and solve).
  TempDir dir;
  dir.write("bed.dump", grid_dump(5, 2.4e-3, 2.4e-3, 1.5e-4, 0.95e-3, 11));
  const std::string toml = dump_scene("conductivity_W_per_mK = 2.62\n", "1e7");
  const KeffTensor t = tensor_of(toml, dir.path());
  for (const auto& [axis, a] : std::vector<std::pair<std::string, std::size_t>>{{"x", 0}, {"y", 1}, {"z", 2}}) {
    std::string along = toml;
    along.replace(along.find("axis = \"z\""), 10, "axis = \"" + axis + "\"");
    const RunResult r = run_scene(parse_scene(along, "t.toml", dir.path()), MaterialLibrary::builtin());
    ASSERT_TRUE(r.ok()) << axis;
    EXPECT_NEAR(t.k_W_per_mK[a][a] / r.keff.k_eff_W_per_mK, 1.0, 1e-9) << axis;
  }
}

TEST(KeffTensor, TheCliWritesItAndRefusesItForABoundedBed) {
  TempDir dir;
  dir.write("bed.dump", grid_dump(4, 2.4e-3, 2.4e-3, 1e-4, 0.95e-3, 3));
  const auto scene = dir.write("cell.toml", dump_scene("", "101325"));
  const Outcome o = run_cli("run " + scene.string() + " --tensor --json -", dir.path() / "err");
  ASSERT_EQ(o.exit_code, 0) << slurp(dir.path() / "err");
  const auto j = nlohmann::json::parse(o.out);
  ASSERT_TRUE(j.contains("k_eff_tensor"));
  EXPECT_NEAR(j["k_eff_tensor"]["k_W_per_mK"][2][2].get<double>() / j["k_eff_W_per_mK"].get<double>(), 1.0, 1e-12);
  const auto bounded = dir.write("slab.toml", lattice_scene("sc", "[3, 3, 4]", 1e-3, 1.0, "z"));
  const Outcome refused = run_cli("run " + bounded.string() + " --tensor", dir.path() / "err2");
  EXPECT_EQ(refused.exit_code, 1);
  EXPECT_NE(slurp(dir.path() / "err2").find("--tensor needs a periodic cell"), std::string::npos);
}

}  // namespace
}  // namespace tpdnet::test
