// Pendular liquid bridges at a contact (seed section 2.4, eqs. 14-18): the areas and averaged lengths of
// the liquid and the gas around it, the toroidal bridge volume, and saturation <-> filling angle.
// Pure functions; SI units; angles in radians.
#pragma once

#include <string>
#include <string_view>

namespace tpdnet {

// The bridge conducts H_l = k_l A_l / l_l and the gas outside it H_g = k_g* A_g / l_g (eqs. 14-18 as
// read in DESIGN.md 3.3; eq. 14 is kept as printed); the models that have a liquid path use it.

namespace liquid {

struct BridgeGeometry {
  double liquid_area_m2 = 0.0;   // A_l (eq. 14)
  double liquid_length_m = 0.0;  // l_l (eq. 15)
  double gas_area_m2 = 0.0;      // A_g (eq. 17)
  double gas_length_m = 0.0;     // l_g (eq. 18)
  double cap_radius_m = 0.0;     // r_cap = r sin(phi) (eq. 16)
};

// G(phi) = r_cap r - [r^2 phi / 2 + r_cap sqrt(r^2 - r_cap^2) / 2]: the gap area between the sphere and
// its contact plane from the axis out to r_cap.
double gap_area_m2(double radius_m, double filling_angle_rad);

// Throws tpdnet::Error naming the violated limit (0 < a < r_cap < r, A_l > 0) and the values.
BridgeGeometry bridge_geometry(double radius_m, double contact_radius_m, double filling_angle_rad);

// Volume of the liquid between two equal touching spheres of radius r held by a toroidal (Fisher)
// meniscus with zero contact angle: meridian radius rho1 = r (sec phi - 1), neck radius
// rho2 = r (tan phi - sec phi + 1). Closed form of the integral below.
double bridge_volume_m3(double radius_m, double filling_angle_rad);
// The same by composite Simpson quadrature of pi (y_meniscus^2 - y_sphere^2) along the axis; for tests.
double bridge_volume_quadrature_m3(double radius_m, double filling_angle_rad, int intervals = 2000);

// Saturation S = contacts * V_b(phi) / V_void (the seed's section 3.2: bridges per particle times bridge
// volume over the pore volume; (Z/2) N = contacts).
double saturation_from_filling_angle(double filling_angle_rad, double radius_m, double contacts, double void_volume_m3);
// Inverse by bisection on (0, max_filling_angle]; throws when S needs a larger angle.
double filling_angle_from_saturation(double saturation, double radius_m, double contacts, double void_volume_m3,
                                     double max_filling_angle_rad);

}  // namespace liquid
}  // namespace tpdnet
