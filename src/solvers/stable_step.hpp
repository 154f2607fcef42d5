// Private: the explicit update's stability bound on the free-node operator (the explicit update checks
// its step against it; CVODE takes its first step from the linear form's bound).
#pragma once

#include "solvers/free_system.hpp"
#include "tpdnet/solvers/explicit.hpp"

namespace tpdnet {

double explicit_stable_dt_s(const FreeSystem& system, ExplicitForm form);

}  // namespace tpdnet
