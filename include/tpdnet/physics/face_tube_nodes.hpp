// The geometry-only part of a face's flux-tube quadrature (conduction::face_tubes_W_per_K): the pieces
// between the integrand's kinks and their points and weights, kept per pair so that a query at a new gas,
// pressure, temperature, solid or load evaluates the integrand at them instead of integrating the face again;
// and the per-point columns a query at the same solids and spot re-uses.
#pragma once

#include <cstdint>
#include <vector>

#include "tpdnet/physics/face_shape.hpp"

namespace tpdnet::conduction {

// The points of every piece from the tubes' lower end without a spot or a cap (set by the geometry alone) to
// the face's far end. A pair apart, or a contact's tubes without their spot, reads them all; a spot or a
// bridge's cap starts the tubes further out, and that piece up to the next kink is the query's own (integrated
// afresh, or kept in FaceTubeColumns). The same numbers as without them, bit for bit (the same points, weights
// and order of summation); a query whose pieces are not these (different spheres or spreading, kinks that
// merge at its end) integrates the face.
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

// What a query adds to the kept points for its solids and its contact spot, kept for the next query with the
// same ones (a pressure sweep changes neither, so each point then costs a division): per point its weight and,
// up to the shadows' rim, the tube's resistance per unit area without the gas's jump, r_i + r_j + L_f/k_f
// (K m^2/W); per point the spot's share of the surface temperature. One per pair, owned and written by the
// caller's queries (not shared between threads).
struct FaceTubeColumns {
  // The conductivities (each side's share in the tubes, the fluid's) `points` were made for, and the spot
  // radius of spot_share; negative: none yet.
  double solid_i_W_per_mK = -1.0;
  double solid_j_W_per_mK = -1.0;
  double fluid_W_per_mK = -1.0;
  double spot_m = -1.0;
  // Per point: its weight (m^2, the nodes' own) and the tube's resistance per unit area without the gas's jump
  // (K m^2/W; negative where the solid spreads in the tube, infinite beyond the shadows' rim, where the fluid is
  // uniform): one array, read in order.
  struct KeptPoint {
    double weight_m2 = 0.0;
    double resistance_m2K_per_W = 0.0;
  };
  std::vector<KeptPoint> points;
  std::vector<double> spot_share;
  // The query's own first piece, from a spot's or a bridge cap's lower end to the first kept end (the points
  // are not the pair's kept ones): its ends, points and columns as above.
  double first_from_m = -1.0;
  double first_to_m = -1.0;
  double first_spot_m = -1.0;
  std::vector<double> first_rho_m;
  std::vector<KeptPoint> first_points;
  std::vector<double> first_spot_share;
  // What a query's ends alone fix (its pieces over the kept points, the face's areas within its spot and its
  // tubes' lower end), for the two ends a contact's queries alternate between (its tubes with and without the
  // spot); geometry only, so any query with the same ends reads them.
  struct Ends {
    double lower_m = -1.0, end_m = -1.0, r_lo_m = -1.0;  // negative: none yet
    std::vector<double> pieces_m;
    bool kept = false;  // pieces_m from `from` on are the kept pieces from `node_piece`
    std::size_t from = 0, node_piece = 0;
    std::size_t point_from = 0, point_to = 0;  // those pieces' points
    double area_within_r_lo_m2 = 0.0, area_within_lower_m2 = 0.0;
  };
  Ends ends[2];
};

// The points for the pair of spheres R_i, R_j at centre distance d with the face `face` and the solid's
// spreading length per rho (0: none), as face_tubes_W_per_K makes them.
FaceTubeNodes face_tube_nodes(const FaceShape& face, double radius_i_m, double radius_j_m, double distance_m,
                              double spreading);

}  // namespace tpdnet::conduction
