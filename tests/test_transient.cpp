// Transient modes against exact solutions: CVODE (KLU and GMRES+Cholesky) and the explicit TPD update on
// a two-node problem and a 1-D chain (eigen-expansion), t -> infinity against the steady solve, the
// exponential form's bias and energy error, the stability bound, and the maximum principle on stiff beds.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "tpdnet/base/error.hpp"
#include "tpdnet/solvers/explicit.hpp"
#include "tpdnet/solvers/steady.hpp"
#include "tpdnet/solvers/transient.hpp"

namespace tpdnet {
namespace {

// A network built directly: roles, capacities, edges (i, j, H).
Network make_network(const std::vector<NodeRole>& roles, const std::vector<double>& C,
                     const std::vector<std::tuple<int, int, double>>& edges, double hot_K = 310.0,
                     double cold_K = 300.0) {
  Network net;
  net.role = roles;
  net.capacity_J_per_K = C;
  for (std::size_t v = 0; v < roles.size(); ++v) net.particle.push_back(static_cast<int>(v));
  for (const auto& [i, j, H] : edges) {
    EdgeConductance h;
    h.contact_W_per_K = H;
    net.edges.push_back({i, j, h, static_cast<int>(net.edges.size())});
  }
  net.hot_K = hot_K;
  net.cold_K = cold_K;
  return net;
}

// Chain: hot node 0, free nodes 1..n, cold node n+1; conductances H_k between k and k+1.
Network chain(int n, const std::vector<double>& H, const std::vector<double>& C_free) {
  std::vector<NodeRole> roles(static_cast<std::size_t>(n) + 2, NodeRole::free);
  roles.front() = NodeRole::hot;
  roles.back() = NodeRole::cold;
  std::vector<double> C(static_cast<std::size_t>(n) + 2, 1.0);
  for (int k = 0; k < n; ++k) C[static_cast<std::size_t>(k) + 1] = C_free[static_cast<std::size_t>(k)];
  std::vector<std::tuple<int, int, double>> edges;
  for (int k = 0; k <= n; ++k) edges.emplace_back(k, k + 1, H[static_cast<std::size_t>(k)]);
  return make_network(roles, C, edges);
}

// Exact theta(t) of C dtheta/dt = b - L theta, theta(0) = 0, by the symmetric eigen-expansion.
Eigen::VectorXd exact_chain(int n, const std::vector<double>& H, const std::vector<double>& C, double dT, double t) {
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n), c(n);
  for (int k = 0; k < n; ++k) c(k) = C[static_cast<std::size_t>(k)];
  for (int k = 0; k <= n; ++k) {
    const double h = H[static_cast<std::size_t>(k)];
    const int a = k - 1, bb = k;  // free indices of nodes k and k+1
    if (a >= 0) L(a, a) += h;
    if (bb < n) L(bb, bb) += h;
    if (a >= 0 && bb < n) L(a, bb) -= h, L(bb, a) -= h;
  }
  b(0) = H[0] * dT;
  const Eigen::VectorXd ss = L.ldlt().solve(b);
  const Eigen::VectorXd s = c.cwiseSqrt(), si = s.cwiseInverse();
  const Eigen::MatrixXd A = si.asDiagonal() * L * si.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(A);
  // u = C^(1/2) (theta - ss); u(0) = -C^(1/2) ss; u(t) = V exp(-Lambda t) V^T u(0)
  const Eigen::VectorXd u0 = -(s.cwiseProduct(ss));
  const Eigen::VectorXd coeff = eig.eigenvectors().transpose() * u0;
  Eigen::VectorXd u = eig.eigenvectors() * (coeff.array() * (-eig.eigenvalues().array() * t).exp()).matrix();
  return ss + si.cwiseProduct(u);
}

TEST(Transient, TwoNodesMatchExponentialRelaxation) {
  // Hot node at dT = 10 K, one free node of C = 2 J/K through H = 0.5 W/K: theta = dT (1 - exp(-t H / C)).
  const Network net = make_network({NodeRole::hot, NodeRole::free}, {1.0, 2.0}, {{0, 1, 0.5}}, 310.0, 300.0);
  // (the free node has no path to a cold node here; it simply relaxes to the hot temperature)
  TimeSpan span;
  span.t_end_s = 20.0;
  span.output_times_s = {1.0, 4.0, 10.0, 20.0};
  for (auto solver : {TransientLinearSolver::klu, TransientLinearSolver::gmres_cholmod}) {
    CvodeOptions o;
    o.rtol = 1e-10;
    o.atol_K = 1e-10;
    o.linear_solver = solver;
    const TransientResult r = integrate_cvode(net, span, o);
    ASSERT_TRUE(r.ok()) << r.message;
    ASSERT_EQ(r.snapshots.size(), 4u);
    for (std::size_t k = 0; k < 4; ++k) {
      const double t = span.output_times_s[k];
      EXPECT_NEAR(r.snapshots[k][1], 10.0 * (1.0 - std::exp(-t * 0.25)), 1e-7) << to_string(solver) << " t = " << t;
    }
  }
  // Both explicit forms: the exponential form is exact for a single link (w = 1 - exp(-H dt/C)).
  ExplicitOptions e;
  e.form = ExplicitForm::exponential;
  e.dt_s = 0.01;
  ExplicitReport rep;
  const TransientResult x = integrate_explicit(net, span, e, rep);
  EXPECT_NEAR(x.snapshots[1][1], 10.0 * (1.0 - std::exp(-4.0 * 0.25)), 1e-9);
  e.form = ExplicitForm::linear;
  const TransientResult y = integrate_explicit(net, span, e, rep);
  // Forward Euler: (1 - H dt / C)^n against exp(-H t / C): error O(dt).
  EXPECT_NEAR(y.snapshots[1][1], 10.0 * (1.0 - std::pow(1.0 - 0.25 * 0.01, 400)), 1e-9);
  EXPECT_NEAR(y.snapshots[1][1], 10.0 * (1.0 - std::exp(-1.0)), 5e-3);
}

TEST(Transient, ChainMatchesEigenExpansion) {
  const int n = 12;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.2, 2.0);
  std::vector<double> H(n + 1), C(n);
  for (auto& h : H) h = u(rng);
  for (auto& c : C) c = u(rng);
  const Network net = chain(n, H, C);
  TimeSpan span;
  span.t_end_s = 30.0;
  span.output_times_s = {0.5, 3.0, 30.0};
  for (auto solver : {TransientLinearSolver::klu, TransientLinearSolver::gmres_cholmod}) {
    CvodeOptions o;
    o.rtol = 1e-9;
    o.atol_K = 1e-9;
    o.linear_solver = solver;
    const TransientResult r = integrate_cvode(net, span, o);
    ASSERT_TRUE(r.ok()) << r.message;
    for (std::size_t k = 0; k < span.output_times_s.size(); ++k) {
      const Eigen::VectorXd ex = exact_chain(n, H, C, 10.0, span.output_times_s[k]);
      for (int i = 0; i < n; ++i) EXPECT_NEAR(r.snapshots[k][static_cast<std::size_t>(i) + 1], ex(i), 1e-6);
    }
  }
  // Linear explicit at a tenth of its bound: first-order error, small.
  ExplicitOptions e;
  e.form = ExplicitForm::linear;
  e.dt_s = 0.1 * explicit_stable_dt_s(net, ExplicitForm::linear);
  ExplicitReport rep;
  const TransientResult x = integrate_explicit(net, span, e, rep);
  ASSERT_TRUE(x.ok());
  const Eigen::VectorXd ex = exact_chain(n, H, C, 10.0, x.snapshot_times_s[1]);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(x.snapshots[1][static_cast<std::size_t>(i) + 1], ex(i), 5e-3);
  EXPECT_LT(rep.energy_error, 1e-12);  // the linear form is pairwise symmetric
}

