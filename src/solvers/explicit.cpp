// The explicit TPD update with its stability bound.
#include "tpdnet/solvers/explicit.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "base/format.hpp"
#include "solvers/free_system.hpp"
#include "solvers/stable_step.hpp"
#include "solvers/time_series.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet {

ExplicitForm explicit_form_from_string(std::string_view name) {
  if (name == "exponential") return ExplicitForm::exponential;
  if (name == "linear") return ExplicitForm::linear;
  throw Error("explicit_form \"" + std::string(name) + "\"", "unknown form (known: exponential, linear)");
}

std::string to_string(ExplicitForm form) { return form == ExplicitForm::exponential ? "exponential" : "linear"; }

namespace {

double weight(ExplicitForm form, double rate, double dt) {
  return form == ExplicitForm::exponential ? -std::expm1(-rate * dt) : rate * dt;
}

// Calls f(r, c, H) for every coupling of two free nodes (each once: L_ff's lower off-diagonal entries).
template <class F>
void for_each_free_pair(const SymmetricCsc& L, F&& f) {
  for (int c = 0; c < L.n; ++c)
    for (int k = L.col_ptr[c] + 1; k < L.col_ptr[c + 1]; ++k)
      f(static_cast<std::size_t>(k), L.row_index[k], c, -L.values[k]);
}

// The rates H_ij / C_i of every free node towards its neighbours (free or Dirichlet), as rows.
struct NodeRates {
  std::vector<std::size_t> start;  // size free + 1
  std::vector<double> rate;        // 1/s
};

NodeRates node_rates(const FreeSystem& sys) {
  const std::size_t n = sys.size();
  const auto& C = sys.capacity_J_per_K();
  NodeRates a;
  a.start.assign(n + 1, 0);
  for_each_free_pair(sys.matrix(), [&](std::size_t, int r, int c, double) { ++a.start[r + 1], ++a.start[c + 1]; });
  for (const auto& b : sys.boundary_couplings()) ++a.start[static_cast<std::size_t>(b.free) + 1];
  for (std::size_t v = 0; v < n; ++v) a.start[v + 1] += a.start[v];
  a.rate.resize(a.start[n]);
  std::vector<std::size_t> next(a.start.begin(), a.start.end() - 1);
  for_each_free_pair(sys.matrix(), [&](std::size_t, int r, int c, double H) {
    a.rate[next[r]++] = H / C[r];
    a.rate[next[c]++] = H / C[c];
  });
  for (const auto& b : sys.boundary_couplings())
    a.rate[next[static_cast<std::size_t>(b.free)]++] = b.H_W_per_K / C[static_cast<std::size_t>(b.free)];
  return a;
}

}  // namespace

