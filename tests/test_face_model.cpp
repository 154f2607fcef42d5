// The face models (radical_face, face_tubes) against exact values: the face outline's angle function and
// area; the tubes at k_s = k_f (the two-point flux k A / d, exact for a uniform medium), whose network on
// periodic sc, bcc and fcc lattices gives k_f at any spacing; the solid in a cube face's prism (half the
// sphere); the model on unit cells against Kushch's multipole values (Micromechanics of Composites,
// Elsevier 2013, Tables 3.1-3.3) and inside the Hashin-Shtrikman bounds; its contact against the resolved
// solve on a touching cell in vacuum; its compiled factors against the calibration's fit file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "csv_support.hpp"
#include "test_support.hpp"
#include "tpdnet/physics/conduction_formulas.hpp"
#include "tpdnet/physics/correlations.hpp"
#include "tpdnet/physics/face_shape.hpp"
#include "tpdnet/resolve/resolve.hpp"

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

TEST(FaceTubes, IsothermalSphereOnACubeFaceIntegratesInClosedForm) {
  // Touching spheres (d = 2R) on a cube face of half-side R, k = 1 except an isothermal sphere i: the tubes
  // run from i's surface, length 2R - u (u = sqrt(R^2 - rho^2)) over the disc and 2R over the corners:
  //   2 pi int_0^R u du / (2R - u) + (4 - pi) R^2 / (2R) = 2 pi R (2 ln 2 - 1) + (4 - pi) R / 2.
  // The integrand ends in a square root at the rim rho = R, which the quadrature's flat-ended pieces take
  // (plain Gauss-Legendre pieces: 3e-4 off).
  const double R = 1e-3;
  const conduction::FaceTubes t = conduction::face_tubes_W_per_K(square(R), R, R, 2.0 * R, 0.0, 1e12, 1.0, 1.0, 0.0);
  const double exact = 2.0 * pi * R * (2.0 * std::log(2.0) - 1.0) + (4.0 - pi) * R / 2.0;
  // The axis below the tubes' lower end is left out: 1e-6 R here (touching spheres: no gap to set it), -5.2e-8
  // of the whole; the lower end 1e-3 rho_c with the solids' resistance in rho_c (before issue 38) was 1.4e-3 R.
  EXPECT_NEAR((t.uniform_W_per_K + t.excess_W_per_K) / exact, 1.0, 2e-7);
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
  double c, alpha, tolerance;
};

TEST(RadicalFace, UnitCellsAgainstKushchsMultipoleValues) {
  // Kushch 2013 (data/reference/kushch2013.csv, as in test_resolve.cpp), within 5%. The cells sc 0.4, 0.5, bcc 0.6
  // and fcc 0.6 are held out of the calibration (scripts/calibrate-radical-face.py HELD_OUT_CELLS), sc 0.1 is a
  // fitted cell; 10, 100 and 1000 are fitted contrasts, 1e8 (an ideal conductor) lies beyond the last node, 1e4.
  // Measured: sc 0.5 -1.01%, -2.15%, -2.08% at 10, 1000, 1e8; sc 0.4 +0.85%; bcc 0.6 +4.05%; fcc 0.6 +0.88%; sc 0.1 at
  // 1e8 +0.81%.
  const std::vector<Exact> cases{{"sc", 0.5, 10.0, 0.05}, {"sc", 0.5, 1000.0, 0.05}, {"sc", 0.5, 1e8, 0.05},
                                 {"sc", 0.4, 10.0, 0.05}, {"bcc", 0.6, 10.0, 0.05},  {"fcc", 0.6, 100.0, 0.05},
                                 {"sc", 0.1, 1e8, 0.05}};
  for (const Exact& e : cases) {
    const double k = run_text(cell_scene(e.kind, e.c, e.alpha, "radical_face")).keff.k_eff_W_per_mK / air_k_300K;
    EXPECT_NEAR(k / kushch_k_over_km(e.kind, e.c, e.alpha), 1.0, e.tolerance)
        << e.kind << " c = " << e.c << " alpha = " << e.alpha;
  }
}

