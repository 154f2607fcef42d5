// The radical (Laguerre, power) tessellation of a packing, by voro++: each particle's cell and the faces
// it shares with its neighbours (or with the region's walls). For equal spheres it is the Voronoi
// tessellation; for unequal ones the face between i and j lies on their radical plane, still
// perpendicular to the centre line, so a two-point flux k A / d across it is exact for a uniform medium.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "tpdnet/bed/packing.hpp"

namespace tpdnet::tessellation {

struct LaguerreFace {
  int i = 0;  // particle index
  int j = 0;  // the neighbour (i < j), or a wall: -1 .. -6 the box's faces, -7 the cylinder
  double area_m2 = 0.0;
  // From i's centre to the face plane along the centre line (towards j's image for periodic axes).
  double distance_i_m = 0.0;
  double centre_distance_m = 0.0;  // |c_j - c_i| by the minimum image (0 for a wall)
  Vec3 normal{0.0, 0.0, 0.0};      // unit, out of i's cell
  Vec3 foot_m{0.0, 0.0, 0.0};      // where i's centre line meets the face (in the frame of the polygon)
  std::vector<Vec3> polygon_m;     // the face's vertices in order, around the normal
};

struct LaguerreTessellation {
  std::vector<double> volume_m3;  // per particle (0 where no cell was made: a particle outside the region)
  std::vector<LaguerreFace> faces;
  std::size_t cells = 0;
};

// The region: the box (its faces are walls, or periodic along the packing's periodic axes: then the
// box is the periodic cell) and optionally a cylinder wall about `axis` through `axis_point_m`.
struct Region {
  Box box;
  std::array<bool, 3> periodic{false, false, false};
  double cylinder_radius_m = 0.0;  // > 0: a cylinder wall
  int axis = 2;
  Vec3 axis_point_m{0.0, 0.0, 0.0};
};

// Throws tpdnet::Error when the region is empty or a particle lies outside it.
LaguerreTessellation laguerre_tessellation(const Packing& packing, const Region& region);

}  // namespace tpdnet::tessellation
