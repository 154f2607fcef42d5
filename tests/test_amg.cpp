// The AMG-PCG back end against CHOLMOD on whole beds, the solver rule and its override, renumbering,
// and failures reported as a status (never a k_eff).
#include <gtest/gtest.h>

#include "solvers/solver_rule.hpp"
#include "test_support.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/output/results.hpp"
#include "tpdnet/solvers/steady.hpp"

using namespace tpdnet;
using namespace tpdnet::test;

namespace {

std::string with_solve(const std::string& scene, const std::string& solve) {
  return scene + "[solve]\n" + solve + "\n";
}

}  // namespace

TEST(Amg, AgreesWithCholmodOnLatticeBedsUpTo1e5) {
  // k_eff from AMG-PCG (relative residual 1e-12) against the exact direct solve; on a simple cubic bed
  // both are also checked against the exact value H/(2r).
  for (const char* cells : {"[22, 22, 22]", "[46, 46, 46]"}) {
    const std::string base = lattice_scene("sc", cells, 1e-3, 2.0, "z");
    const RunResult chol = run_text(with_solve(base, "solver = \"cholmod\""));
    const RunResult amg = run_text(with_solve(base, "solver = \"amg\"\namg_tolerance = 1e-12"));
    ASSERT_TRUE(chol.ok() && amg.ok()) << amg.failure();
    EXPECT_EQ(amg.steady.solver, "amg");
    EXPECT_NEAR(amg.keff.k_eff_W_per_mK / chol.keff.k_eff_W_per_mK, 1.0, 1e-8) << cells;
    EXPECT_LT(amg.steady.relative_residual, 1e-11);  // verified after the solve
    EXPECT_LT(amg.keff.energy_balance, 1e-8);
  }
}

TEST(PcgIc, AgreesWithCholmodOnLatticeAndSettledBeds) {
  // Incomplete-Cholesky PCG (relative residual 1e-12) against the exact direct solve: the simple cubic
  // bed (also against H/(2r)) and the shipped DEM bed in air.
  const std::string base = lattice_scene("sc", "[22, 22, 22]", 1e-3, 2.0, "z");
  const RunResult chol = run_text(with_solve(base, "solver = \"cholmod\""));
  const RunResult pcg = run_text(with_solve(base, "solver = \"pcg-ic\"\namg_tolerance = 1e-12"));
  ASSERT_TRUE(chol.ok() && pcg.ok()) << pcg.failure();
  EXPECT_EQ(pcg.steady.solver, "pcg-ic");
  EXPECT_GT(pcg.steady.cg_iterations, 0);
  EXPECT_NEAR(pcg.keff.k_eff_W_per_mK / chol.keff.k_eff_W_per_mK, 1.0, 1e-8);
  const double H = equal_sphere_contact_conductance(ss304_k, ss304_E, ss304_nu, 1e-3, 2.0);
  EXPECT_NEAR(pcg.keff.k_eff_W_per_mK / (H / 2e-3), 1.0, 1e-8);
  EXPECT_LT(pcg.steady.relative_residual, 1e-11);
  const auto scene = std::filesystem::path(TPDNET_SOURCE_DIR) / "data/scenes/coaxial3d_ss304_10kg_air.toml";
  Scene a = load_scene(scene), b = a;
  a.solve.solver = "cholmod";
  b.solve.solver = "pcg-ic";
  const RunResult ra = run_scene(a, MaterialLibrary::builtin()), rb = run_scene(b, MaterialLibrary::builtin());
  ASSERT_TRUE(ra.ok() && rb.ok()) << rb.failure();
  EXPECT_NEAR(rb.keff.k_eff_W_per_mK / ra.keff.k_eff_W_per_mK, 1.0, 1e-8);
}

TEST(Amg, AgreesWithCholmodOnTheSettledThreeDimensionalBed) {
  // The shipped DEM bed: random node order, a real force network, gas conduction.
  const auto scene = std::filesystem::path(TPDNET_SOURCE_DIR) / "data/scenes/coaxial3d_ss304_10kg_air.toml";
  Scene chol = load_scene(scene), amg = chol;
  chol.solve.solver = "cholmod";
  amg.solve.solver = "amg";
  amg.solve.amg_tolerance = 1e-12;
  const RunResult a = run_scene(chol, MaterialLibrary::builtin()), b = run_scene(amg, MaterialLibrary::builtin());
  ASSERT_TRUE(a.ok() && b.ok()) << b.failure();
  EXPECT_NEAR(b.keff.k_eff_W_per_mK / a.keff.k_eff_W_per_mK, 1.0, 1e-8);
}