double explicit_stable_dt_s(const FreeSystem& sys, ExplicitForm form) {
  const NodeRates a = node_rates(sys);
  double bound = std::numeric_limits<double>::infinity();
  for (std::size_t v = 0; v < sys.size(); ++v) {
    if (a.start[v] == a.start[v + 1]) continue;
    double sum = 0.0, largest = 0.0, second = 0.0;
    for (std::size_t k = a.start[v]; k < a.start[v + 1]; ++k) {
      sum += a.rate[k];
      if (a.rate[k] > largest)
        second = largest, largest = a.rate[k];
      else if (a.rate[k] > second)
        second = a.rate[k];
    }
    if (form == ExplicitForm::linear) {
      bound = std::min(bound, 1.0 / sum);
      continue;
    }
    // g(dt) = sum (1 - exp(-x dt)) rises from 0 towards the degree; with one neighbour it stays below 1.
    if (a.start[v + 1] - a.start[v] < 2) continue;
    double lo = 1.0 / sum;               // g(lo) <= 1 since 1 - e^-y <= y
    double hi = std::log(2.0) / second;  // the two fastest terms alone reach 1 there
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

double explicit_stable_dt_s(const Network& network, ExplicitForm form) {
  return explicit_stable_dt_s(FreeSystem(network), form);
}

TransientResult integrate_explicit(const Network& net, const TimeSpan& span, const ExplicitOptions& options,
                                   ExplicitReport& report) {
  const auto start = std::chrono::steady_clock::now();
  TransientResult out;
  out.method = "explicit-" + to_string(options.form);
  const FreeSystem sys(net);
  report.dt_bound_s = explicit_stable_dt_s(sys, options.form);
  if (options.dt_s) {
    if (!(*options.dt_s > 0.0)) throw Error("explicit update", "dt_s must be positive");
    if (*options.dt_s > report.dt_bound_s)
      throw Error("explicit update",
                  "dt_s = " + detail::format_number(*options.dt_s, "%g") + " s exceeds the stability bound " +
                      detail::format_number(report.dt_bound_s, "%g") + " s of the " + to_string(options.form) +
                      " update (sum of weights <= 1 at every particle); use at most that, or omit dt_s");
    report.dt_s = *options.dt_s;
  } else {
    report.dt_s = std::isfinite(report.dt_bound_s) ? options.safety * report.dt_bound_s : span.t_end_s / 1000.0;
  }
  const double dt = report.dt_s;
  if (!(span.t_end_s > 0.0)) throw Error("explicit update", "needs t_end_s > 0 (also as the limit of until_steady)");
  const double steps_needed = std::ceil(span.t_end_s / dt);
  if (!span.until_steady && steps_needed > static_cast<double>(options.max_steps))
    throw Error("explicit update",
                "the run would need " + detail::format_number(steps_needed, "%.4g") + " steps of dt = " +
                    detail::format_number(dt, "%g") + " s, more than max_steps = " + std::to_string(options.max_steps) +
                    " (the bed is too stiff for explicit stepping: integrate it implicitly, mode = \"transient\")");
  const long total_steps = static_cast<long>(std::min(steps_needed, static_cast<double>(options.max_steps)));
  // About 2000 samples over a fixed-length run; until steady, a check at least every 1000 steps.
  const long every = options.record_every > 0
                         ? options.record_every
                         : std::clamp(total_steps / 2000, 1L, span.until_steady ? 1000L : total_steps);

  // The update's weights on the operator's couplings: w_rc moves node r towards c, w_cr c towards r.
  const SymmetricCsc& L = sys.matrix();
  const auto& C = sys.capacity_J_per_K();
  const auto& couplings = sys.boundary_couplings();
  std::vector<double> w_rc(L.values.size(), 0.0), w_cr(L.values.size(), 0.0), w_b(couplings.size());
  for_each_free_pair(L, [&](std::size_t k, int r, int c, double H) {
    w_rc[k] = weight(options.form, H / C[r], dt);
    w_cr[k] = weight(options.form, H / C[c], dt);
  });
  for (std::size_t b = 0; b < couplings.size(); ++b)
    w_b[b] = weight(options.form, couplings[b].H_W_per_K / C[static_cast<std::size_t>(couplings[b].free)], dt);
  auto boundary_theta = [&](const BoundaryCoupling& b) { return b.set == NodeRole::hot ? sys.hot_rise_K() : 0.0; };

  const std::size_t n = sys.size();
  std::vector<double> theta(n, span.initial_rise_K), next(n);
  // Energy created by free-free exchanges whose two directions move different energy (C_i w_ij !=
  // C_j w_ji): only the exponential form with unequal capacities has any.
  struct Asymmetry {
    std::size_t i, j;
    double c;  // C_i w_ij - C_j w_ji
  };
  std::vector<Asymmetry> asymmetric;
  for_each_free_pair(L, [&](std::size_t k, int r, int c, double) {
    const double a = C[r] * w_rc[k] - C[c] * w_cr[k];
    if (a != 0.0) asymmetric.push_back({static_cast<std::size_t>(r), static_cast<std::size_t>(c), a});
  });
  // The update's own energy balance, per unit time: the heat it moves out of the hot and cold sets into
  // free nodes, C_f w_fd (theta_d - theta_f) / dt, with the energy its free-free exchanges create (the
  // asymmetric part) booked to the cold side, so that hot + cold is the rate of change of the stored
  // energy, zero at the update's fixed point whatever the capacities.
  auto moved_flows = [&](double t) {
    TimeSample s{t, 0.0, 0.0};
    for (std::size_t b = 0; b < couplings.size(); ++b) {
      const auto f = static_cast<std::size_t>(couplings[b].free);
      const double q = C[f] * w_b[b] * (boundary_theta(couplings[b]) - theta[f]) / dt;
      (couplings[b].set == NodeRole::hot ? s.hot_W : s.cold_W) += q;
    }
    for (const auto& [i, j, c] : asymmetric) s.cold_W += (theta[j] - theta[i]) * c / dt;
    return s;
  };
  double created_J = 0.0, stored0 = 0.0;
  for (std::size_t v = 0; v < n; ++v) stored0 += C[v] * theta[v];

  // The history holds the physical heat flows (the network's H on the current temperatures); the
  // steady test uses the flows the update itself moves, which balance at its own fixed point.
  TimeSeriesRecorder recorder(net, sys, span, out);
  recorder.record(0.0, theta, moved_flows(0.0));
  long step = 0;
  for (; step < total_steps; ++step) {
    const double t = static_cast<double>(step) * dt;
    while (recorder.snapshot_due(t + 0.5 * dt)) recorder.snapshot(t, theta);
    next = theta;
    for_each_free_pair(L, [&](std::size_t k, int r, int c, double) {
      const double drop = theta[c] - theta[r];
      next[r] += w_rc[k] * drop;
      next[c] -= w_cr[k] * drop;
    });
    for (std::size_t b = 0; b < couplings.size(); ++b) {
      const auto f = static_cast<std::size_t>(couplings[b].free);
      next[f] += w_b[b] * (boundary_theta(couplings[b]) - theta[f]);
    }
    // Energy created by this step's free-free exchanges: C_i w_ij (T_j - T_i) + C_j w_ji (T_i - T_j).
    for (const auto& [i, j, c] : asymmetric) created_J += (theta[j] - theta[i]) * c;
    theta.swap(next);
    if ((step + 1) % every == 0) {
      const double t_next = static_cast<double>(step + 1) * dt;
      recorder.record(t_next, theta, moved_flows(t_next));
      if (span.progress) span.progress(t_next);
      if (!std::isfinite(out.history.back().hot_W)) {
        out.status = SolveStatus::failed;
        out.message = "temperatures became non-finite at step " + std::to_string(step + 1);
        return out;
      }
      if (recorder.steady()) {
        out.reached_steady = true;
        ++step;
        break;
      }
    }
  }
  out.steps = step;
  const double t_final = static_cast<double>(step) * dt;
  if (step % every != 0) recorder.record(t_final, theta, moved_flows(t_final));  // the history ends at the final state
  while (recorder.snapshot_due(t_final + 0.5 * dt)) recorder.snapshot(t_final, theta);
  recorder.finish(t_final, theta);
  double stored = 0.0;
  for (std::size_t v = 0; v < n; ++v) stored += C[v] * theta[v];
  report.energy_error =
      std::abs(stored - stored0) > 0.0 ? std::abs(created_J) / std::abs(stored - stored0) : std::abs(created_J);
  if (span.until_steady && !out.reached_steady) {
    out.status = SolveStatus::failed;
    out.message =
        step >= options.max_steps
            ? "no steady state within max_steps = " + std::to_string(options.max_steps) +
                  " steps of dt = " + detail::format_number(dt, "%g") +
                  " s (the bed is too stiff for explicit stepping: use mode = \"transient\")"
            : "did not reach steady state (to steady_tol) by t_end_s = " + detail::format_number(span.t_end_s, "%g") +
                  " s";
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace tpdnet
