// The conduction models: registry, check values of MODELS.md, limits (finite as k_s/k_f -> 1, monotone
// in gap and load), the peers' contact laws, and the scene keys that choose them.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "test_support.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/physics/conduction_formulas.hpp"
#include "tpdnet/physics/conduction_model.hpp"

namespace {

using namespace tpdnet;
using namespace tpdnet::test;
constexpr double pi = std::numbers::pi;

TEST(ConductionRegistry, ListsEveryModelAndRefusesUnknownNames) {
  const std::vector<std::string> expected{"vargas2002", "voronoi_core",  "gap_integral", "batchelor_obrien",
                                          "liggghts",   "lammps_radius", "radical_face", "face_tubes"};
  EXPECT_EQ(conduction_model_names(), expected);
  for (const auto& name : expected) {
    const auto m = make_conduction_model(name);
    EXPECT_EQ(m->info().name, name);
    EXPECT_FALSE(m->info().source.empty()) << name;
    EXPECT_FALSE(m->info().validity.empty()) << name;
    EXPECT_EQ(m->info().has_near_pairs, m->info().uses_faces || m->near_cutoff_gap_m(1e-3, 1e-3) > 0.0) << name;
  }
  try {
    make_conduction_model("kratos");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("known: auto, vargas2002, voronoi_core"), std::string::npos) << e.what();
  }
}

// MODELS.md section 2, "worked here": R = 1 mm, a = 0.01 R, touching, k_s = 1.06, k_f = 0.15, e = 0.4.
TEST(VoronoiCore, MatchesTheCheckValue) {
  const double R = 1e-3, k_f = 0.15;
  const double r_f = conduction::voronoi_face_radius_m(R, 0.4);
  EXPECT_NEAR(r_f, 0.56 * R / std::cbrt(0.6), 1e-15);
  const double H = conduction::voronoi_core_W_per_K(R, R, 0.01 * R, r_f, 0.5 * R, 1.06, k_f);
  EXPECT_NEAR(H, 3.67e-4, 0.005e-4);
  EXPECT_NEAR(H / (k_f * R), 2.45, 0.005);
  // The temperature jump only adds resistance.
  EXPECT_LT(conduction::voronoi_core_W_per_K(R, R, 0.01 * R, r_f, 0.5 * R, 1.06, k_f, 1e-6), H);
}

TEST(GapIntegral, ClosedFormAgreesWithAdaptiveQuadrature) {
  const double R = 1.5e-3, k_f = 0.026;
  for (double a_ratio : {0.0, 1e-3, 0.02})
    for (double M : {1e-9, 2.5e-7, 4e-6})
      for (double gap_ratio : {0.0, 1e-4, 0.1}) {
        const double d = 2.0 * R * (1.0 + gap_ratio);
        const double r_up = conduction::fluid_layer_radius_m(R, R, d, 0.4);
        const double closed = conduction::gas_gap_W_per_K(R, R, d, a_ratio * R, r_up, k_f, M);
        const double quad = conduction::gas_gap_quadrature_W_per_K(R, R, d, a_ratio * R, r_up, k_f, M, 1e-11);
        EXPECT_GT(closed, 0.0);
        EXPECT_NEAR(quad / closed, 1.0, 1e-8) << a_ratio << " " << M << " " << gap_ratio;
      }
}

TEST(GapIntegral, QuadratureConvergesForUnequalSpheres) {
  // Unequal radii have no closed form: the quadrature at its default tolerance against a much tighter
  // one, and continuity with the equal-sphere closed form as the radii meet.
  const double Ri = 1e-3, Rj = 3e-3, d = Ri + Rj, k_f = 0.15, M = 1e-7;
  const double r_up = conduction::fluid_layer_radius_m(Ri, Rj, d, 0.4);
  // The small sphere's equator lies inside the larger one's fluid layer: d^2 = 16 <= (4.2^2 - 1) mm^2.
  EXPECT_EQ(r_up, Ri);
  const double loose = conduction::gas_gap_quadrature_W_per_K(Ri, Rj, d, 0.0, r_up, k_f, M);
  const double tight = conduction::gas_gap_quadrature_W_per_K(Ri, Rj, d, 0.0, r_up, k_f, M, 1e-13);
  EXPECT_NEAR(loose / tight, 1.0, 1e-9);
  const double near_equal = conduction::gas_gap_W_per_K(Ri, Ri * (1.0 + 1e-9), 2.0 * Ri, 0.0, 0.6e-3, k_f, M);
  const double equal = conduction::gas_gap_W_per_K(Ri, Ri, 2.0 * Ri, 0.0, 0.6e-3, k_f, M);
  EXPECT_NEAR(near_equal / equal, 1.0, 1e-7);
}

