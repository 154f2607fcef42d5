// Integrator conformance: every time integrator (CVODE BDF with each linear solver, both explicit
// forms) on the same exact problem, an irregular 3-D bed whose transient is known in closed form by the
// eigen-expansion of C dtheta/dt = b - L theta (dense, built here from the edges, independently of the
// solvers' free-node operator), and the same steady end state.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <random>

#include "tpdnet/solvers/explicit.hpp"
#include "tpdnet/solvers/transient.hpp"

namespace tpdnet {
namespace {

struct Problem {
  Network net;
  std::vector<int> free_nodes;
  Eigen::MatrixXd L;
  Eigen::VectorXd b, C;
};

// n^3 grid, hot bottom layer, cold top layer, conductances and capacities spread over a decade.
Problem irregular_grid(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Problem p;
  Network& net = p.net;
  auto id = [&](int i, int j, int k) { return (k * n + j) * n + i; };
  const int N = n * n * n;
  for (int v = 0; v < N; ++v) {
    const int k = v / (n * n);
    net.particle.push_back(v);
    net.role.push_back(k == 0 ? NodeRole::hot : k == n - 1 ? NodeRole::cold : NodeRole::free);
    net.capacity_J_per_K.push_back(std::pow(10.0, -u(rng)));
  }
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int v = id(i, j, k);
        for (int w :
             {i + 1 < n ? id(i + 1, j, k) : -1, j + 1 < n ? id(i, j + 1, k) : -1, k + 1 < n ? id(i, j, k + 1) : -1}) {
          if (w < 0) continue;
          EdgeConductance h;
          h.contact_W_per_K = std::pow(10.0, -u(rng));
          net.edges.push_back({v, w, h, static_cast<int>(net.edges.size())});
        }
      }
  net.hot_K = 310.0;
  net.cold_K = 300.0;
  std::vector<int> index(static_cast<std::size_t>(N), -1);
  for (int v = 0; v < N; ++v)
    if (net.role[static_cast<std::size_t>(v)] == NodeRole::free) {
      index[static_cast<std::size_t>(v)] = static_cast<int>(p.free_nodes.size());
      p.free_nodes.push_back(v);
    }
  const int nf = static_cast<int>(p.free_nodes.size());
  p.L = Eigen::MatrixXd::Zero(nf, nf);
  p.b = Eigen::VectorXd::Zero(nf);
  p.C.resize(nf);
  for (int f = 0; f < nf; ++f)
    p.C(f) = net.capacity_J_per_K[static_cast<std::size_t>(p.free_nodes[static_cast<std::size_t>(f)])];
  for (const auto& e : net.edges) {
    const double H = e.H.total_W_per_K();
    const int a = index[static_cast<std::size_t>(e.i)], c = index[static_cast<std::size_t>(e.j)];
    if (a >= 0) p.L(a, a) += H;
    if (c >= 0) p.L(c, c) += H;
    if (a >= 0 && c >= 0) p.L(a, c) -= H, p.L(c, a) -= H;
    if (a >= 0 && c < 0 && net.role[static_cast<std::size_t>(e.j)] == NodeRole::hot) p.b(a) += H * 10.0;
    if (c >= 0 && a < 0 && net.role[static_cast<std::size_t>(e.i)] == NodeRole::hot) p.b(c) += H * 10.0;
  }
  return p;
}

// theta_f(t) from theta(0) = 0: u = C^(1/2) (theta - theta_ss) decays along the eigenvectors of
// C^(-1/2) L C^(-1/2).
Eigen::VectorXd exact(const Problem& p, double t) {
  const Eigen::VectorXd ss = p.L.ldlt().solve(p.b);
  const Eigen::VectorXd s = p.C.cwiseSqrt(), si = s.cwiseInverse();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(si.asDiagonal() * p.L * si.asDiagonal());
  const Eigen::VectorXd coeff = eig.eigenvectors().transpose() * (-(s.cwiseProduct(ss)));
  return ss + si.cwiseProduct(eig.eigenvectors() * (coeff.array() * (-eig.eigenvalues().array() * t).exp()).matrix());
}

struct Integrator {
  const char* name;
  std::function<TransientResult(const Network&, const TimeSpan&)> run;
  double tolerance_K;  // against the exact transient (the explicit forms are first order in dt)
};

TransientResult cvode(const Network& net, const TimeSpan& span, TransientLinearSolver solver) {
  CvodeOptions o;
  o.rtol = 1e-9;
  o.atol_K = 1e-9;
  o.linear_solver = solver;
  return integrate_cvode(net, span, o);
}

TransientResult explicit_update(const Network& net, const TimeSpan& span, ExplicitForm form) {
  ExplicitOptions o;
  o.form = form;
  o.dt_s = 0.01 * explicit_stable_dt_s(net, form);
  ExplicitReport report;
  return integrate_explicit(net, span, o, report);
}

std::vector<Integrator> integrators() {
  return {
      {"cvode-bdf/klu", [](const Network& n, const TimeSpan& s) { return cvode(n, s, TransientLinearSolver::klu); },
       1e-6},
      {"cvode-bdf/gmres-cholmod",
       [](const Network& n, const TimeSpan& s) { return cvode(n, s, TransientLinearSolver::gmres_cholmod); }, 1e-6},
      {"cvode-bdf/gmres-amg",
       [](const Network& n, const TimeSpan& s) { return cvode(n, s, TransientLinearSolver::gmres_amg); }, 1e-6},
      {"explicit-linear",
       [](const Network& n, const TimeSpan& s) { return explicit_update(n, s, ExplicitForm::linear); }, 2e-2},
      {"explicit-exponential",
       [](const Network& n, const TimeSpan& s) { return explicit_update(n, s, ExplicitForm::exponential); }, 2e-2},
  };
}

class IntegratorConformance : public ::testing::TestWithParam<std::size_t> {};

TEST_P(IntegratorConformance, MatchesTheExactTransient) {
  const Integrator in = integrators()[GetParam()];
  const Problem p = irregular_grid(5, 11);
  TimeSpan span;
  span.t_end_s = 6.0;
  span.output_times_s = {0.2, 1.0, 6.0};
  span.probe_nodes = {p.free_nodes[7]};
  const TransientResult r = in.run(p.net, span);
  ASSERT_TRUE(r.ok()) << in.name << ": " << r.message;
  EXPECT_EQ(r.method, in.name);
  ASSERT_EQ(r.snapshots.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    // The explicit update takes a snapshot at its nearest step, within half a step of the time asked.
    EXPECT_NEAR(r.snapshot_times_s[k], span.output_times_s[k], 1e-3) << in.name;
    const Eigen::VectorXd ex = exact(p, r.snapshot_times_s[k]);
    double worst = 0.0;
    for (std::size_t f = 0; f < p.free_nodes.size(); ++f)
      worst = std::max(worst, std::abs(r.snapshots[k][static_cast<std::size_t>(p.free_nodes[f])] -
                                       ex(static_cast<Eigen::Index>(f))));
    EXPECT_LT(worst, in.tolerance_K) << in.name << " at t = " << r.snapshot_times_s[k];
    // Dirichlet nodes hold their values.
    EXPECT_EQ(r.snapshots[k][0], 10.0);
    EXPECT_EQ(r.snapshots[k][p.net.node_count() - 1], 0.0);
  }
  // One recorder: a probe sample with every history sample, the history starting at t = 0.
  ASSERT_EQ(r.probe_rise_K.size(), r.history.size());
  EXPECT_EQ(r.history.front().t_s, 0.0);
  EXPECT_NEAR(r.history.back().t_s, 6.0, 1e-3);
  EXPECT_NEAR(r.probe_rise_K.back()[0], r.final_rise_K[static_cast<std::size_t>(p.free_nodes[7])], 1e-12);
}

TEST_P(IntegratorConformance, UntilSteadyEndsAtTheSteadyState) {
  const Integrator in = integrators()[GetParam()];
  const Problem p = irregular_grid(4, 12);
  TimeSpan span;
  span.until_steady = true;
  span.steady_tol = 1e-7;
  span.t_end_s = 1e4;
  const TransientResult r = in.run(p.net, span);
  ASSERT_TRUE(r.ok()) << in.name << ": " << r.message;
  EXPECT_TRUE(r.reached_steady);
  const Eigen::VectorXd ss = p.L.ldlt().solve(p.b);
  // The exponential form's fixed point is biased by O(dt) (its weights are not proportional to H).
  const double tol = std::string(in.name) == "explicit-exponential" ? 2e-2 : 1e-4;
  for (std::size_t f = 0; f < p.free_nodes.size(); ++f)
    EXPECT_NEAR(r.final_rise_K[static_cast<std::size_t>(p.free_nodes[f])], ss(static_cast<Eigen::Index>(f)), tol)
        << in.name;
  EXPECT_NEAR(r.history.back().hot_W / -r.history.back().cold_W, 1.0, 1e-3) << in.name;
}

std::string integrator_name(const ::testing::TestParamInfo<std::size_t>& param) {
  std::string s = integrators()[param.param].name;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(Integrators, IntegratorConformance, ::testing::Range<std::size_t>(0, 5), integrator_name);

}  // namespace
}  // namespace tpdnet
