// Private: the resolved solve of a bed's periodic cell. periodize() gives a cell's spheres the images that
// reach into it and its necks the right copies; solve_periodic_level() solves one level under the mean
// gradient's jump across the cell.
#pragma once

#include "resolve/level.hpp"

namespace tpdnet::resolve {

// `cell`: spheres with centres in [0, L) per axis and necks between them by the minimum image (a bed's
// geometry); returns FixedBy::periodic over [0, L) with every sphere's images whose box comes within half a
// mean diameter of the cell (images carry particle -1) and each neck between the copies it joins there.
Geometry periodize(const Geometry& cell, const Vec3& length_m);

// Necks of radius neck_radius_m between every two of `spheres` (centres in a cubic periodic box of side
// length_m) whose minimum-image distance is at most nearest_m (a lattice's touching neighbours).
std::vector<SolidNeck> touching_necks(const std::vector<SolidSphere>& spheres, double length_m, double nearest_m,
                                      double neck_radius_m);

// One level of a FixedBy::periodic geometry: T(x + L e_axis) = T(x) - delta_T, one cell pinned (the field's
// constant), the heat flow through the cell's face normal to the axis, checked against the flow through
// its middle plane (energy_balance).
LevelResult solve_periodic_level(const Geometry& g, const Grid& grid, double delta_T_K, double k_per_heat_flow,
                                 const ResolveOptions& options, LevelField* field);

}  // namespace tpdnet::resolve