TEST(GapIntegral, FluidLayerRadiusIsWhereTheLayerMeetsTheSphere) {
  // Equal spheres of radius R touching, layer 0.4 R: the layer sphere (radius 1.4 R about centre i) meets
  // sphere j at x = (P - R^2 + d^2)/(2 d) from centre i; the radius there is sqrt(P - x^2).
  const double R = 1.0, P = 1.96, x = (P - 1.0 + 4.0) / 4.0;
  EXPECT_NEAR(conduction::fluid_layer_radius_m(R, R, 2.0, 0.4), std::sqrt(P - x * x), 1e-15);
  // A point on that circle lies on both spheres' surfaces (layer and particle).
  const double r = std::sqrt(P - x * x);
  EXPECT_NEAR((2.0 - x) * (2.0 - x) + r * r, R * R, 1e-12);
}

// MODELS.md section 4: the large-beta branch equals 2 k_s a + 2 pi k_f r ln(r/a); the branches join.
TEST(BatchelorObrien, BranchesAndTheirIdentity) {
  const double r = 1e-3, k_f = 0.026, k_s = 100.0 * k_f, alpha = 100.0;
  const double a_large = 2.0 * r;  // beta = 200 (only the formula is exercised here)
  EXPECT_NEAR(conduction::batchelor_obrien_W_per_K(r, -1e-6, a_large, k_s, k_f),
              2.0 * k_s * a_large + 2.0 * pi * k_f * r * std::log(r / a_large), 1e-15);
  auto at_beta = [&](double beta) {
    return conduction::batchelor_obrien_W_per_K(r, -1e-9, beta * r / alpha, k_s, k_f);
  };
  EXPECT_NEAR(at_beta(1.0), pi * k_f * r * (0.17 + std::log(alpha * alpha)), 1e-15);
  EXPECT_NEAR(at_beta(1.0 + 1e-9), at_beta(1.0), 1e-12);
  EXPECT_NEAR(at_beta(100.0 - 1e-9), at_beta(100.0), 1e-12);
  auto at_lambda = [&](double lambda) {
    return conduction::batchelor_obrien_W_per_K(r, lambda * r / (alpha * alpha), 0.0, k_s, k_f);
  };
  EXPECT_NEAR(at_lambda(0.01), pi * k_f * r * std::log(alpha * alpha), 1e-15);
  EXPECT_NEAR(at_lambda(100.0), pi * k_f * r * std::log(1.0 + 0.71 * 0.71 * alpha * alpha / 100.0), 1e-15);
  EXPECT_NEAR(at_lambda(0.01 * (1.0 + 1e-9)), at_lambda(0.01), 1e-12);
  EXPECT_NEAR(at_lambda(100.0 * (1.0 - 1e-9)), at_lambda(100.0), 1e-12);
}

