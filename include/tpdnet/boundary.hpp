// Thermal boundary conditions: which particles are held hot, which cold (Dirichlet), the rest insulated.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "tpdnet/network.hpp"
#include "tpdnet/packing.hpp"

namespace tpdnet {

enum class BoundaryKind {
  slab,     // heat flows along +axis: the lowest layer of centres is hot, the highest cold
  coaxial,  // hot core r < R1_m about the axis, cold shell r > R2_m
};
BoundaryKind boundary_kind_from_string(std::string_view name);
std::string to_string(BoundaryKind kind);
int axis_from_string(std::string_view name);  // "x" | "y" | "z" -> 0, 1, 2

struct BoundarySpec {
  BoundaryKind kind = BoundaryKind::slab;
  int axis = 2;           // 0, 1, 2 for x, y, z
  double hot_K = 310.0;   // temperature of the hot set
  double cold_K = 300.0;  // temperature of the cold set
  // slab: centres within this distance of the lowest (highest) centre along the axis form the hot (cold)
  // layer; <= 0 means half the mean particle radius.
  double layer_tolerance_m = 0.0;
  // coaxial: radii about the axis, which passes through the centre of the bed's bounding box.
  double R1_m = 0.0;
  double R2_m = 0.0;
};

struct BoundaryAssignment {
  std::vector<NodeRole> role;        // per particle
  double layer_tolerance_m = 0.0;    // the tolerance used (slab)
  Vec3 axis_point_m{0.0, 0.0, 0.0};  // a point on the axis (coaxial)
  std::size_t hot_count = 0;
  std::size_t cold_count = 0;
};

// Throws tpdnet::Error when the hot or the cold set is empty or the spec is inconsistent.
BoundaryAssignment assign_boundary(const Packing& packing, const BoundarySpec& spec);

// Distance of `p` from the axis through `axis_point` along `axis`.
double radial_distance_m(const Vec3& p, const Vec3& axis_point, int axis);

}  // namespace tpdnet
