// The face two particles share in the bed's radical tessellation, as a conduction model sees it: its
// polygon in the face's plane about the point where the centre line crosses it (the foot), reduced to
// what integrals of a function of the distance rho from the foot need.
#pragma once

#include <array>
#include <vector>

namespace tpdnet {

// One polygon edge seen from the foot: the triangle (foot, first vertex, second vertex) as the angles of
// its two vertices measured from the edge's perpendicular through the foot, with the triangle's
// orientation (+1 counter-clockwise, -1 clockwise: a foot outside the polygon gives both).
struct FaceEdge {
  double distance_m = 0.0;       // from the foot to the edge's line
  double angle_first_rad = 0.0;  // in (-pi/2, pi/2), first <= second
  double angle_second_rad = 0.0;
  double orientation = 1.0;
};

struct FaceShape {
  double area_m2 = 0.0;
  double far_m = 0.0;           // the largest distance of a vertex from the foot
  double nearest_m = 0.0;       // the smallest distance of an edge's line from the foot
  double angle_near_rad = 0.0;  // the angle inside within nearest_m: 2 pi (foot inside) or 0 (outside)
  std::vector<FaceEdge> edges;
  // The prisms over a cell's faces (from its centre's plane to the face, as the flux tubes run) overlap
  // where the cell is not a cube, so that together they hold more than the sphere's solid. Each side's
  // share, 3 V_sphere / (sum over the cell's faces of the solid in their prisms), capped at 1, scales the
  // solid's excess conductivity over the fluid's in the tubes (1 for a cube's faces); tessellation sets it.
  double solid_share_i = 1.0;
  double solid_share_j = 1.0;
};

// From the polygon's vertices in order (either sense), in 2-D coordinates with the foot at the origin.
FaceShape face_shape(const std::vector<std::array<double, 2>>& vertices_m);

// The angle (rad) of the circle of radius rho about the foot that lies inside the polygon: 2 pi for a
// circle inside, 0 for one outside; d(area within rho)/d rho = rho * this.
double face_angle_inside_rad(const FaceShape& face, double rho_m);

}  // namespace tpdnet
