// DEM: the contact law against Hertz, restitution and Coulomb; settled beds against the load, force
// balance, determinism, softening, and plausible 3-D packing statistics.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>

#include "scene/scene_bed.hpp"
#include "test_support.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/bed/materials.hpp"
#include "tpdnet/dem/dem.hpp"
#include "tpdnet/dem/generators.hpp"
#include "tpdnet/run/run.hpp"
#include "tpdnet/scene/scene.hpp"

using namespace tpdnet;
using namespace tpdnet::dem;

namespace {

const Solid& steel() {
  static const MaterialLibrary lib = MaterialLibrary::builtin();
  return lib.solid("ss304");
}

double norm3(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

// Two equal spheres approaching head-on along x at relative speed `speed`; returns the relative speed
// after the collision, measured from the positions at two times after separation.
double rebound_speed(double restitution, double speed) {
  const double r = 3e-3;
  const DemContactLaw law = make_contact_law(steel(), restitution, 1e-3);
  DemSystem sys;
  sys.position_m = {{0.0, 0.0, 0.0}, {2.0 * r * 1.0001, 0.0, 0.0}};
  sys.radius_m = {r, r};
  sys.velocity_m_per_s = {{0.5 * speed, 0.0, 0.0}, {-0.5 * speed, 0.0, 0.0}};
  DemParameters p;
  p.time_step_s = 2e-7;  // about 1/200 of the contact time at these speeds
  p.local_damping = 0.0;
  p.viscous_decay_steps = 0.0;
  p.rattler_decay_steps = 0.0;
  p.stop.kinetic_ratio = 0.0;  // never met: run to max_steps
  p.reference_force_N = 1.0;
  auto gap_after = [&](long steps) {
    p.stop.max_steps = steps;
    p.stop.check_interval = static_cast<int>(steps);
    const SettledState s = settle(sys, law, p);
    EXPECT_TRUE(s.contacts.empty());
    return s.position_m[1][0] - s.position_m[0][0];
  };
  const long n1 = 20000, n2 = 30000;  // both well after separation
  return (gap_after(n2) - gap_after(n1)) / (static_cast<double>(n2 - n1) * p.time_step_s);
}

BedSpec small_bed2d() {
  BedSpec b;
  b.generator = Generator::bed2d;
  b.per_row = 10;
  b.rows = 10;
  b.removal_fraction = 0.05;
  b.load_N = 20.0;
  b.seed = 7;
  return b;
}

}  // namespace

TEST(DemContactLaw, NormalForceIsHertz) {
  const double E = steel().youngs_modulus_Pa, nu = steel().poisson_ratio, scale = 0.01;
  const DemContactLaw law = make_contact_law(steel(), 0.5, scale);
  const double r = 3e-3, R = r / 2.0;
  const double E_star = scale * E / (2.0 * (1.0 - nu * nu));  // like spheres, Johnson (1987) eq. 4.22
  for (double delta : {1e-8, 1e-7, 1e-6, 1e-5}) {
    PairKinematics k;
    k.normal = {1.0, 0.0, 0.0};
    k.overlap_m = delta;
    k.effective_radius_m = R;
    k.effective_mass_kg = 1e-3;
    Vec3 shear{0.0, 0.0, 0.0};
    const PairForce f = pair_force(k, law, 1e-6, shear);
    const double hertz = 4.0 / 3.0 * E_star * std::sqrt(R) * std::pow(delta, 1.5);
    EXPECT_NEAR(f.elastic_normal_N, hertz, 1e-12 * hertz) << delta;
    EXPECT_NEAR(f.normal_N, hertz, 1e-12 * hertz);          // at rest: no damping
    EXPECT_NEAR(f.force_on_i_N[0], -hertz, 1e-12 * hertz);  // pushes i away from j
    EXPECT_EQ(f.tangential_N[0] + f.tangential_N[1] + f.tangential_N[2], 0.0);
  }
  Vec3 shear{1.0, 1.0, 1.0};
  PairKinematics apart;
  apart.overlap_m = -1e-6;
  EXPECT_EQ(pair_force(apart, law, 1e-6, shear).normal_N, 0.0);
  EXPECT_EQ(norm3(shear), 0.0);  // the spring is released when the contact opens
}

TEST(DemContactLaw, CollisionsReboundWithTheRestitutionCoefficient) {
  // The damping is calibrated on the dimensionless collision; here the dimensional two-sphere collision is
  // integrated by the DEM itself and the rebound measured. Hertz with this damping gives a restitution
  // independent of the impact speed, so two speeds must agree too.
  for (double e : {0.3, 0.5, 0.9}) {
    for (double v : {0.05, 0.5}) {
      const double after = rebound_speed(e, v);
      EXPECT_NEAR(after / v, e, 0.01 * e) << "e " << e << " v " << v;
    }
  }
  EXPECT_NEAR(rebound_speed(1.0, 0.2) / 0.2, 1.0, 1e-3);  // undamped: elastic
  EXPECT_DOUBLE_EQ(restitution_for_damping(0.0), 1.0);
  EXPECT_GT(restitution_for_damping(0.5), restitution_for_damping(1.0));
}

TEST(DemContactLaw, SlidingObeysCoulomb) {
  const DemContactLaw law = make_contact_law(steel(), 0.5, 0.01);
  PairKinematics k;
  k.normal = {0.0, 0.0, 1.0};
  k.overlap_m = 2e-6;
  k.effective_radius_m = 1.5e-3;
  k.effective_mass_kg = 4.5e-4;
  k.relative_velocity_m_per_s = {1e-3, 0.0, 0.0};  // tangential
  const double dt = 1e-7;
  const double kt = 8.0 * law.effective_shear_modulus_Pa * std::sqrt(k.effective_radius_m * k.overlap_m);
  Vec3 shear{0.0, 0.0, 0.0};
  bool slid = false;
  for (int step = 1; step <= 20000; ++step) {
    const PairForce f = pair_force(k, law, dt, shear);
    const double ft = norm3(f.tangential_N), limit = law.friction * f.normal_N;
    EXPECT_LE(ft, limit * (1.0 + 1e-12));
    EXPECT_LE(f.tangential_N[0], 0.0);  // opposes the sliding
    if (!f.sliding) {
      // Stuck: the Mindlin spring on the accumulated displacement plus its damping.
      const double spring = kt * step * dt * 1e-3;
      const double damping = law.damping_coefficient * std::sqrt(k.effective_mass_kg * kt) * 1e-3;
      EXPECT_NEAR(ft, std::min(spring + damping, limit), 1e-9 * limit);
    } else {
      slid = true;
      EXPECT_NEAR(ft, limit, 1e-12 * limit);  // sliding: exactly mu F_n
    }
  }
  EXPECT_TRUE(slid);
}

TEST(DemSettle, SmallBedCarriesTheLoadInForceBalance) {
  DemSettings st;
  const BedSpec spec = small_bed2d();
  const GeneratedBed bed = generate_bed(spec, steel(), st);
  const SettleReport& r = bed.summary.settle;
  ASSERT_TRUE(r.converged);
  EXPECT_NEAR(r.piston_force_N, spec.load_N, 0.01 * spec.load_N);
  EXPECT_LE(r.force_ratio, st.stop.force_ratio);
  // Independently of the integrator's own bookkeeping: the exported contact forces (normal and friction)
  // of the particles against the bottom wall must add up to the load (the side walls are frictionless and
  // push only along x).
  double y_min = 1e300;
  for (const auto& p : bed.packing.particles) y_min = std::min(y_min, p.position_m[1]);
  std::vector<Vec3> net(bed.packing.size(), {0.0, 0.0, 0.0});
  for (std::size_t k = 0; k < bed.contacts.size(); ++k) {
    const auto& c = bed.contacts[k];
    const Vec3& a = bed.packing.particles[c.i].position_m;
    const Vec3& b = bed.packing.particles[c.j].position_m;
    Vec3 n{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double d = norm3(n);
    for (int q = 0; q < 3; ++q) {
      const double on_i = -c.force_N * n[q] / d + bed.tangential_N[k][q];
      net[c.i][q] += on_i;
      net[c.j][q] -= on_i;
    }
  }
  double bottom = 0.0;
  for (std::size_t i = 0; i < bed.packing.size(); ++i)
    if (bed.packing.particles[i].position_m[1] < y_min + 0.5 * spec.radius_m) bottom -= net[i][1];
  EXPECT_NEAR(bottom, spec.load_N, 0.01 * spec.load_N);
  // Every particle away from the walls is in balance on its contacts alone.
  double mean = 0.0;
  for (const auto& c : bed.contacts) mean += c.force_N / static_cast<double>(bed.contacts.size());
  const Box box = sphere_bounding_box(bed.packing);
  for (std::size_t i = 0; i < bed.packing.size(); ++i) {
    const Vec3& p = bed.packing.particles[i].position_m;
    const double rad = spec.radius_m;
    if (p[0] < box.lo[0] + 1.5 * rad || p[0] > box.hi[0] - 1.5 * rad || p[1] < box.lo[1] + 1.5 * rad ||
        p[1] > box.hi[1] - 1.5 * rad)
      continue;
    EXPECT_LT(norm3(net[i]), 2.0 * st.stop.force_ratio * mean) << "particle " << i;
  }
}

TEST(DemSettle, SameSeedSameBedOnAnyThreadCount) {
  DemSettings st;
  const BedSpec spec = small_bed2d();
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const GeneratedBed one = generate_bed(spec, steel(), st);
  omp_set_num_threads(std::max(2, threads));
  const GeneratedBed two = generate_bed(spec, steel(), st);
  omp_set_num_threads(threads);
  ASSERT_EQ(one.packing.size(), two.packing.size());
  ASSERT_EQ(one.contacts.size(), two.contacts.size());
  for (std::size_t i = 0; i < one.packing.size(); ++i)
    for (int d = 0; d < 3; ++d)
      EXPECT_EQ(one.packing.particles[i].position_m[d], two.packing.particles[i].position_m[d]);
  for (std::size_t k = 0; k < one.contacts.size(); ++k) EXPECT_EQ(one.contacts[k].force_N, two.contacts[k].force_N);
  BedSpec other = spec;
  other.seed = spec.seed + 1;
  const GeneratedBed three = generate_bed(other, steel(), st);
  EXPECT_NE(three.packing.particles[0].position_m[0], one.packing.particles[0].position_m[0]);
}

TEST(DemSettle, ForceNetworkIsInsensitiveToTheSoftening) {
  // The dynamics run with E scaled down; conduction uses the real E* with the equilibrium forces. Those
  // forces are set by the load and the geometry, so a four-fold change of the softening must leave the
  // mean contact force and the bed's vacuum k_eff nearly unchanged.
  const BedSpec spec = small_bed2d();
  std::vector<double> mean_force, keff;
  for (double scale : {0.01, 0.04}) {
    DemSettings st;
    st.modulus_scale = scale;
    const GeneratedBed bed = generate_bed(spec, steel(), st);
    ASSERT_TRUE(bed.summary.settle.converged);
    double sum = 0.0;
    for (const auto& c : bed.contacts) sum += c.force_N;
    mean_force.push_back(sum / static_cast<double>(bed.contacts.size()));
    // k_eff in vacuum through the normal pipeline, from a scene that reads this bed.
    const test::TempDir tmp;
    const auto& dir = tmp.path();
    write_packing_csv(bed.packing, dir / "bed.csv");
    write_contact_forces_csv(bed.contacts, dir / "bed.contacts.csv");
    const Scene s = parse_scene(test::scene_text("soft_bed_file"), "soft.toml", dir);
    const RunResult run = run_scene(s, MaterialLibrary::builtin());
    ASSERT_TRUE(run.ok());
    keff.push_back(run.keff.k_eff_W_per_mK);
  }
  EXPECT_NEAR(mean_force[1] / mean_force[0], 1.0, 0.05);
  EXPECT_NEAR(keff[1] / keff[0], 1.0, 0.05);
}

TEST(DemSettle, TwoThousandSpheresSameBedOnOneTwoAndThreeThreads) {
  // Large enough to start threads (500 and more), with the piston that once made the team size matter:
  // the first 8 000 steps of a 2 000-sphere coaxial settle (the piston bears on the bed by then), bit for bit on 1, 2
  // and 3 threads (the state after a fixed number of steps: every later step is the same function of it).
  BedSpec b;
  b.generator = Generator::coaxial3d;
  b.particles = 2000;
  b.cylinder_radius_m = 10.0 * b.radius_m;
  DemSettings st;
  st.stop.max_steps = 8000;
  const int threads = omp_get_max_threads();
  std::vector<GeneratedBed> beds;
  for (const int t : {1, 2, 3}) {
    omp_set_num_threads(t);
    beds.push_back(generate_bed(b, steel(), st));
  }
  omp_set_num_threads(threads);
  for (std::size_t run = 1; run < beds.size(); ++run) {
    ASSERT_EQ(beds[run].packing.size(), beds[0].packing.size());
    int differing = 0;
    for (std::size_t i = 0; i < beds[0].packing.size(); ++i)
      for (int d = 0; d < 3; ++d)
        differing += beds[run].packing.particles[i].position_m[d] != beds[0].packing.particles[i].position_m[d];
    EXPECT_EQ(differing, 0) << run + 1 << " threads";
    EXPECT_EQ(beds[run].summary.settle.piston_force_N, beds[0].summary.settle.piston_force_N);
  }
}

TEST(DemSettle, ThreeDimensionalBedIsPlausible) {
  // A small coaxial3d bed. Plausible ranges for monodisperse frictional spheres: solid fraction between
  // random loose packing (about 0.55, Onoda & Liniger, Phys. Rev. Lett. 64, 2727, 1990) less a wall
  // allowance for a cylinder only 10 diameters across (0.50), and random close packing (0.64, Scott &
  // Kilgour, J. Phys. D 2, 863, 1969); mean coordination of the load-bearing particles between the
  // isostatic limits 4 (infinite friction) and 6 (frictionless) (Silbert et al., Phys. Rev. E 65, 031304, 2002),
  // widened by 0.5 for the walls that also support the particles.
  BedSpec b;
  b.generator = Generator::coaxial3d;
  b.particles = 1200;
  b.cylinder_radius_m = 10.0 * b.radius_m;  // 5 diameters
  b.load_N = 20.0;
  const GeneratedBed bed = generate_bed(b, steel(), DemSettings{});
  ASSERT_TRUE(bed.summary.settle.converged);
  EXPECT_NEAR(bed.summary.settle.piston_force_N, b.load_N, 0.01 * b.load_N);
  EXPECT_GT(bed.summary.solid_fraction, 0.50);
  EXPECT_LT(bed.summary.solid_fraction, 0.64);
  EXPECT_GT(bed.summary.mean_coordination_non_rattlers, 3.5);
  EXPECT_LT(bed.summary.mean_coordination_non_rattlers, 6.0);
  EXPECT_LT(bed.summary.settle.max_overlap_ratio, 0.02);
}

TEST(DemSettle, GravityAddsTheBedsWeightToWhatTheFloorCarries) {
  // Gravity is off by default (the seed's beds are horizontal). Switched on along the load, the floor
  // must carry the piston load plus the weight of the bed: checked from the exported contact forces.
  BedSpec spec = small_bed2d();
  spec.load_N = 5.0;
  DemSettings st;
  st.gravity_m_per_s2 = {0.0, -9.80665, 0.0};
  const GeneratedBed bed = generate_bed(spec, steel(), st);
  ASSERT_TRUE(bed.summary.settle.converged);
  EXPECT_NEAR(bed.summary.settle.piston_force_N, spec.load_N, 0.01 * spec.load_N);
  const double mass = steel().density_kg_per_m3 * 4.0 / 3.0 * M_PI * std::pow(spec.radius_m, 3);
  const double weight = static_cast<double>(bed.packing.size()) * mass * 9.80665;
  ASSERT_GT(weight, 0.1 * spec.load_N);  // large enough to be seen
  double y_min = 1e300;
  for (const auto& p : bed.packing.particles) y_min = std::min(y_min, p.position_m[1]);
  // Floor force on each bottom particle = its weight minus the net contact force on it (balance).
  double floor = 0.0;
  for (std::size_t i = 0; i < bed.packing.size(); ++i) {
    if (bed.packing.particles[i].position_m[1] >= y_min + 0.5 * spec.radius_m) continue;
    double net_y = 0.0;
    for (std::size_t k = 0; k < bed.contacts.size(); ++k) {
      const auto& c = bed.contacts[k];
      if (c.i != static_cast<int>(i) && c.j != static_cast<int>(i)) continue;
      const Vec3& a = bed.packing.particles[c.i].position_m;
      const Vec3& b = bed.packing.particles[c.j].position_m;
      const double d = std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
      const double on_i = -c.force_N * (b[1] - a[1]) / d + bed.tangential_N[k][1];
      net_y += c.i == static_cast<int>(i) ? on_i : -on_i;
    }
    floor += mass * 9.80665 - net_y;
  }
  EXPECT_NEAR(floor, spec.load_N + weight, 0.01 * (spec.load_N + weight));
}

// The DEM's team size follows the measured window times (the decision logic; no timing is measured).
#include "dem/team_size.hpp"

namespace tpdnet::test {
namespace {

TEST(DemTeamSize, KeepsTheFasterOfFullTeamAndOneThread) {
  auto settle_on = [](double full_s, double single_s) {
    dem::TeamSize team(2);
    for (int w = 0; w < 10; ++w) team.window_done(team.threads() == 1 ? single_s : full_s);
    return team.threads();
  };
  EXPECT_EQ(settle_on(1.0, 0.1), 1);   // a shared machine: one thread is 10x faster
  EXPECT_EQ(settle_on(0.1, 0.19), 2);  // an idle one: the team is faster
  dem::TeamSize lone(1);
  lone.window_done(1.0);
  EXPECT_EQ(lone.threads(), 1);
}

TEST(DemTeamSize, RetriesTheOtherSizeAndFollowsAChange) {
  dem::TeamSize team(2);
  // Slow machine first: settles on one thread; later the other load goes away and the team wins again.
  for (int w = 0; w < 5; ++w) team.window_done(team.threads() == 1 ? 0.1 : 1.0);
  ASSERT_EQ(team.threads(), 1);
  for (int w = 0; w < 200; ++w) team.window_done(team.threads() == 1 ? 0.1 : 0.05);
  EXPECT_EQ(team.threads(), 2);
}

// The scene's [solid] overrides reach the settling (tpdnet pack ignored them once): the steel's own
// friction written as an override settles the same bed bit for bit; another friction, another bed.
TEST(DemSettle, SceneSolidOverridesReachTheDynamics) {
  auto settle = [](const std::string& solid_extra) {
    const std::string text =
        "[packing]\nsource = \"dem\"\ngenerator = \"bed2d\"\nper_row = 8\nrows = 6\nradius_m = 3e-3\nload_kg = 1.0\n"
        "seed = 3\n[solid]\nmaterial = \"ss304\"\n" +
        solid_extra + "[boundary]\nkind = \"slab\"\naxis = \"y\"\n";
    return settle_scene_bed(parse_scene(text, "dem.toml", "."), MaterialLibrary::builtin()).packing;
  };
  const Packing plain = settle(""), same = settle("friction_coefficient = 0.29\n"),
                slick = settle("friction_coefficient = 0.0\n");
  ASSERT_EQ(plain.size(), same.size());
  bool identical = true, differs = false;
  for (std::size_t i = 0; i < plain.size(); ++i) {
    identical = identical && plain.particles[i].position_m == same.particles[i].position_m;
    differs = differs || plain.particles[i].position_m != slick.particles[i].position_m;
  }
  EXPECT_TRUE(identical);
  EXPECT_TRUE(differs);
}

// [dem] target_porosity: the friction search settles a small cylinder bed (500 spheres, radius 3 mm,
// cylinder 7 diameters across) to the asked porosity in its core, checked here by Monte Carlo sampling of
// the core (independent of the library's measure); a target looser than friction 1 makes is refused
// (from the first search's friction-1 settle, shared). (500 spheres: frictionless 0.36, friction 1 0.44 in the core.)
TEST(DemSettle, TargetPorosityIsReachedInTheCore) {
  auto scene = [](double target) {
    return parse_scene(
        "[packing]\nsource = \"dem\"\ngenerator = \"coaxial3d\"\nparticles = 500\nradius_m = 3e-3\n"
        "cylinder_radius_m = 0.021\ninitial_fraction = 0.25\nload_kg = 10.0\nseed = 1\n[dem]\n"
        "target_porosity = " +
            num(target) +
            "\n[solid]\nmaterial = \"ss304\"\n"
            "[boundary]\nkind = \"coaxial\"\naxis = \"z\"\nR1_m = 0.006\nR2_m = 0.015\n",
        "target.toml", ".");
  };
  FrictionTrials trials;  // the second search (same bed spec) re-uses the first one's settles
  const dem::GeneratedBed bed = settle_scene_bed(scene(0.40), MaterialLibrary::builtin(), {}, &trials);
  ASSERT_TRUE(bed.summary.core_porosity.has_value());
  EXPECT_NEAR(*bed.summary.core_porosity, 0.40, 0.01);
  EXPECT_GE(bed.summary.target_settles, 1);
  // The core: two diameters from the cylinder (radius 0.021 m), the floor (z = 0) and the top sphere.
  double z_top = 0.0;
  for (const auto& p : bed.packing.particles) z_top = std::max(z_top, p.position_m[2] + p.radius_m);
  const double margin = 0.012, R = 0.021 - margin, z_lo = margin;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  long in_core = 0, in_solid = 0;
  while (in_core < 200000) {
    const double x = R * u(rng), y = R * u(rng);
    if (x * x + y * y > R * R) continue;
    const double z = z_lo + (z_top - margin - z_lo) * 0.5 * (1.0 + u(rng));
    ++in_core;
    for (const auto& p : bed.packing.particles) {
      const double dx = x - p.position_m[0], dy = y - p.position_m[1], dz = z - p.position_m[2];
      if (dx * dx + dy * dy + dz * dz <= p.radius_m * p.radius_m) {
        ++in_solid;
        break;
      }
    }
  }
  // The library measures to the piston; the top sphere's surface stands within a radius of it.
  EXPECT_NEAR(1.0 - static_cast<double>(in_solid) / static_cast<double>(in_core), *bed.summary.core_porosity, 0.01);
  try {
    settle_scene_bed(scene(0.60), MaterialLibrary::builtin(), {}, &trials);
    FAIL() << "a porosity above the friction-1 packing was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("out of reach: friction 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tpdnet::test
