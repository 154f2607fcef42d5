// The explicit TPD update with its stability bound.
#include "tpdnet/solvers/explicit.hpp"

#include "format.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "tpdnet/error.hpp"
#include "tpdnet/keff.hpp"

namespace tpdnet {

ExplicitForm explicit_form_from_string(std::string_view name) {
  if (name == "exponential") return ExplicitForm::exponential;
  if (name == "linear") return ExplicitForm::linear;
  throw Error("explicit_form \"" + std::string(name) + "\"", "unknown form (known: exponential, linear)");
}

std::string to_string(ExplicitForm form) { return form == ExplicitForm::exponential ? "exponential" : "linear"; }

namespace {

// Directed adjacency of the free nodes: for free node i, its neighbours j (any role) and rate H_ij / C_i.
struct Adjacency {
  std::vector<std::size_t> start;  // size nodes + 1
  std::vector<int> neighbour;
  std::vector<double> rate;        // H_ij / C_i, 1/s
  std::vector<double> conductance; // H_ij
};

Adjacency adjacency(const Network& net) {
  const std::size_t n = net.node_count();
  Adjacency a;
  a.start.assign(n + 1, 0);
  for (const auto& e : net.edges) ++a.start[static_cast<std::size_t>(e.i) + 1], ++a.start[static_cast<std::size_t>(e.j) + 1];
  for (std::size_t v = 0; v < n; ++v) a.start[v + 1] += a.start[v];
  a.neighbour.resize(a.start[n]);
  a.rate.resize(a.start[n]);
  a.conductance.resize(a.start[n]);
  std::vector<std::size_t> next(a.start.begin(), a.start.end() - 1);
  for (const auto& e : net.edges) {
    const double H = e.H.total_W_per_K();
    for (const auto& [from, to] : {std::pair{e.i, e.j}, std::pair{e.j, e.i}}) {
      const std::size_t k = next[static_cast<std::size_t>(from)]++;
      a.neighbour[k] = to;
      a.conductance[k] = H;
      a.rate[k] = H / net.capacity_J_per_K[static_cast<std::size_t>(from)];
    }
  }
  return a;
}

double weight(ExplicitForm form, double rate, double dt) {
  return form == ExplicitForm::exponential ? -std::expm1(-rate * dt) : rate * dt;
}

}  // namespace

double explicit_stable_dt_s(const Network& net, ExplicitForm form) {
  const Adjacency a = adjacency(net);
  double bound = std::numeric_limits<double>::infinity();
  for (std::size_t v = 0; v < net.node_count(); ++v) {
    if (net.role[v] != NodeRole::free || a.start[v] == a.start[v + 1]) continue;
    double sum = 0.0, largest = 0.0, second = 0.0;
    for (std::size_t k = a.start[v]; k < a.start[v + 1]; ++k) {
      sum += a.rate[k];
      if (a.rate[k] > largest) second = largest, largest = a.rate[k];
      else if (a.rate[k] > second) second = a.rate[k];
    }
    if (form == ExplicitForm::linear) {
      bound = std::min(bound, 1.0 / sum);
      continue;
    }
    // g(dt) = sum (1 - exp(-x dt)) rises from 0 towards the degree; with one neighbour it stays below 1.
    if (a.start[v + 1] - a.start[v] < 2) continue;
    double lo = 1.0 / sum;                   // g(lo) <= 1 since 1 - e^-y <= y
    double hi = std::log(2.0) / second;      // the two fastest terms alone reach 1 there
    for (int it = 0; it < 100 && hi - lo > 1e-15 * hi; ++it) {
      const double mid = 0.5 * (lo + hi);
      double g = 0.0;
      for (std::size_t k = a.start[v]; k < a.start[v + 1]; ++k) g += weight(form, a.rate[k], mid);
      (g <= 1.0 ? lo : hi) = mid;
    }
    bound = std::min(bound, lo);
  }
  return bound;
}

TransientResult integrate_explicit(const Network& net, const TimeSpan& span, const ExplicitOptions& options,
                                   ExplicitReport& report) {
  const auto start = std::chrono::steady_clock::now();
  TransientResult out;
  out.method = "explicit-" + to_string(options.form);
  const Adjacency a = adjacency(net);
  report.dt_bound_s = explicit_stable_dt_s(net, options.form);
  if (options.dt_s) {
    if (!(*options.dt_s > 0.0)) throw Error("[solve] dt_s", "must be positive");
    if (*options.dt_s > report.dt_bound_s)
      throw Error("[solve] dt_s", "dt_s = " + detail::format_number(*options.dt_s, "%g") + " s exceeds the stability bound " +
                                      detail::format_number(report.dt_bound_s, "%g") + " s of the " + to_string(options.form) +
                                      " update (sum of weights <= 1 at every particle); use at most that, or omit dt_s");
    report.dt_s = *options.dt_s;
  } else {
    report.dt_s = std::isfinite(report.dt_bound_s) ? options.safety * report.dt_bound_s : span.t_end_s / 1000.0;
  }
  const double dt = report.dt_s;
  if (!(span.t_end_s > 0.0)) throw Error("[solve] t_end_s", "the explicit mode needs t_end_s > 0 (also as the limit of until_steady)");
  const double steps_needed = std::ceil(span.t_end_s / dt);
  if (!span.until_steady && steps_needed > static_cast<double>(options.max_steps))
    throw Error("[solve] t_end_s", "the explicit run would need " + std::to_string(static_cast<long long>(steps_needed)) +
                                       " steps of dt = " + detail::format_number(dt, "%g") + " s, more than max_steps = " +
                                       std::to_string(options.max_steps) +
                                       " (the bed is too stiff for explicit stepping: use mode = \"transient\")");
  const long total_steps = static_cast<long>(std::min(steps_needed, static_cast<double>(options.max_steps)));
  // About 2000 samples over a fixed-length run; until steady, a check at least every 1000 steps.
  const long every = options.record_every > 0 ? options.record_every
                                              : std::clamp(total_steps / 2000, 1L, span.until_steady ? 1000L : total_steps);

  const std::size_t n = net.node_count();
  const double dT = net.hot_K - net.cold_K;
  std::vector<double> theta(n), next(n);
  for (std::size_t v = 0; v < n; ++v)
    theta[v] = net.role[v] == NodeRole::free ? span.initial_rise_K : (net.role[v] == NodeRole::hot ? dT : 0.0);
  std::vector<double> w(a.rate.size());
  for (std::size_t k = 0; k < w.size(); ++k) w[k] = weight(options.form, a.rate[k], dt);

  // Heat the update moves out of the Dirichlet sets into free nodes, per unit time: C_f w_fd (theta_d - theta_f) / dt.
  auto flows = [&](double t) {
    TimeSample s{t, 0.0, 0.0};
    for (std::size_t v = 0; v < n; ++v) {
      if (net.role[v] != NodeRole::free) continue;
      for (std::size_t k = a.start[v]; k < a.start[v + 1]; ++k) {
        const auto d = static_cast<std::size_t>(a.neighbour[k]);
        if (net.role[d] == NodeRole::free) continue;
        const double q = net.capacity_J_per_K[v] * w[k] * (theta[d] - theta[v]) / dt;
        (net.role[d] == NodeRole::hot ? s.hot_W : s.cold_W) += q;
      }
    }
    return s;
  };
  // Free-free edges whose two directions move different energy (C_i w_ij != C_j w_ji): only the
  // exponential form with unequal capacities has any.
  struct Asymmetry {
    std::size_t i, j;
    double c;  // C_i w_ij - C_j w_ji
  };
  std::vector<Asymmetry> asymmetric;
  for (const auto& e : net.edges) {
    const auto i = static_cast<std::size_t>(e.i), j = static_cast<std::size_t>(e.j);
    if (net.role[i] != NodeRole::free || net.role[j] != NodeRole::free) continue;
    const double H = e.H.total_W_per_K();
    const double c = net.capacity_J_per_K[i] * weight(options.form, H / net.capacity_J_per_K[i], dt) -
                     net.capacity_J_per_K[j] * weight(options.form, H / net.capacity_J_per_K[j], dt);
    if (c != 0.0) asymmetric.push_back({i, j, c});
  }
  std::size_t next_output = 0;
  double created_J = 0.0;
  double stored0 = 0.0;
  for (std::size_t v = 0; v < n; ++v)
    if (net.role[v] == NodeRole::free) stored0 += net.capacity_J_per_K[v] * theta[v];
  // The history holds the physical heat flows (the network's H on the current temperatures); the
  // steady test uses the flows the update itself moves, which balance at its own fixed point.
  std::vector<TimeSample> moved;
  auto record = [&](double t) {
    const BoundaryHeatFlows f = boundary_heat_flows(net, theta);
    out.history.push_back({t, f.hot_W, f.cold_W});
    std::vector<double> probes;
    for (int v : span.probe_nodes) probes.push_back(theta[static_cast<std::size_t>(v)]);
    out.probe_rise_K.push_back(std::move(probes));
    moved.push_back(flows(t));
  };
  record(0.0);
  long step = 0;
  for (; step < total_steps; ++step) {
    const double t = static_cast<double>(step) * dt;
    while (next_output < span.output_times_s.size() && span.output_times_s[next_output] <= t + 0.5 * dt) {
      out.snapshot_times_s.push_back(t);
      out.snapshots.push_back(theta);
      ++next_output;
    }
    for (std::size_t v = 0; v < n; ++v) {
      double x = theta[v];
      if (net.role[v] == NodeRole::free)
        for (std::size_t k = a.start[v]; k < a.start[v + 1]; ++k)
          x += (theta[static_cast<std::size_t>(a.neighbour[k])] - theta[v]) * w[k];
      next[v] = x;
    }
    // Energy created by this step's free-free exchanges: C_i w_ij (T_j - T_i) + C_j w_ji (T_i - T_j).
    for (const auto& [i, j, c] : asymmetric) created_J += (theta[j] - theta[i]) * c;
    theta.swap(next);
    if ((step + 1) % every == 0) {
      record(static_cast<double>(step + 1) * dt);
      if (!std::isfinite(out.history.back().hot_W)) {
        out.status = SolveStatus::failed;
        out.message = "temperatures became non-finite at step " + std::to_string(step + 1);
        return out;
      }
      if (span.until_steady && heat_flows_steady(moved, span.steady_tol)) {
        out.reached_steady = true;
        ++step;
        break;
      }
    }
  }
  out.steps = step;
  out.t_final_s = static_cast<double>(step) * dt;
  while (next_output < span.output_times_s.size() && span.output_times_s[next_output] <= out.t_final_s + 0.5 * dt) {
    out.snapshot_times_s.push_back(out.t_final_s);
    out.snapshots.push_back(theta);
    ++next_output;
  }
  double stored = 0.0;
  for (std::size_t v = 0; v < n; ++v)
    if (net.role[v] == NodeRole::free) stored += net.capacity_J_per_K[v] * theta[v];
  report.energy_error = std::abs(stored - stored0) > 0.0 ? std::abs(created_J) / std::abs(stored - stored0) : std::abs(created_J);
  out.final_rise_K = theta;
  if (span.until_steady && !out.reached_steady) {
    out.status = SolveStatus::failed;
    out.message = step >= options.max_steps
                      ? "no steady state within max_steps = " + std::to_string(options.max_steps) + " steps of dt = " +
                            detail::format_number(dt, "%g") + " s (the bed is too stiff for explicit stepping: use mode = \"transient\")"
                      : "did not reach steady state (to steady_tol) by t_end_s = " + detail::format_number(span.t_end_s, "%g") + " s";
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace tpdnet
