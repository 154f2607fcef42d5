// The faces' kept quadrature (conduction::face_tube_nodes and FaceTubeColumns: what sweeps and the Python
// Model keep of each face between queries) against integrating the face afresh: the same tubes bit for bit at
// every lower end, gas, solid and spot; the kept points and columns are the ones read, the columns remade when
// the solids or the spot change; points made for other spheres are ignored; and a runner that keeps them
// gives the same conductances as a single run, which does not.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "tpdnet/network/conductance.hpp"
#include "tpdnet/network/contacts.hpp"
#include "tpdnet/physics/conduction_formulas.hpp"
#include "tpdnet/physics/face_shape.hpp"
#include "tpdnet/run/run.hpp"
#include "tpdnet/tessellation/face_pairs.hpp"

namespace {

using namespace tpdnet;
using namespace tpdnet::test;

constexpr double spreading = conduction::radical_face_spreading_length_per_radius;

struct Spheres {
  double Ri, Rj, d;
};

void expect_same(const conduction::FaceTubes& a, const conduction::FaceTubes& b, const std::string& where) {
  EXPECT_EQ(a.uniform_W_per_K, b.uniform_W_per_K) << where;
  EXPECT_EQ(a.excess_W_per_K, b.excess_W_per_K) << where;
  EXPECT_EQ(a.spreading_excess_W_per_K, b.spreading_excess_W_per_K) << where;
  EXPECT_EQ(a.outside_shadows_m2, b.outside_shadows_m2) << where;
  EXPECT_EQ(a.spot_shadow_uniform_W_per_K, b.spot_shadow_uniform_W_per_K) << where;
  EXPECT_EQ(a.spot_shadow_excess_W_per_K, b.spot_shadow_excess_W_per_K) << where;
}

// Faces of several shapes (foot inside, off centre, outside the polygon) and pairs apart, touching and
// unequal; lower ends from none to beyond the face's nearest edge and the spheres' rims.
TEST(FaceQuadrature, KeptPointsGiveTheSameTubesBitForBit) {
  const std::vector<FaceShape> faces{
      face_shape({{-0.9, -0.9}, {0.9, -0.9}, {0.9, 0.9}, {-0.9, 0.9}}),
      face_shape({{-0.5, -0.7}, {1.1, -0.6}, {1.3, 0.4}, {0.2, 1.0}, {-0.8, 0.5}}),
      face_shape({{0.2, -0.4}, {1.4, -0.3}, {1.2, 0.9}, {0.3, 0.6}}),  // foot outside
  };
  const std::vector<Spheres> pairs{{1.0, 1.0, 2.02}, {1.0, 1.0, 1.999}, {1.0, 0.6, 1.62}, {0.7, 1.0, 1.75}};
  int cases = 0;
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (const Spheres& s : pairs) {
      const conduction::FaceTubeNodes nodes = conduction::face_tube_nodes(faces[f], s.Ri, s.Rj, s.d, spreading);
      ASSERT_FALSE(nodes.empty());
      conduction::FaceTubeColumns columns;  // carried from case to case: re-used, or remade when they change
      for (double r_lo : {0.0, 1e-4, 0.03, 0.45, 0.75, 1.05})
        for (double M : {0.0, 1e-3, 0.3})
          for (double ki : {1.0, 40.0, 1e4})
            for (bool spot : {false, true}) {
              const std::string where = "face " + std::to_string(f) + " d " + num(s.d) + " r_lo " + num(r_lo) + " M " +
                                        num(M) + " k_i " + num(ki) + (spot ? " spot" : "");
              const double spot_m = spot ? r_lo : 0.0;
              const auto fresh = conduction::face_tubes_W_per_K(faces[f], s.Ri, s.Rj, s.d, r_lo, ki, 0.5 * ki, 1.0, M,
                                                                spreading, spot_m);
              const auto kept = conduction::face_tubes_W_per_K(faces[f], s.Ri, s.Rj, s.d, r_lo, ki, 0.5 * ki, 1.0, M,
                                                               spreading, spot_m, &nodes);
              expect_same(fresh, kept, where);
              const auto with_columns = conduction::face_tubes_W_per_K(faces[f], s.Ri, s.Rj, s.d, r_lo, ki, 0.5 * ki,
                                                                       1.0, M, spreading, spot_m, &nodes, &columns);
              expect_same(fresh, with_columns, where + " with columns");
              ++cases;
            }
    }
  EXPECT_EQ(cases, 3 * 4 * 6 * 3 * 3 * 2);
}

// The kept points are what a query reads. A pair apart reads them all: with their weights doubled its excess
// doubles exactly. A contact's spot starts its tubes at the spot, whose piece up to the first kink is
// integrated afresh: its excess grows, by less than double.
TEST(FaceQuadrature, KeptPointsAreTheOnesRead) {
  const FaceShape face = face_shape({{-0.9, -0.9}, {0.9, -0.9}, {0.9, 0.9}, {-0.9, 0.9}});
  conduction::FaceTubeNodes nodes = conduction::face_tube_nodes(face, 1.0, 1.0, 2.02, spreading);
  auto excess = [&](double spot_m) {
    return conduction::face_tubes_W_per_K(face, 1.0, 1.0, 2.02, spot_m, 100.0, 100.0, 1.0, 1e-3, spreading, spot_m,
                                          &nodes)
        .excess_W_per_K;
  };
  const double apart = excess(0.0), spot = excess(0.03);
  for (double& w : nodes.weight_m2) w *= 2.0;
  EXPECT_EQ(excess(0.0), 2.0 * apart);
  EXPECT_GT(excess(0.03), 1.1 * spot);
  EXPECT_LT(excess(0.03), 1.99 * spot);
}

// A query at the solids and spot of the last re-uses its columns (with their resistances doubled, a new gas
// pressure sees them), one at other solids or another spot remakes them (the fresh integral again).
TEST(FaceQuadrature, ColumnsAreReusedForTheSameSolidsAndRemadeForOthers) {
  const FaceShape face = face_shape({{-0.5, -0.7}, {1.1, -0.6}, {1.3, 0.4}, {0.2, 1.0}, {-0.8, 0.5}});
  const conduction::FaceTubeNodes nodes = conduction::face_tube_nodes(face, 1.0, 1.0, 1.999, spreading);
  conduction::FaceTubeColumns columns;
  auto tubes = [&](double ki, double M, double spot_m, conduction::FaceTubeColumns* c) {
    return conduction::face_tubes_W_per_K(face, 1.0, 1.0, 1.999, spot_m, ki, ki, 1.0, M, spreading, spot_m, &nodes, c);
  };
  tubes(100.0, 1e-3, 0.03, &columns);
  ASSERT_EQ(columns.points.size(), nodes.rho_m.size());
  ASSERT_EQ(columns.spot_share.size(), nodes.rho_m.size());
  for (auto& point : columns.points) point.resistance_m2K_per_W *= 2.0;
  for (double& f : columns.spot_share) f = 0.0;
  const auto reused = tubes(100.0, 0.3, 0.03, &columns), fresh = tubes(100.0, 0.3, 0.03, nullptr);
  EXPECT_NE(reused.excess_W_per_K, fresh.excess_W_per_K);
  EXPECT_NE(reused.spot_shadow_excess_W_per_K, fresh.spot_shadow_excess_W_per_K);
  expect_same(tubes(30.0, 0.3, 0.02, nullptr), tubes(30.0, 0.3, 0.02, &columns), "other solids and spot");
  expect_same(tubes(30.0, 0.3, 0.02, nullptr), tubes(30.0, 0.3, 0.02, &columns), "the same again");
  // New solids first seen by a query without the spot (all points kept, no first piece of its own): the spot's
  // kept first piece, the same ends as before, gets the new solids' columns too.
  tubes(50.0, 0.3, 0.0, &columns);
  expect_same(tubes(50.0, 0.3, 0.02, nullptr), tubes(50.0, 0.3, 0.02, &columns), "new solids seen without the spot");
  expect_same(tubes(70.0, 0.3, 0.02, nullptr), tubes(70.0, 0.3, 0.02, &columns), "new solids, the same first piece");
}

// Points made for other spheres or another spreading length are not used: the fresh integral, unchanged.
TEST(FaceQuadrature, PointsOfAnotherPairAreIgnored) {
  const FaceShape face = face_shape({{-0.5, -0.7}, {1.1, -0.6}, {1.3, 0.4}, {0.2, 1.0}, {-0.8, 0.5}});
  const auto fresh = conduction::face_tubes_W_per_K(face, 1.0, 1.0, 2.02, 0.0, 100.0, 100.0, 1.0, 1e-3, spreading);
  for (const conduction::FaceTubeNodes& other : {conduction::face_tube_nodes(face, 1.0, 1.0, 2.2, spreading),
                                                 conduction::face_tube_nodes(face, 1.0, 0.9, 2.02, spreading),
                                                 conduction::face_tube_nodes(face, 1.0, 1.0, 2.02, 0.0)})
    expect_same(
        fresh,
        conduction::face_tubes_W_per_K(face, 1.0, 1.0, 2.02, 0.0, 100.0, 100.0, 1.0, 1e-3, spreading, 0.0, &other),
        "points of another pair");
}

// A runner that expects several solves keeps the points; its conductances equal a single run's, which
// integrates every face afresh, pair by pair and bit for bit: the shipped DEM bed (contacts with their
// spots, near pairs apart) with radical_face at three pressures and another temperature, and a wet sc
// lattice in air, whose bridges' caps start the tubes beyond the face's nearest edges.
void expect_kept_equals_fresh(const Scene& base, const std::string& key, const std::vector<double>& values) {
  const MaterialLibrary lib = MaterialLibrary::builtin();
  SceneRunner keeping(base, lib, {}, values.size());
  for (double v : values) {
    Scene s = base;
    set_scene_number(s, key, v);
    SceneRunner single(s, lib);
    const RunResult a = keeping.run(s), b = single.run(s);
    ASSERT_TRUE(a.ok() && b.ok()) << key << " = " << v;
    ASSERT_EQ(a.conductances.per_contact.size(), b.conductances.per_contact.size());
    std::size_t differ = 0, with_gas = 0;
    for (std::size_t k = 0; k < a.conductances.per_contact.size(); ++k) {
      differ += a.conductances.per_contact[k].gas_W_per_K != b.conductances.per_contact[k].gas_W_per_K ||
                a.conductances.per_contact[k].liquid_W_per_K != b.conductances.per_contact[k].liquid_W_per_K;
      with_gas += a.conductances.per_contact[k].gas_W_per_K > 0.0;
    }
    EXPECT_EQ(differ, 0u) << key << " = " << v;
    EXPECT_GT(with_gas, a.conductances.per_contact.size() / 2) << key << " = " << v;
  }
}

TEST(FaceQuadrature, KeepingRunnerGivesASingleRunsConductances) {
  Scene bed = load_scene(std::filesystem::path(TPDNET_SOURCE_DIR) / "data/scenes/coaxial3d_ss304_10kg_air.toml");
  bed.models.conduction = "radical_face";
  expect_kept_equals_fresh(bed, "fluid.pressure_Pa", {10.0, 1e4, 1e7});
  expect_kept_equals_fresh(bed, "fluid.temperature_K", {450.0});
  const Scene wet =
      parse_scene(lattice_scene("sc", "[5, 5, 5]", 1e-3, 3.0, "z", "glass", "radical_face") +
                      "[fluid]\ngas = \"air\"\npressure_Pa = 1000\nliquid = \"water\"\nsaturation = 0.01\n",
                  "t.toml", ".");
  expect_kept_equals_fresh(wet, "fluid.saturation", {0.002, 0.05});
}

// Over their memory budget none are kept (each query then integrates its faces, as a single run does).
TEST(FaceQuadrature, OverTheBudgetNoneAreKept) {
  const Scene scene = parse_scene(lattice_scene("fcc", "[3, 3, 3]", 1e-3, 1.0, "z", "glass", "radical_face") +
                                      "[fluid]\ngas = \"air\"\npressure_Pa = 101325\n",
                                  "t.toml", ".");
  const Packing packing = make_scene_packing(scene, MaterialLibrary::builtin());
  const std::vector<Contact> contacts = find_touching_pairs(packing, 1e-6);
  const tessellation::FacePairs fp = tessellation::face_pairs(packing, contacts, tessellation::bed_region(packing));
  const std::unique_ptr<const ConductionModel> model = make_conduction_model("radical_face");
  const auto kept = face_quadrature(*model, packing, contacts, fp.apart, fp.faces);
  ASSERT_TRUE(kept);
  std::size_t bytes = 0;
  for (const conduction::FaceTubeNodes& n : *kept) bytes += n.bytes();
  EXPECT_EQ(kept->size(), contacts.size() + fp.apart.size());
  EXPECT_FALSE(face_quadrature(*model, packing, contacts, fp.apart, fp.faces, bytes / 2));
  EXPECT_FALSE(face_quadrature(*make_conduction_model("vargas2002"), packing, contacts, fp.apart, fp.faces))
      << "a model without faces keeps nothing";
}

}  // namespace
