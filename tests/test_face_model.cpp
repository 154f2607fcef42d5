// The face models (radical_face, face_tubes) against exact values: the face outline's angle function and
// area; the tubes at k_s = k_f (the two-point flux k A / d, exact for a uniform medium), whose network on
// periodic sc, bcc and fcc lattices gives k_f at any spacing; the solid in a cube face's prism (half the
// sphere); and the model on unit cells against Kushch's multipole values (Micromechanics of Composites,
// Elsevier 2013, Tables 3.1-3.3) and inside the Hashin-Shtrikman bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "tpdnet/correlations.hpp"
#include "tpdnet/physics/conduction_formulas.hpp"
#include "tpdnet/physics/face_shape.hpp"

namespace {

using namespace tpdnet;
using namespace tpdnet::test;

constexpr double pi = std::numbers::pi;
constexpr double air_k_300K = 0.0262;  // data/fluids.toml at 300 K

FaceShape square(double half_side, double shift_x = 0.0) {
  const double s = half_side;
  return face_shape({{-s + shift_x, -s}, {s + shift_x, -s}, {s + shift_x, s}, {-s + shift_x, s}});
}

TEST(FaceShape, SquareAboutItsFootHasTheCircleAnglesOfElementaryGeometry) {
  const FaceShape f = square(1.0);
  EXPECT_NEAR(f.area_m2, 4.0, 1e-15);
  EXPECT_NEAR(f.far_m, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(face_angle_inside_rad(f, 0.5), 2.0 * pi, 1e-12);
  EXPECT_NEAR(face_angle_inside_rad(f, 1.5), 0.0, 1e-12);
  for (double rho : {1.05, 1.2, 1.4})  // four arcs cut off by the edges, each 2 acos(1/rho) wide
    EXPECT_NEAR(face_angle_inside_rad(f, rho), 2.0 * pi - 8.0 * std::acos(1.0 / rho), 1e-7) << rho;
  // The same polygon clockwise is the same face.
  const FaceShape cw = face_shape({{-1.0, 1.0}, {1.0, 1.0}, {1.0, -1.0}, {-1.0, -1.0}});
  EXPECT_NEAR(face_angle_inside_rad(cw, 1.2), face_angle_inside_rad(f, 1.2), 1e-15);
}

TEST(FaceShape, FootOutsideThePolygonCountsOnlyTheArcsInside) {
  // A unit square centred 3 away from the foot: compare with the arcs counted on a fine circle.
  const FaceShape f = square(0.5, 3.0);
  EXPECT_NEAR(f.area_m2, 1.0, 1e-15);
  for (double rho : {2.4, 2.6, 3.0, 3.3, 3.6}) {
    const int n = 2000000;
    int inside = 0;
    for (int k = 0; k < n; ++k) {
      const double t = 2.0 * pi * (k + 0.5) / n, x = rho * std::cos(t), y = rho * std::sin(t);
      inside += std::abs(x - 3.0) < 0.5 && std::abs(y) < 0.5;
    }
    EXPECT_NEAR(face_angle_inside_rad(f, rho), 2.0 * pi * inside / n, 2e-5) << rho;
  }
  EXPECT_NEAR(face_angle_inside_rad(f, 2.0), 0.0, 1e-12);
}

TEST(FaceTubes, EqualConductivitiesGiveTheTwoPointFluxExactly) {
  // sc-like face (square of half-side 1.1 R at d = 2.2 R) and a smaller one cut by the shadow.
  for (double half : {1.1, 0.7}) {
    const FaceShape f = square(half * 1e-3);
    const conduction::FaceTubes t = conduction::face_tubes_W_per_K(f, 1e-3, 1e-3, 2.2e-3, 0.0, 0.5, 0.5, 0.5, 0.0);
    EXPECT_NEAR(t.uniform_W_per_K / (0.5 * f.area_m2 / 2.2e-3), 1.0, 1e-13) << half;
    EXPECT_NEAR(t.excess_W_per_K / t.uniform_W_per_K, 0.0, 1e-13) << half;
  }
}

TEST(FaceTubes, ContactSpotOfAFootOutsideTheFaceCutsNothingFromIt) {
  // The spot (radius 0.1 about the foot) lies outside a unit square centred 3 away: the uniform part keeps
  // the whole face, k A / d (the spot's disc was once subtracted as pi r^2 whatever the foot's side).
  const FaceShape f = square(0.5, 3.0);
  EXPECT_NEAR(face_angle_inside_rad(f, 0.1), 0.0, 1e-15);
  const conduction::FaceTubes t = conduction::face_tubes_W_per_K(f, 1.0, 1.0, 2.0, 0.1, 0.5, 0.5, 0.5, 0.0);
  EXPECT_NEAR(t.uniform_W_per_K, 0.5 * 1.0 / 2.0, 1e-15);
  // With the foot inside, the spot's disc is cut out.
  const FaceShape g = square(0.5);
  const conduction::FaceTubes u = conduction::face_tubes_W_per_K(g, 1.0, 1.0, 2.0, 0.1, 0.5, 0.5, 0.5, 0.0);
  EXPECT_NEAR(u.uniform_W_per_K, 0.5 * (1.0 - pi * 0.01) / 2.0, 1e-15);
}

TEST(FaceTubes, SolidInACubeFacesPrismIsHalfTheSphere) {
  // The prism from the centre over a cube face of half-side a/2 >= R holds half the sphere; a smaller face
  // (a/2 < R, spheres overlapping the prism's sides) holds the sphere's part inside |y|, |z| < a/2.
  const double R = 1.0;
  const FaceShape f = square(1.05);
  EXPECT_NEAR(conduction::face_prism_solid_m3(f, R, R, 2.1) / (2.0 * pi / 3.0), 1.0, 1e-6);
}

TEST(FaceTubes, ExcessAtHighContrastApproachesTheGapIntegral) {
  // A large face between touching spheres at k_s/k_f = 1e8: the solid's resistance vanishes and the tubes
  // are the gap integral 2 pi k_f integral r dr / gap(r) out to the shadow (the closed form of
  // gas_gap_W_per_K), plus the uniform part.
  const double R = 1e-3, kf = 0.026, M = 1e-7;
  const FaceShape f = square(3.0 * R);
  const conduction::FaceTubes t = conduction::face_tubes_W_per_K(f, R, R, 2.0 * R, 0.0, 1e8 * kf, 1e8 * kf, kf, M);
  const double lens = conduction::gas_gap_W_per_K(R, R, 2.0 * R, 0.0, R, kf, M);
  const double outside = kf / (2.0 * R + M) * (f.area_m2 - pi * R * R);
  EXPECT_NEAR((t.uniform_W_per_K + t.excess_W_per_K) / (lens + outside), 1.0, 2e-4);
}

// A periodic 3^3 block of `kind` at solid fraction c with spheres of k = alpha k_air in air at 10 MPa.
std::string cell_scene(const std::string& kind, double c, double alpha, const std::string& model, double r = 0.5e-3) {
  const double n = kind == "sc" ? 1.0 : kind == "bcc" ? 2.0 : 4.0;
  const double a = r * std::cbrt(n * 4.0 * pi / (3.0 * c));
  const double nn = kind == "sc" ? a : kind == "bcc" ? std::sqrt(3.0) * a / 2.0 : a / std::sqrt(2.0);
  return "[packing]\nsource = \"lattice\"\nlattice = \"" + kind + "\"\ncells = [3, 3, 3]\nradius_m = " + num(r) +
         "\nspacing_m = " + num(nn) +
         "\n[solid]\nmaterial = \"glass\"\nconductivity_W_per_mK = " + num(alpha * air_k_300K) +
         "\n[fluid]\ngas = \"air\"\npressure_Pa = 1e7\ntemperature_K = 300\n[conduction]\n" + "model = \"" + model +
         "\"\n[boundary]\nkind = \"periodic\"\n";
}

TEST(RadicalFace, EqualConductivitiesGiveTheFluidsOnPeriodicLattices) {
  // Spheres of 0.1 m: Kennard's jump (3 nm in air at 10 MPa) is 1e-8 of the gaps.
  for (const std::string kind : {"sc", "bcc", "fcc"})
    for (double c : {0.1, 0.3, 0.5}) {
      const RunResult r = run_text(cell_scene(kind, c, 1.0, "radical_face", 0.1));
      EXPECT_NEAR(r.keff.k_eff_W_per_mK / air_k_300K, 1.0, 1e-6) << kind << " c = " << c;
    }
}

struct Exact {
  std::string kind;
  double c, alpha, k_over_kf, tolerance;
};

TEST(RadicalFace, UnitCellsAgainstKushchsMultipoleValues) {
  // Kushch 2013 Tables 3.1-3.3 (as in test_resolve.cpp). The tolerances are what the calibrated model
  // reaches (README, "radical_face"): bcc and fcc within 6%; sc, whose face prisms are its cells (the
  // insulated tubes a lower bound there), 8% low.
  const std::vector<Exact> cases{{"sc", 0.5, 10.0, 3.145, 0.08},
                                 {"sc", 0.5, 1000.0, 5.831, 0.08},
                                 {"sc", 0.4, 10.0, 2.364, 0.08},
                                 {"bcc", 0.6, 10.0, 3.618, 0.06},
                                 {"fcc", 0.6, 100.0, 5.578, 0.06}};
  for (const Exact& e : cases) {
    const double k = run_text(cell_scene(e.kind, e.c, e.alpha, "radical_face")).keff.k_eff_W_per_mK / air_k_300K;
    EXPECT_NEAR(k / e.k_over_kf, 1.0, e.tolerance) << e.kind << " c = " << e.c << " alpha = " << e.alpha;
  }
}

TEST(RadicalFace, InsideTheHashinShtrikmanBoundsOnDenseBccAndFccCells) {
  // (Not sc: there the insulated tubes are a lower bound and, at k_s/k_f = 1.5 and 3, fall 0.3-1% below HS's
  // lower bound; README, "radical_face".)
  for (const auto& [kind, c] : std::vector<std::pair<std::string, double>>{{"fcc", 0.6}, {"bcc", 0.6}, {"fcc", 0.3}})
    for (double alpha : {1.5, 3.0, 10.0, 100.0, 1e3, 1e4}) {
      const double k = run_text(cell_scene(kind, c, alpha, "radical_face")).keff.k_eff_W_per_mK;
      const double ks = alpha * air_k_300K, e = 1.0 - c;
      EXPECT_GE(k, correlations::hashin_shtrikman_lower_W_per_mK(ks, air_k_300K, e)) << kind << " alpha = " << alpha;
      EXPECT_LE(k, correlations::hashin_shtrikman_upper_W_per_mK(ks, air_k_300K, e)) << kind << " alpha = " << alpha;
    }
}

TEST(RadicalFace, TwoDimensionalBedIsRefusedNamingTheModel) {
  const std::string toml =
      "[packing]\nsource = \"lattice\"\nlattice = \"hex2d\"\ncells = [6, 6]\nradius_m = 1e-3\ncontact_force_N = 1\n"
      "[solid]\nmaterial = \"glass\"\n[fluid]\ngas = \"air\"\npressure_Pa = 1e5\n[conduction]\nmodel = "
      "\"radical_face\"\n[boundary]\nkind = \"slab\"\naxis = \"x\"\n";
  try {
    run_text(toml);
    FAIL() << "a 2-D bed was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("radical_face"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("3-D"), std::string::npos) << e.what();
  }
}

}  // namespace
