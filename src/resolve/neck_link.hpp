// Private: contacts narrower than the grid's cells as links between the two spheres' cells (issue 37's
// sub-grid contacts): a neck's constriction, and in a gas the film's core about a contact or a narrow gap,
// which the grid cannot resolve, less the spreading it already carries.
#pragma once

#include <cstddef>
#include <vector>

#include "resolve/discretize.hpp"

namespace tpdnet::resolve {

// The grid's own temperature rise (K/W) at a cell under a unit heat source there, relative to the far field,
// on an unbounded uniform grid of cells widths_m[0] x widths_m[1] x widths_m[2] of conductivity k: the lattice
// Green's function at the origin, the integral over t > 0 of prod_d exp(-2 c_d t) I0(2 c_d t) with c_d the
// face conductances k h_e h_f / h_d. On cubes of side h it is W / (6 k h), W = 1.516386... (Watson's integral).
double lattice_source_rise_K_per_W(const Vec3& widths_m, double k_W_per_mK);

// A linked neck on one level's grid: its two end cells, its conductance, and, for a periodic cell, the end
// cells' unwrapped coordinates along the mean gradient's axis (the link's jump and the planes it crosses).
struct NeckLink {
  std::size_t cell_i = 0, cell_j = 0;  // in sphere i and in sphere j, two cells or more from the contact
  double conductance_W_per_K = 0.0;
  double axis_i_m = 0.0, axis_j_m = 0.0;  // the end cells' centres along the axis before wrapping
  int periods_i = 0, periods_j = 0;       // periods along the axis between those centres and their cells
};

// Which pairs a level links in a gas besides its linked necks: a pair apart by less than film_gap_cells of the
// cells at its gap and an overlap whose lens is all fluid (no neck), its film's core (the disc out to
// film_core_cells cells beyond the thinnest gap) as a link, where the solids conduct better than the gas.
struct FilmCoreOptions {
  bool enabled = false;  // off: necks alone (vacuum, or the faces' centre lines, face_films off)
  double film_core_cells = 0.25;
  double film_gap_cells = 0.125;
  double min_solid_over_gas = 2.0;  // the pair's harmonic mean k_s over k_g, at least (else the faces carry it)
};

struct ContactLinks {
  std::vector<NeckLink> links;
  std::vector<LinkedDisc> discs;  // sorted: the radius a face's film leaves to the pair's link
  long long neck_links = 0, film_core_links = 0;
};

// How a contact becomes a link: heat Q leaves sphere i at a cell P_i a depth s_i (about two cells) under the
// contact plane and enters sphere j at P_j. The continuum's far fields on the two sides of the contact's disc
// differ by Q R_disc: an isothermal neck of radius a between two half-spaces, R_disc = (1/k_i + 1/k_j) / (4 a)
// (exact for any k_i, k_j); in a gas, the neck (or none) ringed by its film out to b = film_core_cells of the
// cells beyond the neck or a fluid lens's rim (at most half a cell), H = k_g / (gap + 2 g) per area, solved on
// rings (resolve/contact_disc). The
// grid's field about P_i is a point source under an insulated plane, which rises at P_i by the lattice's own
// resistance plus its image's 1 / (8 pi k_i s_i) over its far field. So the link is
//   1 / G = R_disc + curvature - R_i - R_j,   R = lattice_source_rise + 1 / (8 pi k s),
// which needs a disc well under the cells (resolve_geometry links a neck whose radius is under
// ResolveOptions::link_below_cells of the finest level's cells). The faces' films leave the disc to the link
// (ContactLinks::discs). Each contact once (a periodic cell's, where its contact point lies in the cell).
// Throws where an end cell is not in its sphere (a contact too close to a third sphere or to the grid's edge).
ContactLinks contact_links(const Geometry& g, const Grid& grid, const FilmCoreOptions& films);

}  // namespace tpdnet::resolve
