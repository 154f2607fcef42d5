// The periodic DEM cell (generator periodic3d): the stress it is compressed to against the virial of its
// own contact forces, contacts across the cell's faces, the solid fraction friction gives against the
// jamming of frictional spheres (Silbert, Soft Matter 6 (2010) 2918: 0.64 frictionless down to about 0.55
// at friction 1), determinism on any thread count, the target porosity, the network on it (k_s = k_f gives
// k_f) and the scene's refusals.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numbers>

#include "scene/scene_bed.hpp"
#include "test_support.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/bed/materials.hpp"
#include "tpdnet/dem/generators.hpp"
#include "tpdnet/run/run.hpp"
#include "tpdnet/scene/scene.hpp"

namespace tpdnet::test {
namespace {

using namespace tpdnet::dem;

Solid glass(double friction) {
  Solid s = MaterialLibrary::builtin().solid("glass");
  s.friction_coefficient = friction;
  return s;
}

BedSpec cell(int particles, std::uint64_t seed = 1) {
  BedSpec b;
  b.generator = Generator::periodic3d;
  b.particles = particles;
  b.radius_m = 1e-3;
  b.radius_spread = 0.2;
  b.stress_Pa = 1e4;
  b.initial_fraction = 0.25;
  b.seed = seed;
  return b;
}

TEST(DemPeriodic, TheCellCarriesItsStressInTheVirialOfItsContactForces) {
  const GeneratedBed bed = generate_bed(cell(300), glass(0.3), {});
  const SettleReport& r = bed.summary.settle;
  ASSERT_TRUE(r.converged);
  EXPECT_NEAR(r.stress_Pa / 1e4, 1.0, 0.01);  // [dem] load_ratio
  const Vec3 L = bed.summary.periodic_length_m;
  const PeriodicBox& box = bed.packing.box;
  ASSERT_TRUE(box.periodic[0] && box.periodic[1] && box.periodic[2]);
  // The mean stress again, from what was written: (1 / 3V) sum of f l over the contacts, l by the minimum
  // image (tangential forces are normal to l; the damping has died out at rest).
  double virial = 0.0;
  int across = 0;
  for (const ContactForce& c : bed.contacts) {
    const Vec3& a = bed.packing.particles[static_cast<std::size_t>(c.i)].position_m;
    const Vec3& b = bed.packing.particles[static_cast<std::size_t>(c.j)].position_m;
    const Point3 l = box.displacement(a, b);
    virial += c.force_N * std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
    bool wraps = false;
    for (int d = 0; d < 3; ++d) wraps = wraps || std::abs(b[d] - a[d]) > 0.5 * L[d];
    across += wraps;
    const double gap = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]) -
                       bed.packing.particles[static_cast<std::size_t>(c.i)].radius_m -
                       bed.packing.particles[static_cast<std::size_t>(c.j)].radius_m;
    EXPECT_LT(gap, 0.0) << c.i << "-" << c.j << ": a contact apart";
  }
  EXPECT_NEAR(virial / (3.0 * L[0] * L[1] * L[2]) / 1e4, 1.0, 0.02);
  EXPECT_GT(across, 10) << "no contact reaches across the cell's faces";
  for (const auto& p : bed.packing.particles)
    for (int d = 0; d < 3; ++d) EXPECT_TRUE(p.position_m[d] >= 0.0 && p.position_m[d] < L[d]);
  EXPECT_NEAR(bed.summary.core_porosity.value(), 1.0 - bed.summary.solid_fraction, 1e-15);
  EXPECT_LT(r.max_overlap_ratio, 0.02);
}

TEST(DemPeriodic, FrictionSetsTheSolidFractionBetweenRandomCloseAndLoosePacking) {
  // Silbert 2010 (fig. 1): phi_J falls from 0.64 (frictionless) to about 0.55 at friction 1, the mean contact
  // number from 6 to about 4. Measured here (300 spheres, +-20% radii, 1e4 Pa): friction 0.1: 0.60, 1: 0.56.
  const GeneratedBed sliding = generate_bed(cell(300), glass(0.1), {});
  const GeneratedBed rough = generate_bed(cell(300), glass(1.0), {});
  ASSERT_TRUE(sliding.summary.settle.converged && rough.summary.settle.converged);
  EXPECT_GT(sliding.summary.solid_fraction, 0.585);
  EXPECT_LT(sliding.summary.solid_fraction, 0.625);
  EXPECT_GT(rough.summary.solid_fraction, 0.54);
  EXPECT_LT(rough.summary.solid_fraction, 0.575);
  EXPECT_GT(sliding.summary.mean_coordination_non_rattlers, rough.summary.mean_coordination_non_rattlers + 0.5);
  EXPECT_GT(rough.summary.mean_coordination_non_rattlers, 3.8);
}