TEST(RadicalFace, InsideTheHashinShtrikmanBoundsOnUnitCells) {
  // The bounds hold for every isotropic two-phase medium: tested as bounds, to the fit table's rounding to four
  // decimals (1e-5 of k; some fitted cells sit on a bound). On cells held out of the calibration (sc 0.15, 0.4,
  // 0.5, bcc 0.6, fcc 0.6) at every contrast, 30 and 300 never fitted, and on the touching-most fitted cells (gaps
  // of 0.1% of the radius) at 1.5, where the bounds were not the fit's constraint (their band, 0.3-0.4% wide, is
  // narrower than the model's spread over the cells). Known misses at 1.5 are listed: each must still miss (when
  // a recalibration brings one inside, take it off the list) and by under 0.2%; every other case is inside.
  struct Miss {
    std::string kind;
    double c;
  };
  // Measured: sc 0.15 0.150% under the lower bound, bcc 0.6 0.083% over the upper, the touching sc and fcc
  // cells 0.011% and 0.102% under the lower (the old fit on cells alone: 0.106% and 0.336%).
  const std::vector<Miss> known_misses_at_1_5{{"sc", 0.15}, {"bcc", 0.6}, {"sc", 0.522814}, {"fcc", 0.739371}};
  struct Cell {
    std::string kind;
    double c;
    bool held_out;  // else fitted, and tested at 1.5 alone
  };
  const double gap = std::pow(1.0 + 0.001 / 2.0, 3);  // the calibration's c = c_touching / (1 + gap / 2R)^3
  const std::vector<Cell> cells{{"sc", 0.15, true},      {"sc", 0.4, true},  {"sc", 0.5, true},
                                {"bcc", 0.6, true},      {"fcc", 0.6, true}, {"sc", 0.522814, false},
                                {"fcc", 0.739371, false}};
  EXPECT_NEAR(cells[5].c, pi / 6 / gap, 1e-6);
  EXPECT_NEAR(cells[6].c, pi * std::sqrt(2.0) / 6 / gap, 1e-6);
  for (const auto& [kind, c, held_out] : cells)
    for (double alpha : {1.5, 3.0, 10.0, 30.0, 100.0, 300.0, 1e3, 1e4}) {
      if (!held_out && alpha != 1.5) continue;
      const double k = run_text(cell_scene(kind, c, alpha, "radical_face")).keff.k_eff_W_per_mK;
      const double ks = alpha * air_k_300K, e = 1.0 - c, rounding = 1e-5;
      const double lower = correlations::hashin_shtrikman_lower_W_per_mK(ks, air_k_300K, e);
      const double upper = correlations::hashin_shtrikman_upper_W_per_mK(ks, air_k_300K, e);
      const std::string what = kind + " c = " + num(c) + " alpha = " + num(alpha);
      const bool listed = alpha == 1.5 && std::any_of(known_misses_at_1_5.begin(), known_misses_at_1_5.end(),
                                                      [&](const Miss& m) { return m.kind == kind && m.c == c; });
      const double outside = std::max(lower - k, k - upper) / k;  // > 0: outside the band
      if (listed) {
        EXPECT_GT(outside, rounding) << what << ": now inside the bounds; take it off the known misses";
        EXPECT_LT(outside, 2e-3) << what;
      } else {
        EXPECT_LE(outside, rounding) << what << " (k " << k << ", bounds " << lower << " .. " << upper << ")";
      }
    }
}

// The held-out periodic random bed of the calibration (data/calibration/held_out_bed.toml, 500 glass spheres apart;
// scripts/random-bed-references.py) at one contrast, as the script solves it.
RunResult held_out_bed(double alpha) {
  const std::filesystem::path dir = std::filesystem::path(TPDNET_SOURCE_DIR) / "data" / "calibration";
  std::string toml = slurp(dir / "held_out_bed.toml");
  const std::string glass = "material = \"glass\"\n";
  toml.insert(toml.find(glass) + glass.size(), "conductivity_W_per_mK = " + num(alpha * air_k_300K) + "\n");
  return run_text(toml, dir);
}

