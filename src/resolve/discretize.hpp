// Private: the resolved solve's grid and its face conductances. Each face's conductance comes from the
// phases inside the box between the two cell centres, sampled on lines along the face normal: the
// harmonic mean along each line (series), the arithmetic mean over the lines (parallel). A face inside
// one phase gets that phase's k exactly, so a uniform medium is reproduced to round-off.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "tpdnet/resolve/geometry.hpp"

namespace tpdnet::resolve {

// A rectilinear grid: cell i along axis d spans [nodes_m[d][i], nodes_m[d][i + 1]].
struct Grid {
  std::array<std::vector<double>, 3> nodes_m;
  std::array<int, 3> cells{0, 0, 0};
  std::size_t size() const { return static_cast<std::size_t>(cells[0]) * cells[1] * cells[2]; }
  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(cells[0]) * (j + static_cast<std::size_t>(cells[1]) * k);
  }
  double width(int d, int i) const { return nodes_m[d][i + 1] - nodes_m[d][i]; }
  double mid(int d, int i) const { return 0.5 * (nodes_m[d][i] + nodes_m[d][i + 1]); }
  Vec3 centre(int i, int j, int k) const { return {mid(0, i), mid(1, j), mid(2, k)}; }
  double min_width() const;
  double max_width() const;
  bool uniform = true;  // every axis's cells of one width
};

// Where and how a grid is refined about the planes through contacts and narrow gaps (unit cells, whose
// gaps lie on few planes): spacing h(x) = min(h, h / grading + growth * distance to the nearest focus).
struct Grading {
  std::array<std::vector<double>, 3> foci_m;  // per axis
  double grading = 1.0;                       // coarse over fine spacing (1: uniform)
  double growth = 0.15;                       // at the finest level; coarser levels scale h(x) as a whole
};

// The domain cut into cells of about mean_diameter / cells_per_diameter (a whole number of cells along
// each edge, so the domain's faces are cell faces; a multiple of 8 for a periodic cell), graded about
// `grading`'s foci. `scale` >= 1 coarsens
// the finest level's spacing function as a whole (the levels of one Richardson family).
Grid make_grid(const Geometry& geometry, double cells_per_diameter, const Grading& grading = {}, double scale = 1.0);

struct Discretization {
  // Conductance (W/K) of the face between cell c and its -x, -y, -z neighbour; 0 on the grid's low faces
  // (FixedBy::periodic: there the neighbour is the last cell along the axis, one period lower) and where
  // either cell lies outside the bed's region.
  std::vector<double> west, south, down;
  // FixedBy::planes: conductance between each cell of the first (last) layer along the axis and the low
  // (high) face of the domain, numbered as the cells of that layer (axis + 1 fastest, then axis + 2).
  std::vector<double> low_plane, high_plane;
  std::vector<std::int8_t> fixed;       // per cell: +1 hot, -1 cold, 0 free (FixedBy::spheres)
  std::vector<std::int32_t> sphere_at;  // per cell: the sphere holding its centre, -1 in the fluid
  std::vector<std::uint8_t> active;     // per cell: inside the bed's region
  long long sampled_faces = 0;          // faces whose box held more than one phase
};

// A pair whose disc about the line of centres a link carries: the faces' films exclude radius_m (sphere_i <
// sphere_j, sorted).
struct LinkedDisc {
  std::int32_t sphere_i = 0, sphere_j = 0;
  double radius_m = 0.0;
  bool operator<(const LinkedDisc& o) const {
    return sphere_i != o.sphere_i ? sphere_i < o.sphere_i : sphere_j < o.sphere_j;
  }
};

// The radius of the pair's disc its link carries (0: none).
double linked_disc_radius_m(const std::vector<LinkedDisc>& discs, std::int32_t a, std::int32_t b);

// `samples` points per axis and face box (>= 1). face_films: a face whose centre line runs from one sphere
// across a gas gap into another takes the film integrated over the face (resolve/film_face), not the centre
// line's alone; each film leaves its pair's linked disc (`discs`, resolve/neck_link) to the link.
Discretization discretize(const Geometry& geometry, const Grid& grid, int samples, bool face_films = true,
                          const std::vector<LinkedDisc>& discs = {});

// Cells a face's layer holds: the layer of cells normal to `axis` (its two other axes in order).
inline std::size_t layer_size(const Grid& grid, int axis) {
  std::size_t n = 1;
  for (int d = 0; d < 3; ++d)
    if (d != axis) n *= static_cast<std::size_t>(grid.cells[d]);
  return n;
}

}  // namespace tpdnet::resolve
