// Private: contact necks narrower than the grid's cells as links between the two spheres' cells (issue 37's
// sub-grid contacts): the constriction the grid cannot resolve, less the spreading it already carries.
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

// How a neck of contact radius a becomes a link: heat Q leaves sphere i at a cell P_i a depth s_i (about two
// cells) under the contact plane and enters sphere j at P_j. The continuum's far fields on the two sides of a
// disc of radius a between two half-spaces differ by Q (1/k_i + 1/k_j) / (4 a) (the isothermal disc, exact
// for any k_i, k_j); the grid's field about P_i is a point source under an insulated plane, which rises at P_i
// by the lattice's own resistance plus its image's 1 / (8 pi k_i s_i) over its far field. So the link is
//   1 / G = (1/k_i + 1/k_j) / (4 a) - R_i - R_j,   R = lattice_source_rise + 1 / (8 pi k s),
// which needs a well under the cells (resolve_geometry links a neck whose radius is under
// ResolveOptions::link_below_cells of the finest level's cells). Only the necks marked `linked` are made;
// each contact once (a periodic cell's, where its contact point lies in the cell). Throws where an end cell
// is not in its sphere (a neck too close to a third sphere or to the grid's edge).
std::vector<NeckLink> neck_links(const Geometry& g, const Grid& grid);

}  // namespace tpdnet::resolve