// A small irregular bed: 3-D grid with random conductances and capacities, hot bottom and cold top.
Network random_grid(int n, double h_decades, double c_decades, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int N = n * n * n;
  std::vector<NodeRole> roles(static_cast<std::size_t>(N), NodeRole::free);
  std::vector<double> C(static_cast<std::size_t>(N));
  auto id = [&](int i, int j, int k) { return (k * n + j) * n + i; };
  std::vector<std::tuple<int, int, double>> edges;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int v = id(i, j, k);
        roles[static_cast<std::size_t>(v)] = k == 0 ? NodeRole::hot : k == n - 1 ? NodeRole::cold : NodeRole::free;
        C[static_cast<std::size_t>(v)] = std::pow(10.0, -c_decades * u(rng));
        if (i + 1 < n) edges.emplace_back(v, id(i + 1, j, k), std::pow(10.0, -h_decades * u(rng)));
        if (j + 1 < n) edges.emplace_back(v, id(i, j + 1, k), std::pow(10.0, -h_decades * u(rng)));
        if (k + 1 < n) edges.emplace_back(v, id(i, j, k + 1), std::pow(10.0, -h_decades * u(rng)));
      }
  return make_network(roles, C, edges);
}

TEST(Transient, LongTimeLimitIsTheSteadyState) {
  const Network net = random_grid(6, 1.0, 1.0, 3);
  const SteadySolution steady = solve_steady(net);
  ASSERT_TRUE(steady.ok());
  TimeSpan span;
  span.until_steady = true;
  span.steady_tol = 1e-9;
  span.t_end_s = 1e6;
  CvodeOptions o;
  o.rtol = 1e-10;
  o.atol_K = 1e-12;
  const TransientResult r = integrate_cvode(net, span, o);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_TRUE(r.reached_steady);
  for (std::size_t v = 0; v < net.node_count(); ++v) EXPECT_NEAR(r.final_rise_K[v], steady.rise_K[v], 1e-6);
  // The linear explicit form converges to the same state.
  ExplicitOptions e;
  e.form = ExplicitForm::linear;
  ExplicitReport rep;
  TimeSpan es = span;
  es.steady_tol = 1e-10;
  const TransientResult x = integrate_explicit(net, es, e, rep);
  ASSERT_TRUE(x.ok()) << x.message;
  for (std::size_t v = 0; v < net.node_count(); ++v) EXPECT_NEAR(x.final_rise_K[v], steady.rise_K[v], 1e-6);
}

