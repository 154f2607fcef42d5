// Private: a starting guess for CG from earlier solutions: the x in span{earlier} that minimises the
// A-norm of the error, x = Q (Q^T A Q)^-1 Q^T b (Q orthonormal). Sweeps use it between neighbouring points.
#pragma once

#include <vector>

#include "tpdnet/solvers/sparse_spd_solver.hpp"

namespace tpdnet {

// Near-dependent vectors are dropped; no vectors give the zero vector, a Gram matrix that is not
// numerically positive definite the last of `earlier`. Every vector of `earlier` must have b's size.
std::vector<double> galerkin_guess(const SymmetricCsc& a, const std::vector<double>& b,
                                   const std::vector<std::vector<double>>& earlier);

}  // namespace tpdnet
