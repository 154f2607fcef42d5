// The explicit TPD update (the reference mode, to cross-check the seed), on the same network:
//   exponential (seed eq. 5): T_i += sum_j (T_j - T_i) (1 - exp(-H_ij dt / C_i)),
//   linear (forward Euler, pairwise symmetric): T_i += sum_j (T_j - T_i) H_ij dt / C_i.
// Either is a convex combination, hence bounded, while sum_j w_ij <= 1 at every free node: that is the
// stability bound computed here, and a larger dt is refused.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "tpdnet/bed/network.hpp"
#include "tpdnet/solvers/transient.hpp"

namespace tpdnet {

enum class ExplicitForm { exponential, linear };
ExplicitForm explicit_form_from_string(std::string_view name);  // exponential | linear
std::string to_string(ExplicitForm form);

// The largest dt with sum_j w_ij(dt) <= 1 at every free node (infinite when no node constrains it).
double explicit_stable_dt_s(const Network& network, ExplicitForm form);

struct ExplicitOptions {
  ExplicitForm form = ExplicitForm::exponential;
  std::optional<double> dt_s;  // absent: safety * bound
  double safety = 0.9;
  long max_steps = default_max_steps;  // refuse up front when the run would need more
  long record_every = 0;               // 0: about 2000 samples over the run
};

struct ExplicitReport {
  double dt_s = 0.0;
  double dt_bound_s = 0.0;
  // Net energy the update created in free-free exchanges, over the energy stored in the free nodes at
  // the end (0 for the linear form and, to rounding, for equal capacities).
  double energy_error = 0.0;
};

// Throws tpdnet::Error when the requested dt exceeds the bound (the message gives the bound) or the
// run would exceed max_steps. Heat flows in the history are those the update itself moves.
TransientResult integrate_explicit(const Network& network, const TimeSpan& span, const ExplicitOptions& options,
                                   ExplicitReport& report);

}  // namespace tpdnet
