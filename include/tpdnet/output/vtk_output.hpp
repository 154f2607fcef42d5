// The bed as a VTK UnstructuredGrid (ASCII .vtu) for ParaView: particles as vertices with their
// temperature, and optionally the network's edges as lines with their conductances and heat flows.
#pragma once

#include <filesystem>
#include <vector>

#include "tpdnet/run/run.hpp"

namespace tpdnet {

// Point data: temperature_K (cold_K + rise_K), radius_m, role (0 free, 1 hot, 2 cold), particle (the
// input row). With `with_edges` the cells are one vertex per particle, then one line per network edge;
// cell data: kind (0 particle, 1 edge), H_W_per_K and its contact, gas and liquid parts, and heat_W, the
// heat the edge carries, |H (T_i - T_j)| (particle cells carry 0 in the edge arrays). Written atomically.
void write_vtu(const RunResult& result, const std::vector<double>& rise_K, const std::filesystem::path& path,
               bool with_edges = false);

}  // namespace tpdnet
