// The resolved solve's geometry: solid spheres (each its own conductivity), solid necks at contacts, the
// fluid around them, the domain box and which parts are held at fixed temperatures. A value built from
// a bed (the network's own packing, contacts and contact radii) or from a periodic lattice's unit cell.
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "tpdnet/bed/packing.hpp"

namespace tpdnet::resolve {

struct SolidSphere {
  Vec3 centre_m{0.0, 0.0, 0.0};
  double radius_m = 0.0;
  double conductivity_W_per_mK = 0.0;
  int particle = -1;  // the bed's particle (internal index), or -1 for an image in a unit cell
  int fixed = 0;      // +1 held at the hot temperature, -1 at the cold one, 0 free
};

// A solid cylinder of the contact radius about the centre line of two spheres, between their centres:
// the part outside both spheres is the contact's neck (each half the material of its own sphere, split
// at the radical plane).
struct SolidNeck {
  int sphere_i = 0;  // indices into Geometry::spheres
  int sphere_j = 0;
  double radius_m = 0.0;
  bool linked = false;  // narrower than the cells: a link between the spheres' cells (resolve/neck_link), no cylinder
};

// A solid outside a sphere: the outer wall of a concentric-sphere cell, the classical apparatus for a gas's
// conductivity and its temperature jump (radius 0: none). Everything beyond radius_m from centre_m is solid.
struct SolidShell {
  Vec3 centre_m{0.0, 0.0, 0.0};
  double radius_m = 0.0;
  double conductivity_W_per_mK = 0.0;
  int fixed = 0;  // as SolidSphere::fixed (FixedBy::spheres)
};

// How the domain's faces and the fixed sets are held.
enum class FixedBy {
  spheres,   // cells whose centre lies in a fixed sphere hold its temperature; every face insulated
  planes,    // the domain's low and high faces normal to `axis` are held hot and cold; the others insulated
             // (the unit cell of a lattice with mirror planes: sc, bcc and fcc along a cube axis)
  periodic,  // the domain is a periodic cell on all three axes, [lo, hi) each, under a mean gradient along
             // `axis`: T(x + L e_axis) = T(x) - delta T; its spheres include the images that reach into it
};

struct Geometry {
  std::vector<SolidSphere> spheres;
  std::vector<SolidNeck> necks;
  double fluid_conductivity_W_per_mK = 0.0;  // 0: vacuum
  // The gas's temperature-jump distance at one solid wall, g = ((2 - a)/a) (2 gamma/(gamma + 1)) Lambda / Pr
  // (half the network's M for equal accommodation): every solid-gas surface adds the interface resistance
  // g / k_g per unit area in series (T_gas - T_solid = g dT/dn). 0: no jump (the continuum gas).
  double wall_jump_m = 0.0;
  SolidShell shell;
  Box domain;  // the region the field is solved in
  // A coaxial bed's cylinder (radius > 0): cells whose centre lies outside it are not part of the bed.
  double cylinder_radius_m = 0.0;
  Vec3 cylinder_axis_point_m{0.0, 0.0, 0.0};
  int axis = 2;
  FixedBy fixed_by = FixedBy::spheres;
  double mean_diameter_m = 0.0;    // sets the grid spacing (cells per diameter)
  double min_neck_radius_m = 0.0;  // the smallest contact radius (0 without necks)
  // Where two spheres of a neck overlap, the lens of the overlap is solid only within the neck's radius
  // (fluid beyond): the solid contact is the network's contact radius, not the wider overlap circle.
  bool cut_overlap_lenses = false;
  bool vacuum = false;  // the fluid is a vacuum (fluid_conductivity_W_per_mK then 0, or a periodic cell's trace)
  // Points of contact or of narrow gaps (the radical point of spheres closer than 1.25 (r_i + r_j)) in or on
  // the domain: a unit cell's grid is graded about the planes through them.
  std::vector<Vec3> gap_points_m;
  // Per sphere, the coarsest level's first guess of T - T_cold in its cells (a bed's: the network's
  // temperatures); empty: a linear profile along the axis. Finer levels start from the level before.
  std::vector<double> first_guess_rise_K;
};

// The box of a periodic cell (FixedBy::periodic: every axis periodic over the domain), for the minimum image
// and the wrap into the cell; no periodic axis otherwise.
inline PeriodicBox periodic_box(const Geometry& g) {
  PeriodicBox box;
  if (g.fixed_by != FixedBy::periodic) return box;
  box.periodic = {true, true, true};
  box.lo_m = g.domain.lo;
  for (int k = 0; k < 3; ++k) box.length_m[k] = g.domain.hi[k] - g.domain.lo[k];
  return box;
}

// A neck's contact point: where the two spheres' radical plane meets their centre line.
inline Vec3 contact_point_m(const Geometry& g, const SolidNeck& nk) {
  const SolidSphere& a = g.spheres[static_cast<std::size_t>(nk.sphere_i)];
  const SolidSphere& b = g.spheres[static_cast<std::size_t>(nk.sphere_j)];
  double d2 = 0.0;
  for (int k = 0; k < 3; ++k) d2 += (b.centre_m[k] - a.centre_m[k]) * (b.centre_m[k] - a.centre_m[k]);
  const double d = std::sqrt(d2), t = radical_plane_distance_m(d, a.radius_m, b.radius_m) / d;
  Vec3 p{};
  for (int k = 0; k < 3; ++k) p[k] = a.centre_m[k] + t * (b.centre_m[k] - a.centre_m[k]);
  return p;
}

}  // namespace tpdnet::resolve
