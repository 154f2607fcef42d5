// The integrators' shared recorder and steady test.
#include "solvers/time_series.hpp"

#include <algorithm>
#include <cmath>

namespace tpdnet {

bool heat_flows_steady(const std::vector<TimeSample>& h, double tol) {
  if (h.size() < 3) return false;
  const TimeSample& last = h.back();
  if (!(std::abs(last.hot_W) > 0.0)) return false;
  if (std::abs(last.hot_W + last.cold_W) > tol * std::abs(last.hot_W)) return false;
  // Q_cold must also have stopped changing: compare with the sample at 90% of the elapsed time.
  const double t_ref = 0.9 * last.t_s;
  auto it = std::lower_bound(h.begin(), h.end(), t_ref, [](const TimeSample& s, double t) { return s.t_s < t; });
  if (it == h.end() || it == h.end() - 1) return false;
  return std::abs(last.cold_W - it->cold_W) <= tol * std::abs(last.cold_W);
}

TimeSeriesRecorder::TimeSeriesRecorder(const Network& network, const FreeSystem& system, const TimeSpan& span,
                                       TransientResult& out)
    : network_(network), system_(system), span_(span), out_(out) {}

void TimeSeriesRecorder::record(double t_s, const std::vector<double>& theta_free,
                                const std::optional<TimeSample>& steady_flows) {
  const std::vector<double> full = system_.expand(network_, theta_free);
  const BoundaryHeatFlows f = boundary_heat_flows(network_, full);
  out_.history.push_back({t_s, f.hot_W, f.cold_W});
  std::vector<double> probes;
  probes.reserve(span_.probe_nodes.size());
  for (int v : span_.probe_nodes) probes.push_back(full[static_cast<std::size_t>(v)]);
  out_.probe_rise_K.push_back(std::move(probes));
  if (steady_flows) steady_series_.push_back(*steady_flows);
}

std::optional<double> TimeSeriesRecorder::snapshot_due(double t_limit_s) const {
  if (next_snapshot_ < span_.output_times_s.size() && span_.output_times_s[next_snapshot_] <= t_limit_s)
    return span_.output_times_s[next_snapshot_];
  return std::nullopt;
}

void TimeSeriesRecorder::snapshot(double t_s, const std::vector<double>& theta_free) {
  out_.snapshot_times_s.push_back(t_s);
  out_.snapshots.push_back(system_.expand(network_, theta_free));
  ++next_snapshot_;
}

bool TimeSeriesRecorder::steady() const {
  return span_.until_steady &&
         heat_flows_steady(steady_series_.empty() ? out_.history : steady_series_, span_.steady_tol);
}

void TimeSeriesRecorder::finish(double t_s, const std::vector<double>& theta_free) {
  out_.t_final_s = t_s;
  out_.final_rise_K = system_.expand(network_, theta_free);
}

}  // namespace tpdnet
