// Hashed cell grid: sort points by integer cell coordinates, store each occupied cell once, find
// neighbours directly (a dense bed) or by open addressing; periodic axes wrap the cell coordinates.
#include "tpdnet/base/spatial_index.hpp"

#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "base/format.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet {

namespace {
constexpr double max_cells_per_axis = 1099511627776.0;  // 2^40
std::string num(double x) { return detail::format_number(x, "%g"); }
}  // namespace

CellGrid::CellGrid(const std::vector<Point3>& points, double cell_m, const PeriodicBox& box) {
  const std::size_t n = points.size();
  if (!(cell_m > 0.0) || !std::isfinite(cell_m))
    throw Error("spatial index", "the cell edge must be positive and finite, got " + num(cell_m));
  if (n > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw Error("spatial index", "more than 2^31 points");
  width_m_.fill(cell_m);
  Point3 lo{0.0, 0.0, 0.0}, hi{0.0, 0.0, 0.0};
  if (n > 0) lo = hi = points[0];
  for (const auto& p : points)
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
  for (int d = 0; d < 3; ++d) {
    if (box.periodic[d]) {
      const double L = box.length_m[d];
      if (!(L >= 2.0 * cell_m) || !std::isfinite(L))
        throw Error("spatial index", "the periodic length " + num(L) + " m along " +
                                         std::string(1, static_cast<char>('x' + d)) +
                                         " is less than twice the search distance " + num(cell_m) +
                                         " m: the minimum image would be ambiguous");
      const auto cells = static_cast<std::int64_t>(std::floor(L / cell_m));
      dims_[d] = cells >= 3 ? cells : 1;  // fewer than 3 cells around: one cell, every pair a candidate
      width_m_[d] = L / static_cast<double>(dims_[d]);
      wrap_[d] = dims_[d] >= 3;
      periodic_[d] = true;
      origin_m_[d] = box.lo_m[d];
    } else {
      if (!((hi[d] - lo[d]) / cell_m < max_cells_per_axis))
        throw Error("spatial index", "the points span " + num(hi[d] - lo[d]) + " m along " +
                                         std::string(1, static_cast<char>('x' + d)) +
                                         ", more than 2^40 search distances (" + num(cell_m) +
                                         " m): double-precision positions cannot resolve contacts over that range");
      origin_m_[d] = lo[d];
    }
  }
  for (std::int64_t dz = -1; dz <= 1; ++dz)
    for (std::int64_t dy = -1; dy <= 1; ++dy)
      for (std::int64_t dx = -1; dx <= 1; ++dx) {
        const Key o{dx, dy, dz};
        bool collapsed = false;  // an offset along a periodic axis of one cell would revisit the same cell
        for (int d = 0; d < 3; ++d) collapsed = collapsed || (periodic_[d] && !wrap_[d] && o[d] != 0);
        if (collapsed) continue;
        all_offsets_.push_back(o);
        // lexicographically positive offsets: one of each pair {d, -d}
        if (dz > 0 || (dz == 0 && (dy > 0 || (dy == 0 && dx > 0)))) forward_offsets_.push_back(o);
      }
  if (n == 0) return;
  std::vector<Key> key(n);
  for (std::size_t i = 0; i < n; ++i) key[i] = key_of(points[i]);
  // A dense bed (the keys' bounding grid is small) is ordered by a counting sort over that grid and gets
  // a direct table (no hashing); a sparse one is sorted by key and gets the hash table. Both orders are
  // by (z, y, x) cell, then point index.
  for (const Key& k : key)
    for (int d = 0; d < 3; ++d)
      if (!periodic_[d]) dims_[d] = std::max(dims_[d], k[d] + 1);
  double total = 1.0;
  for (int d = 0; d < 3; ++d) total *= static_cast<double>(dims_[d]);
  dense_ = total <= 4.0 * static_cast<double>(n) + 64.0;
  order_.resize(n);
  if (dense_) {
    std::vector<std::uint32_t> start(static_cast<std::size_t>(total) + 1, 0);
    for (const Key& k : key) ++start[static_cast<std::size_t>(flat(k)) + 1];
    for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    for (std::size_t i = 0; i < n; ++i) order_[start[static_cast<std::size_t>(flat(key[i]))]++] = static_cast<int>(i);
  } else {
    std::iota(order_.begin(), order_.end(), 0);
    std::sort(order_.begin(), order_.end(), [&](int a, int b) {
      const Key& ka = key[static_cast<std::size_t>(a)];
      const Key& kb = key[static_cast<std::size_t>(b)];
      return ka[2] != kb[2] ? ka[2] < kb[2] : ka[1] != kb[1] ? ka[1] < kb[1] : ka[0] != kb[0] ? ka[0] < kb[0] : a < b;
    });
  }
  for (std::uint32_t k = 0; k < n; ++k) {
    const Key& kk = key[static_cast<std::size_t>(order_[k])];
    if (cells_.empty() || cells_.back().key != kk) cells_.push_back({kk, k, k, -1});
    cells_.back().end = k + 1;
  }
  if (dense_) {
    direct_ = !wrap_[0] && !wrap_[1] && !wrap_[2];
    table_.assign(static_cast<std::size_t>(total), -1);
    for (std::size_t c = 0; c < cells_.size(); ++c)
      table_[static_cast<std::size_t>(flat(cells_[c].key))] = static_cast<std::int64_t>(c);
    return;
  }
  build_hash_table();
}

CellGrid::CellGrid(double cell_m, const Point3& origin_m) : CellGrid(std::vector<Point3>{}, cell_m) {
  origin_m_ = origin_m;
  build_hash_table();
}

void CellGrid::build_hash_table() {
  std::uint64_t size = 16;
  while (size < 2 * cells_.size()) size <<= 1;
  mask_ = size - 1;
  table_.assign(size, -1);
  for (std::size_t c = 0; c < cells_.size(); ++c) {
    std::uint64_t h = hash(cells_[c].key) & mask_;
    while (table_[h] >= 0) h = (h + 1) & mask_;
    table_[h] = static_cast<std::int64_t>(c);
  }
}

void CellGrid::insert(const Point3& p) {
  if (!order_.empty()) throw InternalError("spatial index", "insert() into a grid built from points");
  for (int d = 0; d < 3; ++d)
    if (!std::isfinite(p[d]) || !(std::abs(p[d] - origin_m_[d]) / width_m_[d] < max_cells_per_axis))
      throw Error("spatial index", "an inserted point lies beyond 2^40 cells of the origin");
  const Key k = key_of(p);
  std::int64_t c = find(k);
  if (c < 0) {
    c = static_cast<std::int64_t>(cells_.size());
    cells_.push_back({k, 0, 0, -1});
    if (2 * cells_.size() > table_.size()) {
      build_hash_table();
    } else {
      std::uint64_t h = hash(k) & mask_;
      while (table_[h] >= 0) h = (h + 1) & mask_;
      table_[h] = c;
    }
  }
  Cell& cell = cells_[static_cast<std::size_t>(c)];
  next_.push_back(cell.head);
  cell.head = static_cast<int>(next_.size()) - 1;
}

CellGrid::Key CellGrid::key_of(const Point3& p) const {
  Key k{};
  for (int d = 0; d < 3; ++d) {
    const auto c = static_cast<std::int64_t>(std::floor((p[d] - origin_m_[d]) / width_m_[d]));
    if (!periodic_[d])
      k[d] = c;
    else if (wrap_[d])
      k[d] = ((c % dims_[d]) + dims_[d]) % dims_[d];
    else
      k[d] = 0;  // a periodic axis of one cell
  }
  return k;
}

CellGrid::Key CellGrid::shifted(const Key& k, const Key& offset) const {
  Key s{k[0] + offset[0], k[1] + offset[1], k[2] + offset[2]};
  for (int d = 0; d < 3; ++d)
    if (wrap_[d]) s[d] = (s[d] + dims_[d]) % dims_[d];
  return s;
}

std::uint64_t CellGrid::hash(const Key& k) {
  std::uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (std::int64_t x : k) {
    h ^= static_cast<std::uint64_t>(x) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h *= 0xbf58476d1ce4e5b9ULL;
  }
  return h ^ (h >> 31);
}

std::int64_t CellGrid::find(const Key& k) const {
  if (dense_) {
    for (int d = 0; d < 3; ++d)
      if (k[d] < 0 || k[d] >= dims_[d]) return -1;
    return table_[static_cast<std::size_t>(flat(k))];
  }
  std::uint64_t h = hash(k) & mask_;
  while (true) {
    const std::int64_t c = table_[h];
    if (c < 0) return -1;
    if (cells_[static_cast<std::size_t>(c)].key == k) return c;
    h = (h + 1) & mask_;
  }
}

}  // namespace tpdnet
