// Boundary sets: the slab layers' rules (plane, surface, automatic) on a rough free surface cut from the
// shipped DEM bed, their coverage and counts, explicit layer thicknesses, and the coaxial sets.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "test_support.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/geometry/boundary.hpp"

namespace tpdnet::test {
namespace {

// The shipped 3-D DEM bed (10 000 steel spheres of r = 3 mm in a cylinder of radius 66 mm, z from 3 to
// 142 mm) with its top cut along z < z0 + A sin(2 pi x / lambda), lambda = 63 mm: a rough surface of
// DEM-packed spheres, two crests across, whose steepest slope 2 pi A / lambda (0.6 at A = 6 mm, 31
// degrees) is that of a poured heap near its angle of repose.
Packing rough_bed(double z0_m, double amplitude_m) {
  std::ifstream in(std::string(TPDNET_SOURCE_DIR) + "/data/packings/coaxial3d_ss304_10kg.csv");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const Packing full = read_packing_csv_text(text, "coaxial3d_ss304_10kg.csv", "ss304");
  Packing cut;
  cut.material_names = full.material_names;
  for (const auto& p : full.particles)
    if (p.position_m[2] < z0_m + amplitude_m * std::sin(2.0 * std::numbers::pi * p.position_m[0] / 0.063))
      cut.particles.push_back(p);
  return cut;
}

BoundarySpec slab_z(LayerRule rule) {
  BoundarySpec s;
  s.kind = BoundaryKind::slab;
  s.axis = 2;
  s.layer_rule = rule;
  return s;
}

TEST(Boundary, SurfaceRuleFollowsARoughFreeSurface) {
  const Packing bed = rough_bed(0.09, 0.006);
  ASSERT_GT(bed.size(), 5000u);
  // The plane of the highest centre touches the crests only: a small patch of the cross-section.
  const BoundaryAssignment plane = assign_boundary(bed, slab_z(LayerRule::plane));
  EXPECT_LT(plane.summary.cold_coverage, 0.3);
  EXPECT_GT(plane.summary.hot_coverage, min_layer_coverage);  // the floor is flat
  // The surface rule takes each column's top: the cold set covers most of the footprint.
  const BoundaryAssignment surface = assign_boundary(bed, slab_z(LayerRule::surface));
  EXPECT_GT(surface.summary.cold_coverage, 0.6);
  EXPECT_GT(surface.summary.cold_count, 3 * plane.summary.cold_count);
  // Automatic: the flat floor keeps the plane, the rough top takes the surface.
  const BoundaryAssignment automatic = assign_boundary(bed, slab_z(LayerRule::automatic));
  EXPECT_EQ(automatic.summary.hot_rule, LayerRule::plane);
  EXPECT_EQ(automatic.summary.cold_rule, LayerRule::surface);
  EXPECT_EQ(automatic.summary.cold_count, surface.summary.cold_count);
  EXPECT_EQ(automatic.summary.hot_count, plane.summary.hot_count);
}

TEST(Boundary, RoughBedKeffAgreesWithAFlatCutOfTheSameBed) {
  // k_eff of the rough bed with the automatic rule against the same DEM bed cut flat at the rough
  // surface's mean height (0.09 m): the same packing, so within the scatter of a bed only ~14 diameters
  // tall (30%; measured 0.344 against 0.337 W/(m K)). The plane rule on the rough bed takes the crests
  // only (21 spheres, 4% of the footprint), leaves the troughs insulated (0.165) and is warned about.
  TempDir dir;
  auto keff = [&](const Packing& p, const std::string& extra, std::vector<std::string>* warnings = nullptr) {
    write_packing_csv(p, dir.path() / "bed.csv");
    const RunResult r = run_text(scene_text("dem_bed_file_uniform_force") + extra, dir.path());
    EXPECT_TRUE(r.ok());
    if (warnings) *warnings = r.warnings;
    return r.keff.k_eff_W_per_mK;
  };
  std::vector<std::string> warned;
  const double flat = keff(rough_bed(0.09, 0.0), "");
  const double rough = keff(rough_bed(0.09, 0.006), "", &warned);
  const double rough_plane = keff(rough_bed(0.09, 0.006), "layer_rule = \"plane\"\n", &warned);
  EXPECT_NEAR(rough / flat, 1.0, 0.3);
  EXPECT_LT(rough_plane, 0.7 * rough);
  bool flagged = false;
  for (const auto& w : warned) flagged = flagged || w.find("the cold set covers") != std::string::npos;
  EXPECT_TRUE(flagged);
}

TEST(Boundary, LayerThicknessesPerSide) {
  const Packing bed = make_lattice(LatticeKind::sc, {4, 4, 8}, 1e-3, "glass");  // layers 2 mm apart
  BoundarySpec s = slab_z(LayerRule::plane);
  s.hot_layer_m = 2.5e-3;   // two layers hot
  s.cold_layer_m = 4.5e-3;  // three layers cold
  const BoundaryAssignment a = assign_boundary(bed, s);
  EXPECT_EQ(a.summary.hot_count, 32u);
  EXPECT_EQ(a.summary.cold_count, 48u);
  EXPECT_NEAR(a.summary.hot_coverage, 1.0, 1e-12);  // a full layer covers the lattice's footprint
  s.cold_layer_m = 12e-3;                           // the layers would meet: the bed is too thin for them
  EXPECT_THROW(assign_boundary(bed, s), Error);
}

}  // namespace
}  // namespace tpdnet::test