TEST(DemPeriodic, SameSeedSameCellOnAnyThreadCount) {
  // 500 spheres start the threads; the first 6 000 steps (the strain still compressing), bit for bit.
  DemSettings st;
  st.stop.max_steps = 6000;
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const GeneratedBed one = generate_bed(cell(500), glass(0.3), st);
  omp_set_num_threads(2);
  const GeneratedBed two = generate_bed(cell(500), glass(0.3), st);
  omp_set_num_threads(threads);
  int differing = 0;
  for (std::size_t i = 0; i < one.packing.size(); ++i)
    for (int d = 0; d < 3; ++d)
      differing += one.packing.particles[i].position_m[d] != two.packing.particles[i].position_m[d];
  EXPECT_EQ(differing, 0);
  EXPECT_EQ(one.summary.periodic_length_m, two.summary.periodic_length_m);
  EXPECT_EQ(one.summary.settle.stress_Pa, two.summary.settle.stress_Pa);
}

std::string periodic_scene(const std::string& extra_packing, const std::string& rest) {
  return "[packing]\nsource = \"dem\"\ngenerator = \"periodic3d\"\nparticles = 200\nradius_m = 1e-3\n"
         "radius_spread = 0.2\nseed = 2\n" +
         extra_packing + "[solid]\nmaterial = \"glass\"\n" + rest;
}

TEST(DemPeriodic, TargetPorosityIsReachedByTheFriction) {
  const Scene scene = parse_scene(periodic_scene("", "[dem]\ntarget_porosity = 0.41\n"), "p.toml", ".");
  const GeneratedBed bed = settle_scene_bed(scene, MaterialLibrary::builtin());
  EXPECT_NEAR(bed.summary.core_porosity.value(), 0.41, 0.01);
  EXPECT_GE(bed.summary.target_settles, 2);  // friction 1 is looser than that
}

TEST(DemPeriodic, TheNetworkOnTheCellGivesTheFluidAtKsEqualKfWithItsContactSpots) {
  // k_s = k_f, air at 10 MPa: the network on the DEM cell gives k_f less the temperature jump's share (M/d about
  // 1e-8 on spheres of 0.1 m: -2.4e-8 apart). radical_face weights a contact's excess over its bare pair by
  // (k_s - k_f)/k_s; before (issue 36) the spots' shadows, cut off at the small faces' edges, made it +0.107%.
  auto scene_text = [](const std::string& radius_m) {
    return "[packing]\nsource = \"dem\"\ngenerator = \"periodic3d\"\nparticles = 200\nradius_m = " + radius_m +
           "\nradius_spread = 0.2\nseed = 4\n[solid]\nmaterial = \"glass\"\nconductivity_W_per_mK = 0.0262\n"
           "[fluid]\ngas = \"air\"\npressure_Pa = 1e7\ntemperature_K = 300\n[boundary]\nkind = \"periodic\"\n"
           "axis = \"y\"\n";
  };
  for (const std::string radius_m : {"0.05", "0.5"}) {
    const Scene scene = parse_scene(scene_text(radius_m), "p.toml", ".");
    const RunResult r = run_scene(scene, MaterialLibrary::builtin());
    ASSERT_TRUE(r.ok()) << r.failure();
    EXPECT_EQ(r.conduction_model, "radical_face");
    EXPECT_GT(r.contacts->size(), 200u);
    // The jump's share falls with the size; at 0.5 m it is under the done-when's 1e-8.
    const double tolerance = radius_m == "0.05" ? 5e-8 : 1e-8;
    EXPECT_NEAR(r.keff.k_eff_W_per_mK / 0.0262, 1.0, tolerance) << "radius " << radius_m << " m";
  }
}

TEST(DemPeriodic, TheSceneRefusesWhatACellCannotHave) {
  auto refused = [](const std::string& text, const std::string& place) {
    try {
      parse_scene(text, "p.toml", ".");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(place), std::string::npos) << e.what();
    }
  };
  refused(periodic_scene("load_kg = 10\n", ""), "load_kg");
  refused(periodic_scene("cylinder_radius_m = 0.02\n", ""), "cylinder_radius_m");
  refused(periodic_scene("", "[boundary]\nkind = \"slab\"\n"), "[boundary] kind");
  refused(periodic_scene("radius_spread = 0.7\n", ""), "radius_spread");
  refused(
      "[packing]\nsource = \"dem\"\ngenerator = \"coaxial3d\"\nload_kg = 1\nstress_Pa = 1e4\n[solid]\n"
      "material = \"glass\"\n",
      "stress_Pa");
  // No [boundary]: a periodic cell.
  EXPECT_EQ(parse_scene(periodic_scene("", ""), "p.toml", ".").boundary.kind, BoundaryKind::periodic);
}

}  // namespace
}  // namespace tpdnet::test
