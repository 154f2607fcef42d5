// Private: what every integrator records while it steps (heat-flow history, probes, snapshots, the
// final state) and its until-steady test, in one place, on the free-node operator's unknowns.
#pragma once

#include <optional>
#include <vector>

#include "solvers/free_system.hpp"
#include "tpdnet/bed/network.hpp"
#include "tpdnet/solvers/transient.hpp"

namespace tpdnet {

class TimeSeriesRecorder {
 public:
  // Writes into `out`, which must outlive the recorder.
  TimeSeriesRecorder(const Network& network, const FreeSystem& system, const TimeSpan& span, TransientResult& out);

  // Appends a history sample (the network's heat flows on theta) and the probes at time t. The
  // steady test runs on these flows, or on `steady_flows` when an integrator has its own (the
  // explicit update's fixed point balances the flows it moves, not the network's).
  void record(double t_s, const std::vector<double>& theta_free, const std::optional<TimeSample>& steady_flows = {});
  // The next requested snapshot time at or before t_limit_s, if any; snapshot() takes it.
  std::optional<double> snapshot_due(double t_limit_s) const;
  void snapshot(double t_s, const std::vector<double>& theta_free);
  // True when until_steady is asked for and the recorded flows pass heat_flows_steady.
  bool steady() const;
  // The final state (per network node) and time.
  void finish(double t_s, const std::vector<double>& theta_free);

 private:
  const Network& network_;
  const FreeSystem& system_;
  const TimeSpan& span_;
  TransientResult& out_;
  std::size_t next_snapshot_ = 0;
  std::vector<TimeSample> steady_series_;  // when an integrator gives its own steady-test flows
};

}  // namespace tpdnet
