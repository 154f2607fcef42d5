// A hashed uniform cell grid over points: every pair closer than the cell edge, in O(N) time and
// memory whatever the bed's extent (only occupied cells are stored, so a sparse or far-flung bed
// costs no more than a dense one).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace tpdnet {

class CellGrid {
 public:
  // Bins `points` into cubes of edge `cell_m` (> 0). Throws tpdnet::Error when the points span more
  // than 2^40 cells along an axis: double-precision positions cannot resolve a contact at that range.
  CellGrid(const std::vector<std::array<double, 3>>& points, double cell_m);

  // Calls f(i, j) once for every pair i != j in the same or adjacent cells (a superset of the pairs
  // closer than the cell edge), i < j. The order is deterministic.
  template <class F>
  void for_each_candidate_pair(F&& f) const {
    for (std::size_t c = 0; c < cells_.size(); ++c) {
      const Cell& home = cells_[c];
      for (std::uint32_t a = home.begin; a < home.end; ++a)
        for (std::uint32_t b = a + 1; b < home.end; ++b) emit(order_[a], order_[b], f);
      for (const auto& offset : forward_offsets()) {
        const std::int64_t other = find({home.key[0] + offset[0], home.key[1] + offset[1], home.key[2] + offset[2]});
        if (other < 0) continue;
        const Cell& nb = cells_[static_cast<std::size_t>(other)];
        for (std::uint32_t a = home.begin; a < home.end; ++a)
          for (std::uint32_t b = nb.begin; b < nb.end; ++b) emit(order_[a], order_[b], f);
      }
    }
  }

  std::size_t occupied_cells() const { return cells_.size(); }

 private:
  using Key = std::array<std::int64_t, 3>;
  struct Cell {
    Key key{};
    std::uint32_t begin = 0, end = 0;  // range in order_
  };

  template <class F>
  static void emit(int i, int j, F& f) {
    if (i < j) f(i, j);
    else f(j, i);
  }
  // The 13 neighbour offsets that visit every adjacent pair of cells once.
  static const std::array<Key, 13>& forward_offsets();
  static std::uint64_t hash(const Key& k);
  std::int64_t find(const Key& k) const;  // index into cells_, or -1

  std::vector<int> order_;               // point indices sorted by cell
  std::vector<Cell> cells_;              // occupied cells
  std::vector<std::int64_t> table_;      // cell index or -1: direct (dense) or open-addressing hash table
  std::uint64_t mask_ = 0;
  bool dense_ = false;                   // the occupied cells' bounding grid is small: index it directly
  Key dims_{};
  std::int64_t flat(const Key& k) const { return (k[2] * dims_[1] + k[1]) * dims_[0] + k[0]; }
};

}  // namespace tpdnet
