// The face outline's edges from the foot, and the angle of a circle about the foot inside it (signed
// triangles: exact for convex or non-convex polygons and a foot inside or outside).
#include "tpdnet/physics/face_shape.hpp"

#include <algorithm>
#include <cmath>

namespace tpdnet {

FaceShape face_shape(const std::vector<std::array<double, 2>>& v) {
  FaceShape out;
  const std::size_t n = v.size();
  double twice_area = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto& u = v[k];
    const auto& w = v[(k + 1) % n];
    const double cross = u[0] * w[1] - u[1] * w[0];
    twice_area += cross;
    out.far_m = std::max(out.far_m, std::hypot(u[0], u[1]));
    const double ex = w[0] - u[0], ey = w[1] - u[1];
    const double length = std::hypot(ex, ey);
    if (!(length > 0.0) || cross == 0.0) continue;  // a degenerate edge or one through the foot: no area
    const double tx = ex / length, ty = ey / length;
    // Positions of u and w along the edge from the foot's perpendicular to it.
    const double p = std::abs(cross) / length;
    FaceEdge e;
    e.distance_m = p;
    e.angle_first_rad = std::atan2(u[0] * tx + u[1] * ty, p);
    e.angle_second_rad = std::atan2(w[0] * tx + w[1] * ty, p);
    e.orientation = cross > 0.0 ? 1.0 : -1.0;
    out.edges.push_back(e);
  }
  // Counter-clockwise or not, the same face: orient by the sign of the whole.
  if (twice_area < 0.0)
    for (FaceEdge& e : out.edges) e.orientation = -e.orientation;
  out.area_m2 = 0.5 * std::abs(twice_area);
  out.nearest_m = out.far_m;
  for (const FaceEdge& e : out.edges) {
    out.nearest_m = std::min(out.nearest_m, e.distance_m);
    out.angle_near_rad += e.orientation * (e.angle_second_rad - e.angle_first_rad);
  }
  return out;
}

namespace {

// arccos on [0, 1] to 2e-8 (Abramowitz & Stegun, Handbook of Mathematical Functions, 4.4.46): the face
// integrals call it at every quadrature point for every edge the circle crosses, and libm's was their
// largest cost.
double arccos_unit(double x) {
  const double p = 1.5707963050 +
                   x * (-0.2145988016 +
                        x * (0.0889789874 +
                             x * (-0.0501743046 +
                                  x * (0.0308918810 + x * (-0.0170881256 + x * (0.0066700901 + x * -0.0012624911))))));
  return std::sqrt(1.0 - x) * p;
}

}  // namespace

double face_angle_inside_rad(const FaceShape& face, double rho_m) {
  if (!(rho_m > face.nearest_m)) return face.angle_near_rad;  // no edge crossed: the loop's own sum
  double angle = 0.0;
  for (const FaceEdge& e : face.edges) {
    double inside = e.angle_second_rad - e.angle_first_rad;
    if (rho_m > e.distance_m) {
      // Points of the sector at radius rho lie beyond the edge where |angle| < beta.
      const double beta = arccos_unit(e.distance_m / rho_m);
      const double lo = std::max(e.angle_first_rad, -beta), hi = std::min(e.angle_second_rad, beta);
      if (hi > lo) inside -= hi - lo;
    }
    angle += e.orientation * inside;
  }
  return angle;
}

}  // namespace tpdnet
