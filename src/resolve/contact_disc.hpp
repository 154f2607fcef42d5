// Private: the conductance of a contact's disc between two half-spaces, with an interface conductance per area
// that may vary with the radius (an isothermal neck, a gas film, or a neck ringed by its film): the sub-grid part
// of a contact that resolve/neck_link turns into a link.
#pragma once

#include <functional>

namespace tpdnet::resolve {

// A disc of radius outer_m in the plane between half-space i (conductivity k_i) and half-space j (k_j): within
// isothermal_m the two solids are joined (a neck: no interface resistance); from there to outer_m heat crosses
// an interface whose conductance integrated over the ring [r1, r2] is ring_conductance_W_per_K(r1, r2) (the
// integral of H(rho) 2 pi rho d rho, H in W/(m^2 K)); beyond outer_m the plane is insulated. core_m is the
// radius over which H changes most near the centre (a film's core), where the rings are graded, and focus_m
// (if not 0) one where it peaks.
struct ContactDisc {
  double isothermal_m = 0.0;
  double outer_m = 0.0;
  double core_m = 0.0;
  double focus_m = 0.0;  // a radius where H peaks (an overlap's circle, where the lens thins to nothing): graded about
  double k_i_W_per_mK = 0.0, k_j_W_per_mK = 0.0;
  std::function<double(double, double)> ring_conductance_W_per_K;
};

// The resistance (K/W) between the two half-spaces' far fields through the disc: the interface in series with
// the solids' constriction into it, solved on rings (a piecewise constant flux per ring, the exact potential
// of a uniform ring on the plane, the temperature matched at each ring's mean radius). A disc that is all
// isothermal is (1/k_i + 1/k_j) / (4 outer_m), exactly.
double contact_disc_resistance_K_per_W(const ContactDisc& disc, int rings = 40);

}  // namespace tpdnet::resolve