TEST(PeerLaws, LiggghtsAndLammpsRadiusFromTheOverlap) {
  const double R = 2e-3, delta = 4e-6, k = 15.0;
  const PairGeometry p{R, R, 2.0 * R - delta, 1e-5};  // the Hertz radius from the force is not used
  const PairSolids s{k, k};
  const double a_geo = std::sqrt(R * R - std::pow(R - delta / 2.0, 2));
  EXPECT_NEAR(make_conduction_model("liggghts")->solid_W_per_K(p, s), 2.0 * std::sqrt(pi) * k * a_geo, 1e-15);
  EXPECT_NEAR(make_conduction_model("lammps_radius")->solid_W_per_K(p, s), 2.0 * k * std::sqrt(R / 2.0 * delta), 1e-15);
  // Unlike solids: 4 k_i k_j/(k_i + k_j) sqrt(A) (LIGGGHTS).
  const PairSolids unlike{15.0, 1.0};
  EXPECT_NEAR(make_conduction_model("liggghts")->solid_W_per_K(p, unlike),
              4.0 * 15.0 / 16.0 * std::sqrt(pi * a_geo * a_geo), 1e-15);
  // Apart: nothing.
  const PairGeometry apart{R, R, 2.0 * R + 1e-6, 0.0};
  EXPECT_EQ(make_conduction_model("liggghts")->solid_W_per_K(apart, s), 0.0);
  EXPECT_EQ(make_conduction_model("lammps_radius")->solid_W_per_K(apart, s), 0.0);
}

TEST(InteriorCylinder, PeeketiFormAndSeries) {
  const double k = 2.0, R = 1e-3;
  EXPECT_NEAR(interior_cylinder_W_per_K(k, R, R), pi * k * 0.71 * 0.71 * R, 1e-15);
  EXPECT_NEAR(interior_cylinder_W_per_K(k, R, 3.0 * R), pi * k * std::pow(0.71 * 1.5 * R, 2) / R, 1e-15);
  EXPECT_NEAR(in_series_W_per_K(1.0, 2.0, 2.0), 0.5, 1e-15);
  EXPECT_EQ(in_series_W_per_K(0.0, 2.0, 2.0), 0.0);
}

// Every model with a gas path: H finite and positive as k_s/k_f -> 1; decreasing with the gap of a pair
// apart; increasing with the contact radius (the load) of a touching pair.
TEST(ConductionModels, LimitsAndMonotonicity) {
  const double R = 1.5e-3, k_f = 0.0262;
  const GasPath gas{k_f, 2.5e-7};
  const BedContext bed{0.4};
  for (const auto& name : conduction_model_names()) {
    const auto m = make_conduction_model(name);
    auto total = [&](const PairGeometry& p, double k_s) {
      const PairSolids s{k_s, k_s};
      double H = m->solid_W_per_K(p, s);
      if (m->info().has_gas_path) H += m->fluid_W_per_K(p, s, &gas, nullptr, bed).gas_W_per_K;
      return H;
    };
    // A touching pair whose overlap and contact radius agree as Hertz's do: a^2 = R* delta, R* = R/2. The
    // models on faces get a square face of half-side 1.1 R about the centre line (the others ignore it).
    const double s = 1.1 * R;
    const FaceShape face = face_shape({{-s, -s}, {s, -s}, {s, s}, {-s, s}});
    auto touching = [&](double a) { return PairGeometry{R, R, 2.0 * R - 2.0 * a * a / R, a, &face}; };
    for (double alpha : {1.0 + 1e-9, 1.5, 10.0, 1e4}) {
      const double H = total(touching(1e-3 * R), alpha * k_f);
      EXPECT_TRUE(std::isfinite(H) && H > 0.0) << name << " alpha " << alpha << ": " << H;
    }
    double previous = INFINITY;
    for (double a_ratio : {0.2, 0.1, 0.03, 0.01, 1e-3}) {  // falling load
      const double H = total(touching(a_ratio * R), 100.0 * k_f);
      EXPECT_LT(H, previous) << name << " a/R " << a_ratio;
      previous = H;
    }
    if (!m->info().has_near_pairs) continue;
    previous = INFINITY;
    // (The models on faces take every face's pair: their gaps are tried up to R.)
    const double cutoff = m->info().uses_faces ? R : m->near_cutoff_gap_m(R, R);
    for (double h_ratio : {1e-6, 1e-4, 1e-2, 0.1, 0.3, 0.5, 0.9}) {
      const double h = h_ratio * cutoff;
      const double H = total(PairGeometry{R, R, 2.0 * R + h, 0.0, &face}, 100.0 * k_f);
      EXPECT_GT(H, 0.0) << name << " h " << h;
      EXPECT_LT(H, previous) << name << " h " << h;
      previous = H;
    }
  }
}

