// Bounds as an invariant: every model except the seed's and the peers' contact laws gives a k_eff within
// the Hashin-Shtrikman bounds at the bed's porosity (sc and fcc lattices, the shipped 3-D DEM bed) for
// k_s/k_f over the range its validity note states; the seed's model warns when it leaves them. A gas
// at 10 MPa keeps the gaps in the continuum regime, where the bounds hold (a rarefied gas conducts less
// than k_f in the narrow gaps, so the continuum lower bound does not bind there).
#include <gtest/gtest.h>

#include <fstream>
#include <numbers>
#include <sstream>

#include "cli_support.hpp"
#include "test_support.hpp"
#include "tpdnet/physics/correlations.hpp"

namespace {

using namespace tpdnet;
using namespace tpdnet::test;

constexpr double air_k_300K = 0.0262;  // CRC, 300 K (data/fluids.toml)

std::string beads(double k_s) {
  return "[solid]\nmaterial = \"beads\"\n[solid.beads]\ndensity_kg_per_m3 = 2600.0\npoisson_ratio = 0.25\n"
         "youngs_modulus_Pa = 70.0e9\nconductivity_W_per_mK = " +
         num(k_s) +
         "\nheat_capacity_J_per_kgK = 800.0\n[solid.beads.source]\ndensity_kg_per_m3 = \"user\"\n"
         "poisson_ratio = \"user\"\nyoungs_modulus_Pa = \"user\"\nconductivity_W_per_mK = \"user\"\n"
         "heat_capacity_J_per_kgK = \"user\"\n"
         "[fluid]\ngas = \"air\"\npressure_Pa = 1.0e7\ntemperature_K = 300.0\n";
}

std::string lattice(const std::string& kind, int n) {
  return "[packing]\nsource = \"lattice\"\nlattice = \"" + kind + "\"\ncells = [" + std::to_string(n) + ", " +
         std::to_string(n) + ", " + std::to_string(n) + "]\nradius_m = 1e-3\ncontact_force_N = 0.1\n";
}

struct BedCase {
  std::string name;
  std::string packing;   // [packing] table
  std::string boundary;  // [boundary] table
};

std::vector<BedCase> beds(const std::filesystem::path& dir) {
  // The shipped DEM bed without its material column, so that the scene's solid applies.
  std::ifstream in(std::string(TPDNET_SOURCE_DIR) + "/data/packings/coaxial3d_ss304_10kg.csv");
  std::ofstream out(dir / "bed.csv");
  std::string line;
  while (std::getline(in, line)) out << line.substr(0, line.rfind(',')) << "\n";
  std::filesystem::copy_file(std::string(TPDNET_SOURCE_DIR) + "/data/packings/coaxial3d_ss304_10kg.contacts.csv",
                             dir / "contacts.csv");
  const std::string slab = "[boundary]\nkind = \"slab\"\naxis = \"z\"\nhot_K = 310.0\ncold_K = 300.0\n";
  return {
      {"sc", lattice("sc", 8), slab},
      {"fcc", lattice("fcc", 5), slab},
      {"dem", "[packing]\nsource = \"file\"\npath = \"bed.csv\"\ncontacts = \"contacts.csv\"\n",
       "[boundary]\nkind = \"coaxial\"\naxis = \"z\"\nhot_K = 310.0\ncold_K = 300.0\nR1_m = 0.012\nR2_m = 0.054\n"}};
}

struct ModelRange {
  std::string model;
  double min_ratio;  // the model's validity note
};

TEST(HashinShtrikman, EveryCoveredModelStaysWithinTheBounds) {
  TempDir dir;
  const auto cases = beds(dir.path());
  for (const ModelRange& m :
       {ModelRange{"gap_integral", 30.0}, ModelRange{"voronoi_core", 30.0}, ModelRange{"batchelor_obrien", 100.0}}) {
    // The validity note states the range the bounds test covers.
    EXPECT_NE(
        make_conduction_model(m.model)->info().validity.find(">= " + std::to_string(static_cast<int>(m.min_ratio))),
        std::string::npos)
        << m.model;
    for (double alpha : {m.min_ratio, 100.0, 1e3, 1e4})
      for (const auto& bed : cases) {
        const RunResult r = run_text(
            bed.packing + beads(alpha * air_k_300K) + "[conduction]\nmodel = \"" + m.model + "\"\n" + bed.boundary,
            dir.path());
        ASSERT_TRUE(r.ok()) << m.model << " " << bed.name;
        const double e = r.porosity.porosity, k_s = alpha * air_k_300K;
        const double k_f = r.fluid.gas_conductivity_W_per_mK;
        ASSERT_NEAR(k_f, air_k_300K, 1e-12);
        const double lo = correlations::hashin_shtrikman_lower_W_per_mK(k_s, k_f, e);
        const double hi = correlations::hashin_shtrikman_upper_W_per_mK(k_s, k_f, e);
        const double k = r.keff.k_eff_W_per_mK;
        EXPECT_GE(k, lo) << m.model << " " << bed.name << " alpha " << alpha << " porosity " << e;
        EXPECT_LE(k, hi) << m.model << " " << bed.name << " alpha " << alpha << " porosity " << e;
        if (bed.name == "dem") {
          EXPECT_GT(r.near_pairs->size(), 0u) << m.model;
        }
      }
  }
}

TEST(HashinShtrikman, RadicalFaceOnTheShippedBedNormalizedByItsOwnUniformValue) {
  // The bed's isothermal sets put a geometric factor into k_eff (1.13 k_f at k_s = k_f here), so the bounds
  // hold for k(alpha) / k(1) k_f, as for the resolved solve. At 1.5 the band is 0.35% wide and the layers next
  // to the sets, looser than the bed's porosity, lower the ratio: the resolve's own 1.2584 is 0.55% below the
  // lower bound 1.2653 (docs/resolve.md); radical_face, 0.12% under it with the fit on unit cells alone, is 0.10%
  // over it since the fit on random beds too (issue 36).
  TempDir dir;
  const auto cases = beds(dir.path());
  const BedCase& bed = cases.back();
  ASSERT_EQ(bed.name, "dem");
  auto run = [&](double alpha) {
    const RunResult r =
        run_text(bed.packing + beads(alpha * air_k_300K) + "[conduction]\nmodel = \"radical_face\"\n" + bed.boundary,
                 dir.path());
    EXPECT_TRUE(r.ok()) << alpha;
    return r;
  };
  const double k1 = run(1.0).keff.k_eff_W_per_mK / air_k_300K;
  EXPECT_GT(k1, 1.05);  // the sets' geometry
  for (double alpha : {1.5, 3.0, 10.0, 100.0, 1e3, 1e4}) {
    const RunResult r = run(alpha);
    const double k = r.keff.k_eff_W_per_mK / k1;  // W/(m K), the bed's own k_s = k_f value made k_f
    const double e = r.porosity.porosity, k_s = alpha * air_k_300K;
    const double lower = correlations::hashin_shtrikman_lower_W_per_mK(k_s, air_k_300K, e);
    EXPECT_GE(k, lower) << alpha;
    EXPECT_LE(k, correlations::hashin_shtrikman_upper_W_per_mK(k_s, air_k_300K, e)) << alpha;
  }
}

TEST(HashinShtrikman, TheSeedsModelWarnsAboveTheUpperBound) {
  // Glass-like beads (k_s/k_f = 7) on the sc lattice: vargas2002's lens with nothing in series for the
  // particle gives k_eff far above the upper bound, and says so.
  const RunResult r = run_text(lattice("sc", 6) + beads(7.0 * air_k_300K) + "[conduction]\nmodel = \"vargas2002\"\n" +
                               "[boundary]\nkind = \"slab\"\naxis = \"z\"\nhot_K = 310.0\ncold_K = 300.0\n");
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r.correlations.applicable);
  EXPECT_GT(r.keff.k_eff_W_per_mK, r.correlations.hashin_shtrikman_upper_W_per_mK);
  bool warned = false;
  for (const auto& w : r.warnings)
    warned = warned || w.find("above the Hashin-Shtrikman upper bound") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(HashinShtrikman, BelowTheContinuumBoundARarefiedGasIsNotCalledAMiss) {
  // Issue 35: at 100 Pa the warning called radical_face an under-prediction against bounds built on the
  // continuum k_g. Spheres apart (sc, spacing 2.5 r, c = 0.27, k_s/k_f 570) in air: at 1 atm radical_face lies
  // 0.24% under the lower bound (1.2% with the fit on unit cells alone; the fitted cells sc 0.1 and 0.3 sit on the
  // bound at this contrast) and is told so; at 100 Pa (jump distance 0.26 mm, 2M/d = 0.26)
  // it lies far under a bound that does not hold for a rarefied gas, and the warning says that instead.
  const std::string sc =
      "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [3, 3, 3]\nradius_m = 1e-3\n"
      "contact_force_N = 1.0\nspacing_m = 2.5e-3\n[solid]\nmaterial = \"ss304\"\n"
      "[conduction]\nmodel = \"radical_face\"\n[boundary]\nkind = \"periodic\"\naxis = \"z\"\n";
  auto below_warning = [&](double pressure_Pa) {
    const RunResult r = run_text(sc + "[fluid]\ngas = \"air\"\npressure_Pa = " + num(pressure_Pa) + "\n");
    EXPECT_TRUE(r.ok());
    EXPECT_LT(r.keff.k_eff_W_per_mK, r.correlations.hashin_shtrikman_lower_W_per_mK) << pressure_Pa;
    for (const auto& w : r.warnings)
      if (w.find("below the continuum gas's Hashin-Shtrikman lower bound") != std::string::npos) return w;
    return std::string();
  };
  const std::string continuum = below_warning(101325.0), rarefied = below_warning(100.0);
  EXPECT_NE(continuum.find("model under-predicts here"), std::string::npos) << continuum;
  EXPECT_NE(rarefied.find("the gas is rarefied here"), std::string::npos) << rarefied;
  EXPECT_EQ(rarefied.find("under-predicts"), std::string::npos) << rarefied;
}

TEST(BedPorosity, ASlabOnACylindricalBedIsWarnedOf) {
  // Issue 35: kind = "slab" on the shipped coaxial DEM bed took the bounding box (porosity 0.553, not the
  // cylinder's 0.431) with no word. The centres' convex hull leaves the corners of their rectangle empty,
  // 1 - pi/4 = 0.215 for a cylinder; an sc lattice fills its box (0 to rounding) and is not warned of.
  const RunResult sc = run_text(lattice("sc", 5) + "[boundary]\nkind = \"slab\"\naxis = \"z\"\n");
  EXPECT_NEAR(sc.porosity.empty_cross_section, 0.0, 1e-12);
  for (const auto& w : sc.warnings) EXPECT_EQ(w.find("convex hull"), std::string::npos) << w;
  std::string bed = slurp(std::string(TPDNET_SOURCE_DIR) + "/data/scenes/coaxial3d_ss304_10kg_air.toml");
  for (std::size_t at; (at = bed.find("../packings/")) != std::string::npos;)
    bed.replace(at, 12, std::string(TPDNET_SOURCE_DIR) + "/data/packings/");
  const std::string coaxial = bed.substr(bed.find("[boundary]"));
  bed.replace(bed.find("[boundary]"), coaxial.size(), "[boundary]\nkind = \"slab\"\naxis = \"z\"\n");
  const RunResult slab = run_text(bed);
  ASSERT_TRUE(slab.ok());
  EXPECT_NEAR(slab.porosity.empty_cross_section, 1.0 - std::numbers::pi / 4.0, 0.02);
  bool warned = false;
  for (const auto& w : slab.warnings) warned |= w.find("does not fill a box") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(BedPorosity, LatticeSlabAndCoaxialCylinder) {
  // sc: the box of the sphere surfaces is n^3 cubes of edge 2r, each holding one sphere.
  const RunResult sc = run_text(lattice("sc", 5) + "[boundary]\nkind = \"slab\"\naxis = \"z\"\n");
  EXPECT_NEAR(sc.porosity.porosity, 1.0 - std::numbers::pi / 6.0, 1e-12);
  // Coaxial: an sc lattice 10 x 10 x 4 about its own axis is measured in the cylinder that reaches the
  // outermost surfaces, not in its box.
  const RunResult co =
      run_text(lattice("sc", 10) + "[boundary]\nkind = \"coaxial\"\naxis = \"z\"\nR1_m = 0.0025\nR2_m = 0.008\n");
  ASSERT_TRUE(co.ok());
  const double r = 1e-3;
  double r_out = 0.0;
  const Vec3 c = sphere_bounding_box(*co.packing).centre();
  for (const auto& p : co.packing->particles)
    r_out = std::max(r_out, std::hypot(p.position_m[0] - c[0], p.position_m[1] - c[1]) + r);
  const double cylinder = std::numbers::pi * r_out * r_out * 20.0 * r;
  const double spheres = 1000.0 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  EXPECT_NEAR(co.porosity.porosity, 1.0 - spheres / cylinder, 1e-9);
  EXPECT_NE(co.porosity.region.find("cylinder"), std::string::npos);
}

}  // namespace
