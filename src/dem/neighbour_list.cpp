// The DEM's Verlet neighbour list from the spatial index (cell edge = largest diameter + skin).
#include "dem/neighbour_list.hpp"

#include <algorithm>
#include <cmath>

#include "tpdnet/base/error.hpp"
#include "tpdnet/base/spatial_index.hpp"

namespace tpdnet::dem {

NeighbourList rebuild_neighbour_list(const NeighbourList& previous, const std::vector<Vec3>& position_m,
                                     const std::vector<double>& radius_m, double skin_m, const PeriodicBox& box) {
  const std::size_t n = position_m.size();
  double r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d)
      if (!std::isfinite(position_m[i][d]))
        throw Error("DEM particle " + std::to_string(i), "position is no longer finite (the dynamics blew up)");
    r_max = std::max(r_max, radius_m[i]);
  }
  NeighbourList out;
  const CellGrid grid(position_m, 2.0 * r_max + skin_m, box);
  grid.for_each_candidate_pair([&](int i, int j) {
    const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
    const double reach = radius_m[a] + radius_m[b] + skin_m;
    const Vec3 between = box.displacement(position_m[a], position_m[b]);
    double d2 = 0.0;
    for (int d = 0; d < 3; ++d) d2 += between[d] * between[d];
    if (d2 <= reach * reach) out.pairs.emplace_back(i, j);
  });
  sort_by_pair(
      out.pairs, n, [](const auto& p) { return p.first; }, [](const auto& p) { return p.second; });

  // Carry the tangential springs over (both lists are sorted).
  out.shear_m.assign(out.pairs.size(), {0.0, 0.0, 0.0});
  for (std::size_t a = 0, b = 0; a < out.pairs.size() && b < previous.pairs.size();) {
    if (out.pairs[a] == previous.pairs[b])
      out.shear_m[a++] = previous.shear_m[b++];
    else if (out.pairs[a] < previous.pairs[b])
      ++a;
    else
      ++b;
  }

  out.offsets.assign(n + 1, 0);
  for (const auto& [i, j] : out.pairs) ++out.offsets[i + 1], ++out.offsets[j + 1];
  for (std::size_t i = 0; i < n; ++i) out.offsets[i + 1] += out.offsets[i];
  out.incidence.resize(static_cast<std::size_t>(out.offsets[n]));
  std::vector<int> fill(out.offsets.begin(), out.offsets.end() - 1);
  for (std::size_t k = 0; k < out.pairs.size(); ++k) {
    const auto [i, j] = out.pairs[k];
    out.incidence[fill[i]++] = {static_cast<int>(k), true};
    out.incidence[fill[j]++] = {static_cast<int>(k), false};
  }
  return out;
}

}  // namespace tpdnet::dem