TEST(RadicalFace, HeldOutRandomBedAgainstItsResolve) {
  // Never fitted: a fourth periodic DEM bed (friction 0.15, radii +-30%, solid fraction 0.592) at every contrast,
  // 30 and 300 never fitted on any case. The reference is tpdnet resolve's (an independent method: the heat
  // equation on a grid, Richardson extrapolated; data/calibration/random_beds.csv with its error estimate). The
  // network must lie within 3% of it (measured -0.23% to -2.06%, the largest at 30, against the references re-run
  // with the films' cores as links; -0.13% to -2.38% against the earlier ones, on which the factors were fitted;
  // the old fit on unit cells alone gave -0.33% to -4.84%) and inside the Hashin-Shtrikman bounds but for the lower
  // one at 1.5 (measured 0.15% under it; the resolve itself 0.08% over it).
  const CsvTable table = read_csv_table(std::string(TPDNET_SOURCE_DIR) + "/data/calibration/random_beds.csv");
  int rows = 0;
  for (std::size_t row = 0; row < table.rows.size(); ++row) {
    if (table.rows[row].at(table.column("bed")) != "held_out") continue;
    ++rows;
    EXPECT_EQ(table.rows[row].at(table.column("role")), "held-out");
    const double alpha = table.number(row, "k_s_over_k_f"), resolved = table.number(row, "k_resolved_over_k_f"),
                 c = table.number(row, "solid_fraction");
    const RunResult r = held_out_bed(alpha);
    const double k = r.keff.k_eff_W_per_mK / air_k_300K;
    EXPECT_NEAR(k / resolved, 1.0, 0.03) << "alpha = " << alpha << " (resolved " << resolved << ")";
    const double lower = correlations::hashin_shtrikman_lower_W_per_mK(alpha * air_k_300K, air_k_300K, 1.0 - c);
    const double upper = correlations::hashin_shtrikman_upper_W_per_mK(alpha * air_k_300K, air_k_300K, 1.0 - c);
    EXPECT_LE(k * air_k_300K, upper * (1.0 + 1e-4)) << alpha;  // the CSV's solid fraction has four decimals
    if (alpha != 1.5) {
      EXPECT_GE(k * air_k_300K, lower * (1.0 - 1e-4)) << alpha;
    }
  }
  EXPECT_EQ(rows, 8);
}

TEST(RadicalFace, SpreadingFactorTableIsTheCalibrationsFit) {
  // The compiled nodes are data/calibration/radical_face_fit.csv (scripts/calibrate-radical-face.py).
  const CsvTable fit = read_csv_table(std::string(TPDNET_SOURCE_DIR) + "/data/calibration/radical_face_fit.csv");
  ASSERT_EQ(fit.rows.size(), 6u);  // six contrasts
  for (const char* name : {"k_s_over_k_f", "C0", "C1", "C2"}) EXPECT_TRUE(fit.has(name)) << name;
  for (std::size_t k = 0; k < fit.rows.size(); ++k) {
    const double alpha = fit.number(k, "k_s_over_k_f");
    const conduction::SpreadingFactor C = conduction::radical_face_spreading_factor(alpha);
    EXPECT_NEAR(C.base, fit.number(k, "C0"), 1e-12) << alpha;
    EXPECT_NEAR(C.per_outside_share, fit.number(k, "C1"), 1e-12) << alpha;
    EXPECT_NEAR(C.per_outside_share_squared, fit.number(k, "C2"), 1e-12) << alpha;
  }
  const conduction::SpreadingFactor one = conduction::radical_face_spreading_factor(1.0);
  EXPECT_EQ(one.base, 1.0);
  EXPECT_EQ(one.per_outside_share, 0.0);
  EXPECT_EQ(one.per_outside_share_squared, 0.0);
}

TEST(RadicalFace, ContactCarriesTheSpheresOwnResistance) {
  // H_c = 1/(1/(2 k a) + 1/(k R)) for equal spheres; a held (isothermal) side adds nothing.
  EXPECT_NEAR(conduction::contact_with_spheres_W_per_K(2.0 * 1.0 * 0.05, 1.0, 1.0, 1.0, 1.0), 1.0 / (10.0 + 1.0),
              1e-15);
  EXPECT_NEAR(conduction::contact_with_spheres_W_per_K(0.1, 1.0, 1.0, 1e12, 1.0), 1.0 / (10.0 + 0.5), 1e-9);
  EXPECT_EQ(conduction::contact_with_spheres_W_per_K(0.0, 1.0, 1.0, 1.0, 1.0), 0.0);
  // Against the resolved solve (an independent method) on a touching sc cell in vacuum, a/R = 0.05:
  // measured -0.1% (2 k_s a alone: +9.5%); the resolve's own estimate is 1.2%.
  const std::string toml =
      "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [3, 3, 3]\nradius_m = 0.5e-3\nspacing_m = 1.0e-3\n"
      "contact_force_N = 2.75\n[solid]\nmaterial = \"glass\"\n[fluid]\ngas = \"vacuum\"\n[conduction]\n"
      "model = \"radical_face\"\n[boundary]\nkind = \"periodic\"\n";
  const RunResult network = run_text(toml);
  resolve::ResolveOptions options;
  options.cells_per_diameter = 96.0;
  options.neck_min_cells = 4.0;
  const resolve::ResolveResult resolved =
      resolve::resolve_scene(parse_scene(toml, "test.toml", "."), MaterialLibrary::builtin(), options);
  EXPECT_NEAR(network.keff.k_eff_W_per_mK / resolved.k_eff.value, 1.0, 0.03);
}

