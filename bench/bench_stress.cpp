// Stability stress report: beds with conductance contrasts 1 .. 1e6 and capacities over three decades
// (stiffness ratios up to ~1e10), 1e3 .. 1e5 particles. Every solver must either succeed with every
// temperature inside [T_cold, T_hot], finite, with its energy balance, or stop with a clear message.
// Then the resolved solve's contrast sweep: the sc unit cell at solid fraction 0.5, k_s/k_f = 1 .. 1e8,
// PFMG-CG and SMG-CG, with the iterations, time, heat balance and k_e/k_f (Kushch 2013 where known).
//   ./build/bench/bench_stress [MAX_NODES [CELLS_PER_DIAMETER]]   (defaults 100000, 96)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "tpdnet/base/error.hpp"
#include "tpdnet/network/keff.hpp"
#include "tpdnet/resolve/resolve.hpp"
#include "tpdnet/scene/scene.hpp"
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

// The sc unit cell at c = 0.5 (nearest-neighbour distance 2.0309 r) in continuum air, resolved over
// k_s/k_f = 1 .. 1e8 with both structured-multigrid preconditioners.
void resolved_contrast_sweep(double cells_per_diameter) {
  constexpr double k_air = 0.0262, r = 0.5e-3;
  const double spacing = r * std::cbrt(4.0 * 3.14159265358979323846 / 1.5);
  struct Known {
    double alpha, exact;  // Kushch 2013, Table 3.1 and Appendix A.2
  };
  const std::vector<Known> known{{10.0, 3.145}, {1000.0, 5.831}, {1e8, 5.89112}};
  std::printf("\nresolved sc unit cell, c = 0.5, %g cells per diameter (finest of 3 levels)\n", cells_per_diameter);
  std::printf(
      "alpha,preconditioner,cells_finest,iterations_per_level,wall_s,energy_balance_max,k_e_over_k_f,"
      "error_estimate,kushch,relative_error\n");
  const MaterialLibrary materials = MaterialLibrary::builtin();
  // Full precision: std::to_string's six decimals moved the spacing from 1.0155621e-3 to 1.016e-3 m.
  auto full = [](double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    return std::string(buf);
  };
  for (const double alpha : {1.0, 10.0, 100.0, 1e3, 1e4, 1e6, 1e8})
    for (const bool smg : {false, true}) {
      const std::string toml =
          "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [3, 3, 3]\nradius_m = " + full(r) +
          "\nspacing_m = " + full(spacing) +
          "\n[solid]\nmaterial = \"glass\"\nconductivity_W_per_mK = " + full(alpha * k_air) +
          "\n[fluid]\ngas = \"air\"\npressure_Pa = 1e7\ntemperature_K = 300\n[boundary]\nkind = "
          "\"periodic\"\n";
      resolve::ResolveOptions o;
      o.cells_per_diameter = cells_per_diameter;
      o.smg = smg;
      const auto t0 = std::chrono::steady_clock::now();
      try {
        const auto res = resolve::resolve_scene(parse_scene(toml, "bench", "."), materials, o);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::string its;
        double balance = 0.0;
        for (const auto& l : res.levels) {
          its += (its.empty() ? "" : " ") + std::to_string(l.iterations);
          balance = std::max(balance, l.energy_balance);
        }
        const double ke = res.k_eff.value / res.fluid_W_per_mK;
        double exact = 0.0;
        for (const auto& k : known)
          if (k.alpha == alpha) exact = k.exact;
        if (alpha == 1.0) exact = 1.0;
        std::printf("%g,%s,%lld,%s,%.3f,%.2g,%.6f,%.2g,%s,%s\n", alpha, smg ? "smg" : "pfmg",
                    res.levels.back().cell_count, its.c_str(), wall, balance, ke,
                    res.k_eff.error_estimate / res.fluid_W_per_mK, exact > 0.0 ? std::to_string(exact).c_str() : "",
                    exact > 0.0 ? std::to_string(ke / exact - 1.0).c_str() : "");
      } catch (const Error& e) {
        std::printf("%g,%s,,,,,,,,\"%s\"\n", alpha, smg ? "smg" : "pfmg", e.what());
      }
    }
}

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
  resolved_contrast_sweep(argc > 2 ? std::atof(argv[2]) : 96.0);
  return 0;
}
