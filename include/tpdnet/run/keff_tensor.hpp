// The k_eff tensor of a periodic cell: the mean gradient along x, y and z in turn, and the heat flow across
// each period's face for each, k_ba = Q_b L_a / (A_b dT); its symmetric part's eigenvalues and anisotropy.
#pragma once

#include <array>

#include "tpdnet/bed/materials.hpp"
#include "tpdnet/run/run.hpp"
#include "tpdnet/scene/scene.hpp"

namespace tpdnet {

struct KeffTensor {
  std::array<std::array<double, 3>, 3> k_W_per_mK{};  // [b][a]: flux along b per unit gradient along a
  std::array<double, 3> eigenvalues_W_per_mK{};       // of the symmetric part, ascending
  double anisotropy = 1.0;                            // largest over smallest eigenvalue
  double asymmetry = 0.0;                             // max |k_ab - k_ba| / max |k|: 0 for an exact solve
};

// The heat flows across the period's three faces of a solved periodic run (`run`, gradient along its axis):
// Q_b = the sum over edges of their image shift along b times H times the drop to that image.
std::array<double, 3> periodic_heat_flows_W(const RunResult& run);

// `scene` is periodic; `along_axis` its own run (reused for that axis). Throws tpdnet::Error when a run fails.
KeffTensor periodic_keff_tensor(const Scene& scene, const MaterialLibrary& materials, const RunResult& along_axis);

}  // namespace tpdnet
