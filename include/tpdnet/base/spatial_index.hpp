// The one spatial index of the project: a hashed uniform cell grid over points (contacts, near pairs,
// the DEM's neighbour list, the generators' placement). Pairs or neighbours closer than the cell edge in
// O(N) time and memory whatever the bed's extent (only occupied cells are stored, so a sparse or
// far-flung bed costs no more than a dense one), with optional periodic axes (minimum image).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace tpdnet {

using Point3 = std::array<double, 3>;

// A box periodic along some axes: positions along a periodic axis are taken modulo its length, and
// displacements by the minimum image.
struct PeriodicBox {
  std::array<bool, 3> periodic{false, false, false};
  Point3 lo_m{0.0, 0.0, 0.0};
  Point3 length_m{0.0, 0.0, 0.0};  // of the periodic axes (> 0)
  bool any() const { return periodic[0] || periodic[1] || periodic[2]; }
  // b - a, by the minimum image along the periodic axes. Inline: the contact and near-pair searches call
  // it for every candidate pair.
  Point3 displacement(const Point3& a, const Point3& b) const {
    Point3 d{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    for (int k = 0; k < 3; ++k)
      if (periodic[k]) d[k] -= length_m[k] * std::nearbyint(d[k] / length_m[k]);
    return d;
  }
  // p moved into [lo, lo + L) along the periodic axes.
  void wrap(Point3& p) const {
    for (int k = 0; k < 3; ++k) {
      if (!periodic[k]) continue;
      double x = p[k] - lo_m[k];
      x -= length_m[k] * std::floor(x / length_m[k]);
      if (x >= length_m[k]) x = 0.0;  // -tiny rounds up to L
      p[k] = lo_m[k] + x;
    }
  }
};

class CellGrid {
 public:
  // Bins `points` into cubes of edge `cell_m` (> 0). Throws tpdnet::Error when the points span more
  // than 2^40 cells along an axis (double-precision positions cannot resolve a contact at that range)
  // or when a periodic axis is shorter than two cell edges (the minimum image would be ambiguous).
  CellGrid(const std::vector<Point3>& points, double cell_m, const PeriodicBox& box = {});
  // An empty grid to fill by insert(): cells of edge `cell_m` anchored at `origin_m` (no periodic axes).
  CellGrid(double cell_m, const Point3& origin_m);

  // Calls f(i, j) once for every pair i != j in the same or adjacent cells (a superset of the pairs
  // closer than the cell edge), i < j. The order is deterministic. Built from points only.
  template <class F>
  void for_each_candidate_pair(F&& f) const {
    for (std::size_t c = 0; c < cells_.size(); ++c) {
      const Cell& home = cells_[c];
      for (std::uint32_t a = home.begin; a < home.end; ++a)
        for (std::uint32_t b = a + 1; b < home.end; ++b) emit(order_[a], order_[b], f);
      for (const auto& offset : forward_offsets_) {
        const std::int64_t other = neighbour(home.key, offset);
        if (other < 0) continue;
        const Cell& nb = cells_[static_cast<std::size_t>(other)];
        for (std::uint32_t a = home.begin; a < home.end; ++a)
          for (std::uint32_t b = nb.begin; b < nb.end; ++b) emit(order_[a], order_[b], f);
      }
    }
  }

  // Calls f(j) for every point j in the cell of `p` or an adjacent one (a superset of the points closer
  // than the cell edge).
  template <class F>
  void for_each_candidate_near(const Point3& p, F&& f) const {
    const Key home = key_of(p);
    for (const auto& offset : all_offsets_) {
      const std::int64_t c = find(shifted(home, offset));
      if (c < 0) continue;
      const Cell& cell = cells_[static_cast<std::size_t>(c)];
      for (std::uint32_t a = cell.begin; a < cell.end; ++a) f(order_[a]);
      for (int j = cells_[static_cast<std::size_t>(c)].head; j >= 0; j = next_[static_cast<std::size_t>(j)]) f(j);
    }
  }
  // Adds point number size() at p (to a grid made by the insert constructor).
  void insert(const Point3& p);

  std::size_t occupied_cells() const { return cells_.size(); }

 private:
  using Key = std::array<std::int64_t, 3>;
  struct Cell {
    Key key{};
    std::uint32_t begin = 0, end = 0;  // range in order_ (built from points)
    int head = -1;                     // first point of the cell's chain in next_ (filled by insert)
  };

  template <class F>
  static void emit(int i, int j, F& f) {
    if (i < j)
      f(i, j);
    else
      f(j, i);
  }
  Key key_of(const Point3& p) const;
  Key shifted(const Key& k, const Key& offset) const;  // wraps along periodic axes
  static std::uint64_t hash(const Key& k);
  std::int64_t find(const Key& k) const;  // index into cells_, or -1
  // The occupied cell at k + offset, or -1. Inline for a dense grid without wrapping axes (the common
  // case: a walled bed), where it is a bounds test and one table read.
  std::int64_t neighbour(const Key& k, const Key& offset) const {
    if (!direct_) return find(shifted(k, offset));
    const Key s{k[0] + offset[0], k[1] + offset[1], k[2] + offset[2]};
    for (int d = 0; d < 3; ++d)
      if (s[d] < 0 || s[d] >= dims_[d]) return -1;
    return table_[static_cast<std::size_t>(flat(s))];
  }
  void build_hash_table();
  std::int64_t flat(const Key& k) const { return (k[2] * dims_[1] + k[1]) * dims_[0] + k[0]; }

  Point3 width_m_{};  // cell edge per axis (a periodic axis: its length / dims_)
  Point3 origin_m_{};
  std::array<bool, 3> periodic_{false, false, false};
  std::array<bool, 3> wrap_{false, false, false};  // periodic axis of at least 3 cells: keys wrap around
  std::vector<Key> forward_offsets_;               // one of each pair {d, -d} of adjacent-cell offsets
  std::vector<Key> all_offsets_;                   // every adjacent-cell offset, 0 included
  std::vector<int> order_;                         // point indices sorted by cell (built from points)
  std::vector<int> next_;                          // per inserted point: the next point of its cell, or -1
  std::vector<Cell> cells_;                        // occupied cells
  std::vector<std::int64_t> table_;                // cell index or -1: direct (dense) or open-addressing hash table
  std::uint64_t mask_ = 0;
  bool dense_ = false;   // the occupied cells' bounding grid is small: index it directly
  bool direct_ = false;  // dense_ and no axis wraps: neighbour() needs no call
  Key dims_{};
};

// Sorts items by (first(item), second(item)) with first in [0, n): a counting sort on the first index,
// then each row's few entries. The pair lists' order (contacts, near pairs, the DEM's neighbours).
template <class T, class First, class Second>
void sort_by_pair(std::vector<T>& items, std::size_t n, First first, Second second) {
  std::vector<std::uint32_t> row(n + 1, 0);
  for (const T& t : items) ++row[static_cast<std::size_t>(first(t)) + 1];
  for (std::size_t i = 0; i < n; ++i) row[i + 1] += row[i];
  std::vector<T> sorted(items.size());
  {
    std::vector<std::uint32_t> fill(row.begin(), row.end() - 1);
    for (const T& t : items) sorted[fill[static_cast<std::size_t>(first(t))]++] = t;
  }
  for (std::size_t i = 0; i < n; ++i)
    std::sort(sorted.begin() + row[i], sorted.begin() + row[i + 1],
              [&](const T& a, const T& b) { return second(a) < second(b); });
  items.swap(sorted);
}

}  // namespace tpdnet
