// Private: the DEM's Verlet neighbour list (pairs within r_i + r_j + skin), found by the spatial index, with
// each pair's tangential spring carried over from the previous list and a per-particle incidence index.
#pragma once

#include <utility>
#include <vector>

#include "tpdnet/base/spatial_index.hpp"
#include "tpdnet/bed/packing.hpp"

namespace tpdnet::dem {

struct NeighbourList {
  std::vector<std::pair<int, int>> pairs;       // i < j, sorted
  std::vector<Vec3> shear_m;                    // tangential spring of each pair (zero when new)
  std::vector<int> offsets;                     // particle i's incidences: [offsets[i], offsets[i + 1])
  std::vector<std::pair<int, bool>> incidence;  // (pair index, i is the pair's first particle)
};

// `box`: periodic axes, whose pairs are found and measured by the minimum image.
NeighbourList rebuild_neighbour_list(const NeighbourList& previous, const std::vector<Vec3>& position_m,
                                     const std::vector<double>& radius_m, double skin_m, const PeriodicBox& box = {});

}  // namespace tpdnet::dem