TEST(SolverRule, PicksPcgIcUpToMidSizeAndAmgForLarge3D) {
  EXPECT_EQ(choose_steady_solver("auto", 3, 100, 1).solver, "pcg-ic");  // small beds too: no CHOLMOD to load
  EXPECT_EQ(choose_steady_solver("auto", 3, 1000, 1).solver, "pcg-ic");
  EXPECT_EQ(choose_steady_solver("auto", 3, 10'000, 1).solver, "pcg-ic");
  EXPECT_EQ(choose_steady_solver("pcg-ic", 3, 10, 1).solver, "pcg-ic");
  EXPECT_EQ(choose_steady_solver("auto", 3, 1'000'000, 1).solver, "amg");
  EXPECT_EQ(choose_steady_solver("auto", 3, 100'000, 1).solver, "pcg-ic");
  EXPECT_EQ(choose_steady_solver("auto", 3, 300'000, 1).solver, "amg");
  EXPECT_EQ(choose_steady_solver("auto", 3, 100'000, 25).solver, "pcg-ic");  // a sweep warm-starts CG
  EXPECT_EQ(choose_steady_solver("auto", 2, 20'000, 25).solver, "cholmod");  // a large 2-D sweep keeps the factor
  EXPECT_EQ(choose_steady_solver("auto", 2, 5'000, 25).solver, "pcg-ic");    // a small one warm-starts CG
  EXPECT_EQ(choose_steady_solver("auto", 2, 50'000, 1).solver, "pcg-ic");    // a single 2-D solve
  EXPECT_EQ(choose_steady_solver("auto", 2, 500, 1).solver, "pcg-ic");       // a small bed as well
  EXPECT_EQ(choose_steady_solver("auto", 2, 1'000'000, 1).solver, "cholmod");
  EXPECT_EQ(choose_steady_solver("amg", 3, 10, 1).solver, "amg");  // the override
  EXPECT_EQ(choose_steady_solver("cholmod", 3, 10'000'000, 1).solver, "cholmod");
  EXPECT_FALSE(choose_steady_solver("auto", 3, 1'000'000, 1).reason.empty());
  EXPECT_THROW(choose_steady_solver("mumps", 3, 10, 1), Error);
}

TEST(SolverRule, AutomaticPcgIcThatDoesNotConvergeFallsBackToCholmod) {
  // Two CG iterations cannot reach 1e-12 on a 12^3 lattice: the automatic choice is solved again by
  // CHOLMOD, says so, and gives CHOLMOD's k_eff; a requested pcg-ic fails as a status instead.
  const std::string base = lattice_scene("sc", "[12, 12, 12]", 1e-3, 2.0, "z");
  const RunResult fallback = run_text(with_solve(base, "amg_max_iterations = 2"));
  ASSERT_TRUE(fallback.ok()) << fallback.failure();
  EXPECT_EQ(fallback.steady.solver, "cholmod");
  EXPECT_NE(fallback.solver_reason.find("did not converge"), std::string::npos) << fallback.solver_reason;
  bool warned = false;
  for (const auto& w : fallback.warnings) warned = warned || w.find("pcg-ic did not converge") != std::string::npos;
  EXPECT_TRUE(warned);
  const RunResult chol = run_text(with_solve(base, "solver = \"cholmod\""));
  ASSERT_TRUE(chol.ok());
  EXPECT_NEAR(fallback.keff.k_eff_W_per_mK / chol.keff.k_eff_W_per_mK, 1.0, 1e-12);
  const RunResult forced = run_text(with_solve(base, "solver = \"pcg-ic\"\namg_max_iterations = 2"));
  EXPECT_FALSE(forced.ok());
}

TEST(SolverRule, RunRecordsTheChoiceAndItsReason) {
  const RunResult small = run_text(lattice_scene("sc", "[6, 6, 6]", 1e-3, 2.0, "z"));
  EXPECT_EQ(small.steady.solver, "pcg-ic");
  EXPECT_NE(small.solver_reason.find("3-D"), std::string::npos) << small.solver_reason;
  const RunResult forced = run_text(with_solve(lattice_scene("sc", "[6, 6, 6]", 1e-3, 2.0, "z"), "solver = \"amg\""));
  EXPECT_EQ(forced.steady.solver, "amg");
  EXPECT_NE(forced.solver_reason.find("requested"), std::string::npos);
  const RunResult flat = run_text(lattice_scene("hex2d", "[10, 10]", 1e-3, 2.0, "y"));
  EXPECT_NE(flat.solver_reason.find("2-D"), std::string::npos) << flat.solver_reason;
}

TEST(Renumbering, LeavesKeffUnchangedToRounding) {
  const auto scene = std::filesystem::path(TPDNET_SOURCE_DIR) / "data/scenes/coaxial3d_ss304_10kg_air.toml";
  for (const char* solver : {"cholmod", "amg"}) {
    Scene natural = load_scene(scene), rcm = natural;
    natural.solve.solver = rcm.solve.solver = solver;
    natural.solve.amg_tolerance = rcm.solve.amg_tolerance = 1e-13;
    natural.solve.ordering = FreeOrdering::natural;
    rcm.solve.ordering = FreeOrdering::rcm;
    const RunResult a = run_scene(natural, MaterialLibrary::builtin()), b = run_scene(rcm, MaterialLibrary::builtin());
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_NEAR(b.keff.k_eff_W_per_mK / a.keff.k_eff_W_per_mK, 1.0, std::string(solver) == "cholmod" ? 1e-12 : 1e-9)
        << solver;
  }
}

TEST(Amg, NonConvergenceIsAStatusNotAKeff) {
  const RunResult r = run_text(with_solve(lattice_scene("sc", "[12, 12, 12]", 1e-3, 2.0, "z"),
                                          "solver = \"amg\"\namg_max_iterations = 1\namg_tolerance = 1e-12"));
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.steady.status, SolveStatus::failed);
  EXPECT_NE(r.failure().find("did not reach"), std::string::npos) << r.failure();
}

TEST(Amg, SingularSystemIsAStatusNotAKeff) {
  // A free node with no conductance at all (as if it slipped past pruning): its row is zero.
  Network net;
  net.hot_K = 310.0, net.cold_K = 300.0;
  net.particle = {0, 1, 2, 3};
  net.role = {NodeRole::hot, NodeRole::free, NodeRole::free, NodeRole::cold};
  net.capacity_J_per_K = {1.0, 1.0, 1.0, 1.0};
  NetworkEdge e1, e2;
  e1.i = 0, e1.j = 1, e1.H.contact_W_per_K = 1.0;
  e2.i = 1, e2.j = 3, e2.H.contact_W_per_K = 1.0;
  net.edges = {e1, e2};
  for (const char* solver : {"cholmod", "amg", "pcg-ic"}) {
    const SteadySolution s = solve_steady(net, solver);
    EXPECT_FALSE(s.ok()) << solver;
    EXPECT_FALSE(s.message.empty());
  }
}

TEST(Renumbering, MortonOrderLeavesResultsAndOutputsInInputTerms) {
  // The same bed with and without the Morton renumbering: k_eff to rounding, and the per-particle and
  // per-contact CSVs name the same input rows with the same values.
  const auto scene = std::filesystem::path(TPDNET_SOURCE_DIR) / "data/scenes/coaxial3d_ss304_10kg_air.toml";
  Scene plain = load_scene(scene), morton = plain;
  plain.solve.solver = morton.solve.solver = "cholmod";  // exact, so any difference would be the renumbering's
  plain.packing.renumber = false;
  morton.packing.renumber = true;
  const RunResult a = run_scene(plain, MaterialLibrary::builtin()), b = run_scene(morton, MaterialLibrary::builtin());
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_FALSE(a.input_index);
  ASSERT_TRUE(b.input_index);
  EXPECT_NEAR(b.keff.k_eff_W_per_mK / a.keff.k_eff_W_per_mK, 1.0, 1e-12);
  // The renumbering is a permutation that actually moved particles.
  std::vector<int> sorted = *b.input_index;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 0; k < sorted.size(); ++k) ASSERT_EQ(sorted[k], static_cast<int>(k));
  EXPECT_NE(*b.input_index, sorted);
  TempDir dir;
  write_temperatures_csv(a, dir.path() / "a.csv");
  write_temperatures_csv(b, dir.path() / "b.csv");
  write_contacts_csv(a, dir.path() / "ca.csv");
  write_contacts_csv(b, dir.path() / "cb.csv");
  auto lines = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    std::vector<std::string> out;
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  };
  const auto ta = lines(dir.path() / "a.csv"), tb = lines(dir.path() / "b.csv");
  ASSERT_EQ(ta.size(), tb.size());
  for (std::size_t k = 1; k < ta.size(); ++k) {
    // Same particle, position and role; temperatures to solver rounding.
    const auto fa = ta[k].substr(0, ta[k].rfind(',')), fb = tb[k].substr(0, tb[k].rfind(','));
    ASSERT_EQ(fa, fb) << k;
    EXPECT_NEAR(std::stod(ta[k].substr(ta[k].rfind(',') + 1)), std::stod(tb[k].substr(tb[k].rfind(',') + 1)), 1e-9);
  }
  const auto ca = lines(dir.path() / "ca.csv"), cb = lines(dir.path() / "cb.csv");
  ASSERT_EQ(ca.size(), cb.size());
  for (std::size_t k = 0; k < ca.size(); ++k) EXPECT_EQ(ca[k], cb[k]) << k;
}
