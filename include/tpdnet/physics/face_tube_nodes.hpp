// The geometry-only part of a face's flux-tube quadrature (conduction::face_tubes_W_per_K): the pieces
// between the integrand's kinks and their points and weights, kept per pair so that a query at a new gas,
// pressure, temperature, solid or load evaluates the integrand at them instead of integrating the face again.
#pragma once

#include <cstdint>
#include <vector>

#include "tpdnet/physics/face_shape.hpp"

namespace tpdnet::conduction {

// The points of every piece from the smallest kink to the face's far end. Which pieces a query uses depends
// on its lower end (the contact spot, the bridge's cap, the cut-off near the axis, which depend on the
// physics): the piece from that end to the next kink is integrated afresh, the rest read from here. The
// same numbers as without them, bit for bit (the same points, weights and order of summation); a query whose
// pieces are not these (different spheres or spreading, kinks that merge at its end) integrates the face.
struct FaceTubeNodes {
  // What the points were made for.
  double radius_i_m = 0.0;
  double radius_j_m = 0.0;
  double distance_m = 0.0;
  double spreading = 0.0;
  std::vector<double> kinks_m;             // sorted
  std::vector<double> ends_m;              // the pieces' ends: piece p runs from ends_m[p] to ends_m[p + 1]
  std::vector<std::uint32_t> first_point;  // piece p's points: [first_point[p], first_point[p + 1])
  std::vector<double> rho_m;               // the points' distances from the foot
  std::vector<double> weight_m2;           // their weights, the face's angle inside each circle included
  bool empty() const { return ends_m.size() < 2; }
  std::size_t bytes() const;
};

// The points for the pair of spheres R_i, R_j at centre distance d with the face `face` and the solid's
// spreading length per rho (0: none), as face_tubes_W_per_K makes them.
FaceTubeNodes face_tube_nodes(const FaceShape& face, double radius_i_m, double radius_j_m, double distance_m,
                              double spreading);

}  // namespace tpdnet::conduction
