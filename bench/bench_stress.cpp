// Stability stress report: beds with conductance contrasts 1 .. 1e6 and capacities over three decades
// (stiffness ratios up to ~1e10), 1e3 .. 1e5 particles. Every solver must either succeed with every
// temperature inside [T_cold, T_hot], finite, with its energy balance, or stop with a clear message.
//   ./build/bench/bench_stress [MAX_NODES]   (default 100000)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "tpdnet/error.hpp"
#include "tpdnet/keff.hpp"
#include "tpdnet/solvers/explicit.hpp"
#include "tpdnet/solvers/steady.hpp"
#include "tpdnet/solvers/transient.hpp"

using namespace tpdnet;

namespace {

// n^3 grid, hot bottom plane, cold top plane; H log-uniform over `h_decades`, C over `c_decades`.
Network grid(int n, double h_decades, double c_decades, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Network net;
  auto id = [&](int i, int j, int k) { return (k * n + j) * n + i; };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        net.particle.push_back(id(i, j, k));
        net.role.push_back(k == 0 ? NodeRole::hot : k == n - 1 ? NodeRole::cold : NodeRole::free);
        net.capacity_J_per_K.push_back(std::pow(10.0, -c_decades * u(rng)));
        auto add = [&](int other) {
          EdgeConductance h;
          h.contact_W_per_K = std::pow(10.0, -h_decades * u(rng));
          net.edges.push_back({id(i, j, k), other, h, static_cast<int>(net.edges.size())});
        };
        if (i + 1 < n) add(id(i + 1, j, k));
        if (j + 1 < n) add(id(i, j + 1, k));
        if (k + 1 < n) add(id(i, j, k + 1));
      }
  net.hot_K = 310.0;
  net.cold_K = 300.0;
  return net;
}

// Maximum-principle violation (K beyond [0, dT]) and whether all values are finite.
std::pair<double, bool> check(const std::vector<double>& rise, double dT) {
  double worst = 0.0;
  bool finite = true;
  for (double x : rise) {
    finite = finite && std::isfinite(x);
    worst = std::max({worst, -x, x - dT});
  }
  return {worst, finite};
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const long max_nodes = argc > 1 ? std::atol(argv[1]) : 100000;
  std::printf("nodes,h_decades,c_decades,stiffness_ratio,method,status,wall_s,max_principle_violation_K,message\n");
  for (int n : {10, 22, 47}) {
    if (static_cast<long>(n) * n * n > max_nodes) break;
    for (double h_dec : {0.0, 3.0, 6.0}) {
      const Network net = grid(n, h_dec, 3.0, 7);
      const double dT = net.hot_K - net.cold_K;
      // Stiffness ratio kappa = max_i (sum_j H_ij / C_i) / lambda_min, with lambda_min estimated from the
      // CVODE run's time to steady state, t_steady ~ ln(1/steady_tol) / lambda_min.
      const double rate_max = 1.0 / explicit_stable_dt_s(net, ExplicitForm::linear);
      auto t0 = std::chrono::steady_clock::now();
      const SteadySolution steady = solve_steady(net);
      const double steady_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const auto [s_viol, s_fin] = check(steady.rise_K, dT);
      TimeSpan span;
      span.until_steady = true;
      span.steady_tol = 1e-4;
      span.t_end_s = 1e12;
      CvodeOptions o;
      o.linear_solver = TransientLinearSolver::gmres_cholmod;
      t0 = std::chrono::steady_clock::now();
      const TransientResult r = integrate_cvode(net, span, o);
      const double cv_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double stiffness = rate_max * r.t_final_s / std::log(1e4);  // t_steady ~ ln(1/tol) / lambda_min
      const auto [c_viol, c_fin] = check(r.final_rise_K, dT);
      std::printf("%zu,%g,3,%.3g,steady-cholmod,%s,%.4g,%.3g,%s\n", net.node_count(), h_dec, stiffness,
                  steady.ok() && s_fin ? "ok" : "failed", steady_s, s_viol, steady.message.c_str());
      std::printf("%zu,%g,3,%.3g,%s,%s,%.4g,%.3g,%s\n", net.node_count(), h_dec, stiffness, r.method.c_str(),
                  r.ok() && c_fin ? "ok" : "failed", cv_s, c_viol, r.message.c_str());
      ExplicitOptions e;
      e.form = ExplicitForm::exponential;
      e.max_steps = std::max<long>(
          1000, static_cast<long>(1e9 / (6.0 * static_cast<double>(net.node_count()))));  // ~1e9 edge updates
      ExplicitReport rep;
      t0 = std::chrono::steady_clock::now();
      try {
        TimeSpan xs = span;
        xs.t_end_s = r.t_final_s;
        const TransientResult x = integrate_explicit(net, xs, e, rep);
        const auto [x_viol, x_fin] = check(x.final_rise_K, dT);
        std::printf("%zu,%g,3,%.3g,%s,%s,%.4g,%.3g,%s\n", net.node_count(), h_dec, stiffness, x.method.c_str(),
                    x.ok() && x_fin ? "ok" : "stopped",
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), x_viol,
                    x.message.c_str());
      } catch (const Error& err) {
        std::printf("%zu,%g,3,%.3g,explicit-exponential,refused,0,0,\"%s\"\n", net.node_count(), h_dec, stiffness,
                    err.what());
      }
    }
  }
  return 0;
}
