// Contacts smaller than the grid (issue 37 item 2): a neck narrower than half a cell is a link between its
// spheres' cells carrying the constriction the grid cannot resolve (resolve/neck_link). Checked on periodic
// touching sc and fcc lattices in vacuum, where the contacts carry all the heat: as a/R -> 0 the contact
// conductance tends to the two half-spaces' 2 k_s a (Holm; the isothermal disc), so k_eff tends to the lattice
// sums of it, k = H / D (sc) and 2 sqrt(2) H / D (fcc), less the spheres' own resistance, which is O(a/R).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "resolve/neck_link.hpp"
#include "resolve/periodic.hpp"
#include "test_support.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/resolve/resolve.hpp"
#include "tpdnet/scene/scene.hpp"

namespace tpdnet::test {
namespace {

using resolve::Geometry;

// A periodic block of `blocks`^3 cubic cells of the sc or fcc lattice, touching spheres of radius r and
// conductivity k_s in vacuum, every contact a neck of radius a; the mean gradient along z; the sites shifted
// off the grid's planes.
Geometry touching_lattice(const std::string& kind, int blocks, double r, double k_s, double a) {
  const bool sc = kind == "sc";
  const double edge = sc ? 2.0 * r : 2.0 * std::sqrt(2.0) * r;
  const std::vector<Vec3> basis =
      sc ? std::vector<Vec3>{{0, 0, 0}} : std::vector<Vec3>{{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  Geometry cell;
  const double L = blocks * edge;
  for (int i = 0; i < blocks; ++i)
    for (int j = 0; j < blocks; ++j)
      for (int k = 0; k < blocks; ++k)
        for (const Vec3& b : basis) {
          resolve::SolidSphere s;
          s.centre_m = {(i + b[0] + 0.23) * edge, (j + b[1] + 0.31) * edge, (k + b[2] + 0.17) * edge};
          s.radius_m = r;
          s.conductivity_W_per_mK = k_s;
          s.particle = static_cast<int>(cell.spheres.size());
          cell.spheres.push_back(s);
        }
  cell.necks = resolve::touching_necks(cell.spheres, L, 2.0 * r, a);
  cell.mean_diameter_m = 2.0 * r;
  cell.axis = 2;
  return resolve::periodize(cell, {L, L, L});
}

resolve::ResolveResult solve(const Geometry& g, double cells_per_diameter) {
  resolve::ResolveOptions o;
  o.cells_per_diameter = cells_per_diameter;
  const double L = g.domain.hi[2] - g.domain.lo[2];
  const double A = (g.domain.hi[0] - g.domain.lo[0]) * (g.domain.hi[1] - g.domain.lo[1]);
  return resolve::resolve_geometry(g, 1.0, 300.0, L / A, o);
}

TEST(NeckLinks, TheLatticesOwnRiseAtASourceIsWatsonsIntegral) {
  // The sc lattice Green's function at the origin, W / 6 with W = 1.516386059151978 (G. N. Watson, Q. J. Math.
  // 10 (1939) 266): 0.252731009858663 / (k h) on cubes.
  EXPECT_NEAR(resolve::lattice_source_rise_K_per_W({1e-4, 1e-4, 1e-4}, 2.0) * 2.0 * 1e-4, 0.252731009858663, 1e-9);
  // A box of cells h x h x 2h is the cube lattice of side h with every other plane's couplings halved and
  // doubled: its rise lies between the cubes of h and 2h (a check of the anisotropic integral's order).
  const double box = resolve::lattice_source_rise_K_per_W({1e-4, 1e-4, 2e-4}, 1.0);
  EXPECT_LT(box, resolve::lattice_source_rise_K_per_W({1e-4, 1e-4, 1e-4}, 1.0));
  EXPECT_GT(box, resolve::lattice_source_rise_K_per_W({2e-4, 2e-4, 2e-4}, 1.0));
}

// The sc chain's sphere between its two contacts, to first order in a/R: an insulated sphere's Neumann
// function about a surface point holds (1 / (4 pi k R)) ln(1 / rho) beside the half-space's 1 / (2 pi k rho)
// (Kellogg's Neumann function of the ball), so with a point source and sink at the poles the two poles differ
// by (Q / (2 pi k)) (2 / rho + (ln(4R / rho) - 1) / R). The contact discs take 1 / (4 k a) each for the 1 / rho
// parts, and their flux distribution (1 / sqrt(a^2 - rho^2), the isothermal disc) averages ln(rho / a) over two
// of its points to L = -0.1137 (Monte Carlo, 4e6 pairs, +-0.0004). So k D / (2 k_s a) = 1 / (1 + (a / R) (ln(4R / a)
// - 1 - L) / pi): 0.98401 at a/R = 0.01, 0.997647 at 0.001.
double sc_chain_first_order(double a_over_R) {
  return 1.0 / (1.0 + a_over_R * (std::log(4.0 / a_over_R) - 1.0 + 0.1137) / std::numbers::pi);
}

TEST(NeckLinks, TouchingLatticesInVacuumMeetTheirSmallContactLimits) {
  // Measured at 16 cells per diameter (levels at 7.1, 10.7, 16): sc 0.98540 +- 0.0018 at a/R = 0.01, 0.99779 +-
  // 0.00019 at 0.001, i.e. +0.14% and +0.014% of the first-order form, each within its estimate. Without the
  // curvature's log in the link the levels drifted with the cells (0.9947 to 0.9869 at 0.01) and sat 0.3%
  // above it. fcc at a/R = 0.01: its contact sum k = 2 sqrt(2) (2 k_s a) / D less the spheres' share, measured
  // 0.9789 +- 0.0042 of the sum (sc's share at this a/R is 1.6%).
  const double r = 0.5e-3, k_s = 1.0;
  for (const double a_over_R : {0.01, 0.001}) {
    const double a = a_over_R * r;
    const auto sc = solve(touching_lattice("sc", 3, r, k_s, a), 16.0);
    EXPECT_EQ(sc.linked_necks, sc.necks);
    const double ratio = sc.k_eff.value * 2.0 * r / (2.0 * k_s * a), theory = sc_chain_first_order(a_over_R);
    const double estimate = sc.k_eff.error_estimate * 2.0 * r / (2.0 * k_s * a);
    EXPECT_NEAR(ratio / theory, 1.0, 3.0 * a_over_R * a_over_R + 2e-3 * a_over_R / 0.01) << a_over_R;
    EXPECT_LE(std::abs(ratio - theory), estimate) << a_over_R;
  }
  const double a = 0.01 * r;
  const auto fcc = solve(touching_lattice("fcc", 2, r, k_s, a), 16.0);
  const double sum = 2.0 * std::sqrt(2.0) * (2.0 * k_s * a) / (2.0 * r);
  EXPECT_NEAR(fcc.k_eff.value / sum, 0.98, 0.01);
}

TEST(NeckLinks, ABedsHeldSetsAndItsLinksCarryTheChainsHeat) {
  // A slab of 2 x 2 columns of six touching ss304 spheres in vacuum (a/R = 0.01 from 0.281 N), the bottom and
  // top layers held: the four free spheres of each column lie in series between isothermal contact discs,
  // each its sc_chain_first_order resistance 1/(2 k a) + (ln(4R/a) - 1 - L)/(2 pi k R), and the columns carry
  // nothing across. Measured (16 cells per diameter): Q = 2.95311e-3 +- 9.2e-6 W against 2.95216e-3 (+0.03%).
  // The contacts lie on lines of cell centres here: a single segment through a touching point made its whole
  // face solid (0.555 W/(m K) at 7.1 cells per diameter, 3 times the contacts' heat) until such a segment was
  // blocked in vacuum.
  const std::string text =
      "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [2, 2, 6]\nradius_m = 1e-3\n"
      "contact_force_N = 0.281\n[solid]\nmaterial = \"ss304\"\n[boundary]\nkind = \"slab\"\naxis = \"z\"\n"
      "hot_K = 310\ncold_K = 300\n";
  const auto r = resolve::resolve_scene(parse_scene(text, "chain.toml", "."), MaterialLibrary::builtin(), {});
  const double R = 1e-3, a = r.min_neck_radius_m, k_s = r.solid_W_per_mK;
  ASSERT_NEAR(a / R, 0.01, 1e-4);
  EXPECT_EQ(r.linked_necks, r.necks);
  const double one_sphere = 1.0 / (2.0 * k_s * a) / sc_chain_first_order(a / R);
  const double theory = 4.0 * 10.0 / (4.0 * one_sphere);
  const auto& finest = r.levels.back();
  const double per_k = finest.heat_flow_W / finest.k_eff_W_per_mK;  // the slab's heat per unit k_eff
  EXPECT_NEAR(r.k_eff.value * per_k / theory, 1.0, 2e-3);
  EXPECT_LE(std::abs(r.k_eff.value * per_k - theory), r.k_eff.error_estimate * per_k);
  for (const auto& level : r.levels) EXPECT_NEAR(level.heat_flow_W / theory, 1.0, 0.01);
}

TEST(NeckLinks, WithoutNecksTouchingSpheresInVacuumConductNothing) {
  // The staircase of an inclined contact put much of a cell of one sphere in the other; segments beside the
  // centre line joined them (0.16 W/(m K) here before the fix). Without necks no heat may cross: refused.
  const Geometry g = touching_lattice("fcc", 2, 0.5e-3, 1.0, 0.0);
  EXPECT_THROW(solve(g, 11.3), Error);
}

TEST(NeckLinks, SmgAskedForFallsBackToPfmgWhereItBreaksDown) {
  // SMG-CG on a touching fcc block in vacuum with its links stopped at once (0 iterations, relative residual
  // 0.0975; `tpdnet resolve --smg` exited 1); PFMG-CG converges: asked for SMG, the level is solved again with
  // PFMG and says so, to the same k_eff as PFMG alone.
  const Scene scene = parse_scene(
      "[packing]\nsource = \"lattice\"\nlattice = \"fcc\"\ncells = [3, 3, 3]\nradius_m = 1e-3\ncontact_force_N = 1.0\n"
      "[solid]\nmaterial = \"glass\"\nconductivity_W_per_mK = 2.62\n[boundary]\nkind = \"periodic\"\n",
      "fcc.toml", ".");
  resolve::ResolveOptions pfmg, smg;
  smg.smg = true;
  const auto a = resolve::resolve_scene(scene, MaterialLibrary::builtin(), pfmg);
  const auto b = resolve::resolve_scene(scene, MaterialLibrary::builtin(), smg);
  ASSERT_EQ(a.levels.size(), b.levels.size());
  ASSERT_GT(b.linked_necks, 0u);
  bool fell_back = false;
  for (std::size_t l = 0; l < a.levels.size(); ++l) {
    EXPECT_NEAR(b.levels[l].k_eff_W_per_mK / a.levels[l].k_eff_W_per_mK, 1.0, 1e-8) << l;
    fell_back |= b.levels[l].solver_note.find("solved again with PFMG-CG") != std::string::npos;
  }
  EXPECT_TRUE(fell_back);
}

TEST(NeckLinks, ATouchingLatticeInAGasIsItsLinkedBlockWithItsFilms) {
  // Touching ss304 sc spheres (a/R = 0.01 from 0.2808 N) in air at 1 atm: the lattice is solved as its periodic
  // block with its contacts as links and the films between the spheres over the faces (before, its eighth cell
  // with the necks resolved gave 0.3968 +- 0.13 W/(m K), not asymptotic, the necks' check included). Against the
  // same lattice as a periodic CSV bed at another shift of the grid (0.3, 0.6, 0.45 of a lattice cell; an
  // independent discretization of the same spheres), each estimate covers the other's value. Measured at 32 cells
  // per diameter, the films' cores on the contacts' links: the block 0.4136 +- 0.0077 W/(m K) (levels 0.4138,
  // 0.4162, 0.4136), the CSV bed 0.4149 +- 0.0054 (0.4141, 0.4159, 0.4149); before the cores' links 0.4242 +-
  // 0.017 and 0.4259 +- 0.011.
  TempDir dir;
  const std::string solid_and_gas =
      "[solid]\nmaterial = \"ss304\"\n[fluid]\ngas = \"air\"\npressure_Pa = 101325\ntemperature_K = 300\n"
      "[boundary]\nkind = \"periodic\"\n";
  resolve::ResolveOptions o;
  o.cells_per_diameter = 32.0;
  const auto block = resolve::resolve_scene(
      parse_scene("[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [3, 3, 3]\nradius_m = 1e-3\n"
                  "contact_force_N = 0.2808\n" +
                      solid_and_gas,
                  "sc.toml", "."),
      MaterialLibrary::builtin(), o);
  EXPECT_NE(block.domain.find("periodic block"), std::string::npos) << block.domain;
  EXPECT_GT(block.linked_necks, 0u);
  EXPECT_NEAR(block.min_neck_radius_m / 1e-3, 0.01, 2e-4);
  const double spacing = 2e-3;
  std::ofstream csv(dir.path() / "sc.csv"), contacts(dir.path() / "sc.contacts.csv");
  csv << "x_m,y_m,z_m,radius_m\n";
  contacts << "i,j,force_N\n";
  auto index = [](int i, int j, int k) { return (i % 3) + 3 * ((j % 3) + 3 * (k % 3)); };
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        csv << num((i + 0.3) * spacing) << "," << num((j + 0.6) * spacing) << "," << num((k + 0.45) * spacing)
            << ",1e-3\n";
        for (const int other : {index(i + 1, j, k), index(i, j + 1, k), index(i, j, k + 1)})
          contacts << index(i, j, k) << "," << other << ",0.2808\n";
      }
  csv.close();
  contacts.close();
  const std::string L = num(3.0 * spacing);
  const auto bed = resolve::resolve_scene(
      parse_scene(
          "[packing]\nsource = \"file\"\npath = \"sc.csv\"\ncontacts = \"sc.contacts.csv\"\nperiodic_box_m = [" + L +
              ", " + L + ", " + L + "]\n" + solid_and_gas,
          (dir.path() / "sc.toml").string(), dir.path()),
      MaterialLibrary::builtin(), o);
  EXPECT_GT(bed.linked_necks, 0u);
  const double apart = std::abs(block.k_eff.value - bed.k_eff.value);
  EXPECT_LE(apart, block.k_eff.error_estimate);
  EXPECT_LE(apart, bed.k_eff.error_estimate);
  EXPECT_LT(block.k_eff.error_estimate, 0.05 * block.k_eff.value);
}

}  // namespace
}  // namespace tpdnet::test

namespace tpdnet::test {
namespace {

// A sc lattice of ss304 or glass spheres (r = 1 mm) 1e-4 r apart in air at 1 atm: as its graded eighth cell
// (which resolves the films on its own grid, no links) and as a periodic CSV bed of 27 spheres whose gaps lie on
// the grid's cell faces.
struct NearlyTouching {
  resolve::ResolveResult eighth_cell, block;
};
NearlyTouching nearly_touching_sc(const std::string& material, double block_cells_per_diameter, bool core_links) {
  TempDir dir;
  const std::string rest = "[solid]\nmaterial = \"" + material +
                           "\"\n[fluid]\ngas = \"air\"\npressure_Pa = 101325\ntemperature_K = 300\n"
                           "[boundary]\nkind = \"periodic\"\n";
  const double spacing = 2.0002e-3;
  resolve::ResolveOptions o;
  o.cells_per_diameter = 96.0;
  NearlyTouching out;
  out.eighth_cell = resolve::resolve_scene(
      parse_scene("[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [3, 3, 3]\nradius_m = 1e-3\n"
                  "spacing_m = " +
                      num(spacing) + "\n" + rest,
                  "sc.toml", "."),
      MaterialLibrary::builtin(), o);
  std::ofstream csv(dir.path() / "sc.csv");
  csv << "x_m,y_m,z_m,radius_m\n";
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        csv << num((i + 0.5) * spacing) << "," << num((j + 0.5) * spacing) << "," << num((k + 0.5) * spacing)
            << ",1e-3\n";
  csv.close();
  const std::string L = num(3.0 * spacing);
  o.cells_per_diameter = block_cells_per_diameter;
  o.film_core_links = core_links;
  out.block = resolve::resolve_scene(parse_scene("[packing]\nsource = \"file\"\npath = \"sc.csv\"\nperiodic_box_m = [" +
                                                     L + ", " + L + ", " + L + "]\n" + rest,
                                                 (dir.path() / "sc.toml").string(), dir.path()),
                                     MaterialLibrary::builtin(), o);
  return out;
}

TEST(FilmCoreLinks, ANearlyTouchingSteelLatticeInAirHasItsFilmsRightFromCoarseGrids) {
  // k_s/k_g = 573. Each gap's film core, micrometres across, lies inside one cell; the faces' lines there each
  // put their cells' solid in series (h/k_s), which throttles the core. As links (resolve/neck_link, on rings:
  // resolve/contact_disc) every level lies near the eighth cell's value (measured: 0.29862 +- 0.00098 W/(m K);
  // the block's levels at 4.7, 7.1 and 10.7 cells per diameter 0.2937, 0.3008, 0.2978, at 21.3, 32, 48 0.2981,
  // 0.2995, 0.2988). Without the links: 0.2843 at 7.1, 0.2848 at 10.7 (-4.6%).
  const NearlyTouching with = nearly_touching_sc("ss304", 10.67, true);
  const double reference = with.eighth_cell.k_eff.value;
  EXPECT_NEAR(reference, 0.2986, 0.002);
  EXPECT_TRUE(with.eighth_cell.k_eff.asymptotic);
  EXPECT_LT(with.eighth_cell.k_eff.error_estimate, 0.005 * reference);
  for (const auto& level : with.block.levels) {
    EXPECT_GT(level.film_core_links, 0);
    EXPECT_NEAR(level.k_eff_W_per_mK / reference, 1.0, 0.02) << level.cells_per_diameter;
  }
  EXPECT_NEAR(with.block.levels.back().k_eff_W_per_mK / reference, 1.0, 0.006);
  const NearlyTouching without = nearly_touching_sc("ss304", 10.67, false);
  EXPECT_EQ(without.block.levels.back().film_core_links, 0);
  EXPECT_LT(without.block.levels.back().k_eff_W_per_mK / reference, 0.97);  // the faces alone: the check can fail
}

TEST(FilmCoreLinks, ANearlyTouchingGlassLatticeInAirConvergesToItsEighthCell) {
  // k_s/k_g = 40, where the solid's constriction into the core weighs more: the links converge to the eighth
  // cell's 0.1671 +- 0.0012 W/(m K) from above (measured at 4.7, 7.1, 10.7 cells per diameter: +4.4%, +4.6%,
  // +0.9%; at 21.3, 32, 48: -0.4%, 0.0%, -0.4%), the faces alone from below (-6.0%, -6.3% at 7.1 and 10.7, -1.0%
  // at 48).
  const NearlyTouching with = nearly_touching_sc("glass", 21.33, true);
  const double reference = with.eighth_cell.k_eff.value;
  EXPECT_NEAR(reference, 0.1671, 0.002);
  for (const auto& level : with.block.levels)
    EXPECT_NEAR(level.k_eff_W_per_mK / reference, 1.0, 0.02) << level.cells_per_diameter;
  EXPECT_NEAR(with.block.levels.back().k_eff_W_per_mK / reference, 1.0, 0.008);
}

}  // namespace
}  // namespace tpdnet::test

namespace tpdnet::test {
namespace {

TEST(FilmCoreLinks, ADemCellsLensFilmsGiveTheSameKeffOnEveryLevel) {
  // A 200-sphere periodic DEM cell of ss304 in air at 1 atm (k_s/k_g 573): its contacts, settled with a softened
  // modulus, overlap beyond their Hertz radius, and the fluid lens between them thins to nothing at the overlap
  // circle, where most of the gas's heat crosses. With each contact's link carrying its neck and the film out to a
  // quarter cell beyond that circle (at most half a cell), the levels agree (measured at 6.3, 9.5, 14.2 cells per
  // diameter: 0.3902, 0.3941, 0.3942 W/(m K); at 21.3 and 32, 0.3928 and 0.3937; an independent grid each), where
  // the faces alone climb from below (0.3576, 0.3723, 0.3841, 0.3904 at 6.3-21.3: -9% at the coarsest level).
  // This checks the grids against each other, not against an exact value; the sc lattices above check the links
  // against the eighth cell.
  const std::string scene =
      "[packing]\nsource = \"dem\"\ngenerator = \"periodic3d\"\nparticles = 200\nradius_m = 1e-3\n"
      "radius_spread = 0.2\nseed = 4\n[solid]\nmaterial = \"ss304\"\n[fluid]\ngas = \"air\"\npressure_Pa = 101325\n"
      "temperature_K = 300\n[boundary]\nkind = \"periodic\"\naxis = \"z\"\n";
  resolve::ResolveOptions o;
  o.cells_per_diameter = 14.22;
  const auto with = resolve::resolve_scene(parse_scene(scene, "cell.toml", "."), MaterialLibrary::builtin(), o);
  ASSERT_EQ(with.levels.size(), 3u);
  const double finest = with.levels.back().k_eff_W_per_mK;
  EXPECT_GT(with.levels.back().linked_necks, 0);
  for (const auto& level : with.levels)
    EXPECT_NEAR(level.k_eff_W_per_mK / finest, 1.0, 0.015) << level.cells_per_diameter;
  o.film_core_links = false;
  o.levels = 1;
  o.cells_per_diameter = with.levels.front().cells_per_diameter;
  const auto without = resolve::resolve_scene(parse_scene(scene, "cell.toml", "."), MaterialLibrary::builtin(), o);
  EXPECT_LT(without.levels.back().k_eff_W_per_mK / finest, 0.95);  // the faces alone: the check can fail
}

}  // namespace
}  // namespace tpdnet::test
