// Morton-order renumbering of particles.
#include "network/renumber.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>

#include "tpdnet/base/spatial_index.hpp"

namespace tpdnet {

namespace {
// Spreads the low 21 bits of x so that two zero bits separate each (for 3-D interleaving).
std::uint64_t spread(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}
}  // namespace

std::vector<int> morton_order(const Packing& packing) {
  const std::size_t n = packing.size();
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  if (n < 2) return order;
  Vec3 lo = packing.particles[0].position_m, hi = lo;
  for (const auto& p : packing.particles)
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], p.position_m[d]), hi[d] = std::max(hi[d], p.position_m[d]);
  double extent = 0.0;
  for (int d = 0; d < 3; ++d) extent = std::max(extent, hi[d] - lo[d]);
  const double scale = extent > 0.0 ? 2097151.0 / extent : 0.0;  // 2^21 - 1 cells along the longest axis
  std::vector<std::uint64_t> code(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t c = 0;
    for (int d = 0; d < 3; ++d)
      c |= spread(static_cast<std::uint64_t>((packing.particles[i].position_m[d] - lo[d]) * scale)) << d;
    code[i] = c;
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return code[a] < code[b]; });
  return order;
}

Packing reorder_packing(const Packing& packing, const std::vector<int>& order) {
  Packing out;
  out.material_names = packing.material_names;
  out.box = packing.box;
  out.particles.reserve(order.size());
  for (int i : order) out.particles.push_back(packing.particles[static_cast<std::size_t>(i)]);
  return out;
}

namespace {
// Re-indexes anything with members i, j through `order`, keeping i < j and sorting by (i, j).
template <class Pair>
std::vector<Pair> reorder_pairs(const std::vector<Pair>& pairs, const std::vector<int>& order) {
  std::vector<int> position(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) position[static_cast<std::size_t>(order[k])] = static_cast<int>(k);
  std::vector<Pair> out = pairs;
  for (Pair& c : out) {
    c.i = position[static_cast<std::size_t>(c.i)];
    c.j = position[static_cast<std::size_t>(c.j)];
    if (c.i > c.j) std::swap(c.i, c.j);
  }
  sort_by_pair(
      out, order.size(), [](const Pair& c) { return c.i; }, [](const Pair& c) { return c.j; });
  return out;
}
}  // namespace

std::vector<ContactForce> reorder_contact_forces(const std::vector<ContactForce>& forces,
                                                 const std::vector<int>& order) {
  return reorder_pairs(forces, order);
}

std::vector<Contact> reorder_contacts(const std::vector<Contact>& contacts, const std::vector<int>& order) {
  return reorder_pairs(contacts, order);
}

}  // namespace tpdnet