TEST(RadicalFace, TouchingCellsAgainstTheResolvedSolve) {
  // Touching sc cells with necks of a/R = 0.05 in air at 10 MPa against the resolve (an independent method;
  // 96 cells per diameter, 4 across the neck): measured -2.3% at k_s/k_f = 10 and -0.8% at 100 (before the
  // spot's shadow on the gas and the spheres' resistance: +3% and +15%). Not tested here, measured (tpdnet
  // resolve --omit-necks at 96 cells per diameter, 42 s at 100, too long for the suite): the same cells
  // without their necks give -2.2% at 10 and +7.9% at 100, and at 100 the network's neck adds 3.3% where the
  // resolve's adds 12.5%: the touching total is right by compensation, for issue 36's recalibration. (The check
  // that stood here, that a neck never lowers the conductance, held by the model's own floor.)
  for (const auto& [alpha, tolerance] : std::vector<std::pair<double, double>>{{10.0, 0.04}, {100.0, 0.04}}) {
    auto touching = [alpha](double force_N) {
      return "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [3, 3, 3]\nradius_m = 0.5e-3\n"
             "spacing_m = 1.0e-3\ncontact_force_N = " +
             num(force_N) + "\n[solid]\nmaterial = \"glass\"\nconductivity_W_per_mK = " + num(alpha * air_k_300K) +
             "\n[fluid]\ngas = \"air\"\npressure_Pa = 1e7\ntemperature_K = 300\n[conduction]\nmodel = "
             "\"radical_face\"\n[boundary]\nkind = \"periodic\"\n";
    };
    resolve::ResolveOptions options;
    options.cells_per_diameter = 96.0;
    options.neck_min_cells = 4.0;
    const double resolved =
        resolve::resolve_scene(parse_scene(touching(2.75), "test.toml", "."), MaterialLibrary::builtin(), options)
            .k_eff.value;
    const double network = run_text(touching(2.75)).keff.k_eff_W_per_mK;
    EXPECT_NEAR(network / resolved, 1.0, tolerance) << "alpha = " << alpha;
  }
}

TEST(RadicalFace, HeldFactorsReplaceTheTable) {
  // [conduction] face_factor_base = 1, face_factor_outside = 0 is face_tubes (C = 1), bit for bit; the keys
  // go together and belong to radical_face.
  std::string held = cell_scene("fcc", 0.6, 100.0, "radical_face");
  held.replace(held.find("[boundary]"), 0, "face_factor_base = 1.0\nface_factor_outside = 0.0\n");
  EXPECT_EQ(run_text(held).keff.k_eff_W_per_mK,
            run_text(cell_scene("fcc", 0.6, 100.0, "face_tubes")).keff.k_eff_W_per_mK);
  EXPECT_NE(run_text(held).keff.k_eff_W_per_mK,
            run_text(cell_scene("fcc", 0.6, 100.0, "radical_face")).keff.k_eff_W_per_mK);
  auto refused = [](std::string toml, const std::string& keys, const std::string& needle) {
    toml.replace(toml.find("[boundary]"), 0, keys);
    try {
      run_text(toml);
      ADD_FAILURE() << keys << " was accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  refused(cell_scene("fcc", 0.6, 100.0, "radical_face"), "face_factor_base = 1.0\n", "go together");
  refused(cell_scene("fcc", 0.6, 100.0, "vargas2002"), "face_factor_base = 1.0\nface_factor_outside = 0.5\n",
          "vargas2002");
  refused(cell_scene("fcc", 0.6, 100.0, "radical_face"), "face_factor_base = -1.0\nface_factor_outside = 0.5\n",
          "face_factor_base");
  refused(cell_scene("fcc", 0.6, 100.0, "radical_face"), "face_factor_outside_squared = 1.0\n", "goes with");
  refused(cell_scene("fcc", 0.6, 100.0, "radical_face"),
          "face_factor_base = 1.0\nface_factor_outside = 0.5\nface_factor_outside_squared = -2.0\n", "non-positive");
  // C2 = 0 is the two-factor form, bit for bit.
  std::string squared = held;
  squared.replace(squared.find("[boundary]"), 0, "face_factor_outside_squared = 0.0\n");
  EXPECT_EQ(run_text(squared).keff.k_eff_W_per_mK, run_text(held).keff.k_eff_W_per_mK);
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