TEST(Transient, ExponentialFormBiasShrinksWithDt) {
  // Its fixed point is not the steady state when a node's conductances differ (the weights
  // 1 - exp(-H dt/C) are not proportional to H): the bias is first order in dt.
  const Network net = random_grid(5, 1.0, 0.0, 9);
  const SteadySolution steady = solve_steady(net);
  auto bias = [&](double fraction) {
    ExplicitOptions e;
    e.form = ExplicitForm::exponential;
    e.dt_s = fraction * explicit_stable_dt_s(net, ExplicitForm::exponential);
    TimeSpan span;
    span.until_steady = true;
    span.steady_tol = 1e-11;
    span.t_end_s = 1e4;
    ExplicitReport rep;
    const TransientResult x = integrate_explicit(net, span, e, rep);
    EXPECT_TRUE(x.ok()) << x.message;
    double worst = 0.0;
    for (std::size_t v = 0; v < net.node_count(); ++v)
      worst = std::max(worst, std::abs(x.final_rise_K[v] - steady.rise_K[v]));
    return worst / 10.0;
  };
  const double b1 = bias(0.8), b2 = bias(0.4), b3 = bias(0.2);
  EXPECT_GT(b1, 1e-4);
  EXPECT_NEAR(b2 / b1, 0.5, 0.06);
  EXPECT_NEAR(b3 / b2, 0.5, 0.06);
}

TEST(Transient, ExplicitEnergyConservation) {
  TimeSpan span;
  span.t_end_s = 5.0;
  ExplicitReport rep;
  ExplicitOptions e;
  // Equal capacities: both forms exchange pairwise-equal energy.
  const Network equal = random_grid(5, 1.0, 0.0, 4);
  for (auto form : {ExplicitForm::exponential, ExplicitForm::linear}) {
    e.form = form;
    integrate_explicit(equal, span, e, rep);
    EXPECT_LT(rep.energy_error, 1e-12) << to_string(form);
  }
  // Unequal capacities: the exponential form creates energy, and says how much.
  const Network unequal = random_grid(5, 1.0, 1.0, 4);
  e.form = ExplicitForm::exponential;
  integrate_explicit(unequal, span, e, rep);
  EXPECT_GT(rep.energy_error, 1e-6);
  e.form = ExplicitForm::linear;
  integrate_explicit(unequal, span, e, rep);
  EXPECT_LT(rep.energy_error, 1e-12);
}

TEST(Transient, UnstableDtIsRefusedWithTheBound) {
  const Network net = random_grid(4, 1.0, 1.0, 2);
  const double bound = explicit_stable_dt_s(net, ExplicitForm::exponential);
  ExplicitOptions e;
  e.dt_s = 1.01 * bound;
  TimeSpan span;
  span.t_end_s = 1.0;
  ExplicitReport rep;
  try {
    integrate_explicit(net, span, e, rep);
    FAIL() << "no error";
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("stability bound"), std::string::npos) << err.what();
  }
  // The exponential bound exceeds the linear one (1 - e^-y < y).
  EXPECT_GT(bound, explicit_stable_dt_s(net, ExplicitForm::linear));
}

TEST(StressSuite, StiffBedsKeepTheMaximumPrinciple) {
  // Conductance contrasts up to 1e6 and capacities over 3 decades (stiffness ratios to ~1e10): CVODE
  // succeeds with every temperature inside [T_cold, T_hot]; the explicit mode refuses runs it cannot do.
  for (double decades : {0.0, 2.0, 6.0}) {
    const Network net = random_grid(8, decades, 3.0, 17);
    TimeSpan span;
    span.t_end_s = 1e3;
    span.output_times_s = {1e-3, 1.0, 1e3};
    for (auto solver : {TransientLinearSolver::klu, TransientLinearSolver::gmres_cholmod}) {
      CvodeOptions o;
      o.linear_solver = solver;
      const TransientResult r = integrate_cvode(net, span, o);
      ASSERT_TRUE(r.ok()) << r.message;
      for (const auto& snap : r.snapshots)
        for (double th : snap) {
          ASSERT_TRUE(std::isfinite(th));
          EXPECT_GE(th, -1e-4);
          EXPECT_LE(th, 10.0 + 1e-4);
        }
    }
    ExplicitOptions e;
    e.max_steps = 200000;
    ExplicitReport rep;
    try {
      const TransientResult x = integrate_explicit(net, span, e, rep);
      for (double th : x.final_rise_K) {
        EXPECT_GE(th, -1e-12);
        EXPECT_LE(th, 10.0 + 1e-12);
      }
    } catch (const Error& err) {
      EXPECT_NE(std::string(err.what()).find("max_steps"), std::string::npos) << err.what();
    }
  }
}

}  // namespace
}  // namespace tpdnet
