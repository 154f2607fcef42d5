// Private: the gas film between two spheres across one grid face, integrated over the face (issue 37). Where a
// gap thinner than the cells runs between two spheres' nodes, the face's one centre line samples a film whose
// conductance per area, k_g / (gap + jumps), changes by orders of magnitude across the face.
#pragma once

#include "tpdnet/resolve/geometry.hpp"

namespace tpdnet::resolve {

// A face's box between two cell centres: lo_m[axis] and hi_m[axis] the centres, the other two axes the face.
struct FilmFace {
  Vec3 lo_m{}, hi_m{};
  int axis = 0;
};

// The two spheres the face's centre line joins, the lower one (holding lo_m) first.
struct FilmPair {
  SolidSphere lower, upper;
  double excluded_radius_m = 0.0;  // a linked neck's radius about their line of centres: its link carries it
};

// The gas's length along the line at lateral point (u, v) of the face (the other two axes in order): from the
// lower sphere's exit to the upper one's entry, or the lens's thickness where they overlap, wherever along the
// line they lie (the box's length where the line misses a sphere); negative where the line crosses inside the
// excluded radius.
double film_gas_length_m(const FilmFace& face, const FilmPair& pair, double u_m, double v_m);

// The face's centre line (the one the grid samples) split into its solid, gas and temperature jumps; each other
// line of the face keeps its jumps and its solid's mean conductivity over its own solid length, so that a
// uniform medium (k_s = k_g, no jump) stays exact on every line.
struct CentreLine {
  double solid_m2K_per_W = 0.0;  // resistance times area of its two solid pieces
  double solid_length_m = 0.0;
  double jumps_m2K_per_W = 0.0;  // the rest of its resistance beyond the solid and the gas
};
CentreLine split_centre_line(const FilmFace& face, const FilmPair& pair, double resistance_m2K_per_W,
                             double k_gas_W_per_mK);

// The resistance times area of the face's line at (u, v): its gas g (film_gas_length_m, at most the box's
// length) at k_gas, the rest of the length at the centre line's solid conductivity, and the centre line's jumps;
// infinite where the line crosses inside the excluded radius.
double film_line_resistance_m2K_per_W(const FilmFace& face, const FilmPair& pair, const CentreLine& centre,
                                      double k_gas_W_per_mK, double u_m, double v_m);

// The face's mean conductivity, the mean over its area of length / film_line_resistance. Polar Gauss-Legendre
// about the lines' thinnest gap (graded towards it down to the film's own width) where that lies on or beside
// the face, tensor Gauss-Legendre elsewhere.
double film_face_conductivity_W_per_mK(const FilmFace& face, const FilmPair& pair, const CentreLine& centre,
                                       double k_gas_W_per_mK);

}  // namespace tpdnet::resolve