TEST(ConductionScene, OldModelKeysPointToConduction) {
  for (const char* old : {"[solid]\nmodel = \"vargas2002\"\n", "[fluid]\ngas_model = \"vargas2002\"\n",
                          "[fluid]\nliquid_model = \"vargas2002\"\n"}) {
    const std::string text =
        "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [2, 2, 2]\nradius_m = 1e-3\n"
        "contact_force_N = 1.0\n" +
        std::string(old) + "[boundary]\nkind = \"slab\"\n";
    try {
      parse_scene(text, "old.toml", ".");
      FAIL() << old;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("[conduction] model"), std::string::npos) << e.what();
    }
  }
}

std::string sc_scene(const std::string& extra) {
  return "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [4, 4, 4]\nradius_m = 1e-3\n"
         "contact_force_N = 1.0\n" +
         extra + "[boundary]\nkind = \"slab\"\naxis = \"z\"\n";
}

TEST(ConductionScene, PeerLawsRefuseAGasAndUnknownModelsAreNamed) {
  for (const char* peer : {"liggghts", "lammps_radius"}) {
    try {
      parse_scene(
          sc_scene("[fluid]\ngas = \"air\"\npressure_Pa = 1e5\n[conduction]\nmodel = \"" + std::string(peer) + "\"\n"),
          "peer.toml", ".");
      FAIL() << peer;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("has no gas path"), std::string::npos) << e.what();
    }
  }
  try {
    parse_scene(sc_scene("[conduction]\nmodel = \"zbs\"\n"), "bad.toml", ".");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bad.toml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("known: auto, vargas2002"), std::string::npos) << e.what();
  }
  const Scene s = parse_scene(sc_scene("[conduction]\nmodel = \"gap_integral\"\n"), "gi.toml", ".");
  EXPECT_EQ(s.models.conduction, "gap_integral");
  EXPECT_EQ(s.models.interior, InteriorModel::cylinder);  // the model's default
  const Scene t =
      parse_scene(sc_scene("[conduction]\nmodel = \"gap_integral\"\ninterior = \"none\"\n"), "gi.toml", ".");
  EXPECT_EQ(t.models.interior, InteriorModel::none);
  EXPECT_EQ(parse_scene(sc_scene(""), "v.toml", ".").models.conduction, "auto");
  // auto: radical_face where the bed has a 3-D tessellation, the seed's model on a bed one particle deep.
  EXPECT_EQ(conduction_model_for("auto", 3), "radical_face");
  EXPECT_EQ(conduction_model_for("auto", 2), "vargas2002");
  EXPECT_EQ(conduction_model_for("gap_integral", 2), "gap_integral");
  EXPECT_EQ(run_text(sc_scene("")).conduction_model, "radical_face");
  try {  // the face model's factors need the face model named
    parse_scene(sc_scene("[conduction]\nface_factor_base = 1.0\nface_factor_outside = 0.8\n"), "f.toml", ".");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("model = \"radical_face\""), std::string::npos) << e.what();
  }
}

// Vacuum: every model but the peers' reduces to the contact spot 2 k_s a, so the sc lattice gives
// exactly H/(2r) with H = 2 k a from Hertz (computed here without the library).
TEST(ConductionScene, EveryModelInVacuumOnAScLattice) {
  const double H = equal_sphere_contact_conductance(ss304_k, ss304_E, ss304_nu, 1e-3, 1.0);
  for (const char* model : {"vargas2002", "voronoi_core", "gap_integral", "batchelor_obrien"}) {
    const RunResult r = run_text(sc_scene("[conduction]\nmodel = \"" + std::string(model) + "\"\n"));
    ASSERT_TRUE(r.ok()) << model;
    EXPECT_NEAR(r.keff.k_eff_W_per_mK, H / 2e-3, 1e-9 * H / 2e-3) << model;
    EXPECT_EQ(r.conduction_model, model);
    EXPECT_EQ(r.near_pairs->size(), 0u) << model;  // no gas: no near pairs
  }
}

}  // namespace
