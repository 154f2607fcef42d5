// Thermal boundary conditions: which particles are held hot, which cold (Dirichlet), the rest insulated.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "tpdnet/bed/network.hpp"
#include "tpdnet/bed/packing.hpp"

namespace tpdnet {

enum class BoundaryKind {
  slab,      // heat flows along +axis: the lowest layer of centres is hot, the highest cold
  coaxial,   // hot core r < R1_m about the axis, cold shell r > R2_m
  periodic,  // a lattice's periodic block under a mean gradient along +axis (one particle pinned at cold_K)
};
BoundaryKind boundary_kind_from_string(std::string_view name);
std::string to_string(BoundaryKind kind);
int axis_from_string(std::string_view name);  // "x" | "y" | "z" -> 0, 1, 2

// How a slab's hot (cold) layer finds the bed's extreme surface: the plane of the lowest (highest) centre
// of the whole bed, or the surface of columns of the cross-section (four mean radii wide), which
// follows a rough free surface; automatic takes the plane where its layer covers at least half the
// bed's footprint seen along the axis, else the surface (per side; the plane on a bed of fewer than
// three columns, a chain or a pillar).
enum class LayerRule { automatic, plane, surface };
LayerRule layer_rule_from_string(std::string_view name);  // auto | plane | surface
std::string to_string(LayerRule rule);

struct BoundarySpec {
  BoundaryKind kind = BoundaryKind::slab;
  int axis = 2;           // 0, 1, 2 for x, y, z
  double hot_K = 310.0;   // temperature of the hot set
  double cold_K = 300.0;  // temperature of the cold set
  // slab: centres within hot_layer_m (cold_layer_m) of the lowest (highest) centre along the axis, of
  // the bed or of their column (layer_rule), form the hot (cold) layer; <= 0 means layer_tolerance_m,
  // and that <= 0 half the mean particle radius.
  double layer_tolerance_m = 0.0;
  double hot_layer_m = 0.0;
  double cold_layer_m = 0.0;
  LayerRule layer_rule = LayerRule::automatic;
  // coaxial: radii about the axis, which passes through the centre of the bed's bounding box.
  double R1_m = 0.0;
  double R2_m = 0.0;
  // Also report k_eff divided by what a uniform medium gives on the same bed between the same sets
  // (uniform_medium.hpp): the sets' geometry divided out.
  bool normalize = false;
};

// What the hot and cold sets came out as (counts, layers, rules, coverage), for the result.
struct BoundarySummary {
  std::size_t hot_count = 0;
  std::size_t cold_count = 0;
  double hot_layer_m = 0.0;  // the layer thicknesses used (slab)
  double cold_layer_m = 0.0;
  LayerRule hot_rule = LayerRule::plane;  // the rule each side took (slab)
  LayerRule cold_rule = LayerRule::plane;
  // Fraction of the bed's footprint (the area its spheres cover seen along the axis) that the set's
  // spheres cover (slab).
  double hot_coverage = 0.0;
  double cold_coverage = 0.0;
};

struct BoundaryAssignment {
  std::vector<NodeRole> role;  // per particle
  BoundarySummary summary;
  Vec3 axis_point_m{0.0, 0.0, 0.0};  // a point on the axis (coaxial)
  int periodic_axis = -1;            // periodic: the gradient's axis (particle 0 is pinned as the cold set)
  // Coaxial: per particle, 1 for a hot or cold one that touches a free particle in the bed's contacts (the
  // layer the heat leaves or enters, mark_set_layers); empty: every edge of the network counts as a touch.
  std::vector<unsigned char> touches_free;
};

// Slab sets covering less than this fraction of the cross-section are warned about.
inline constexpr double min_layer_coverage = 0.5;

// Throws tpdnet::Error when the hot or the cold set is empty or the spec is inconsistent.
BoundaryAssignment assign_boundary(const Packing& packing, const BoundarySpec& spec);

// Distance of `p` from the axis through `axis_point` along `axis`.
double radial_distance_m(const Vec3& p, const Vec3& axis_point, int axis);

}  // namespace tpdnet
