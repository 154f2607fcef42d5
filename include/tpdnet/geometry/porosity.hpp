// Porosity of the region a bed fills (not of its bounding box): the box of the sphere surfaces for a
// slab, the cylinder of the outermost surfaces for a coaxial bed, the monolayer's box for a 2-D bed.
#pragma once

#include <string>

#include "tpdnet/bed/packing.hpp"
#include "tpdnet/geometry/boundary.hpp"

namespace tpdnet {

struct BedPorosity {
  double porosity = 0.0;       // 1 - sphere volume / region volume
  double area_porosity = 0.0;  // 2-D beds: 1 - the circles' area fraction in their bounding rectangle
  std::string region;          // how the region was measured, for the result file
  // 3-D slabs: the share of the rectangle the sphere centres span normal to the axis that lies outside their
  // convex hull. A bed or lattice that fills a box leaves none; a cylinder leaves its corners, 1 - pi/4 = 0.21.
  double empty_cross_section = 0.0;
};

// `dimension` is 2 for a bed one particle deep (its flat axis is the one with the smallest centre
// extent). Coaxial beds: a cylinder about boundary.axis_point_m along spec.axis whose radius reaches the
// outermost sphere surface and whose height spans the sphere surfaces along the axis.
BedPorosity bed_porosity(const Packing& packing, const BoundarySpec& spec, const BoundaryAssignment& boundary,
                         int dimension);

// Porosity of the spheres inside the cylinder about the z axis through (x, y) = axis_point of radius
// `radius_m`, between z_lo and z_hi: spheres wholly inside count whole, spheres cut by the region's
// surface by a regular sampling of their volume (24 points per diameter), so the error is far below
// 1e-3 for beds of more than a few hundred spheres. Throws when the region is empty.
double cylinder_core_porosity(const Packing& packing, const Vec3& axis_point_m, double radius_m, double z_lo_m,
                              double z_hi_m);

}  // namespace tpdnet
