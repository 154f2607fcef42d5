// The pure formulas behind the conduction models (MODELS.md sections 2-5), one function each, so that
// they can be tested against their check values and limits. SI units; conductances in W/K.
#pragma once

#include "tpdnet/physics/face_shape.hpp"
#include "tpdnet/physics/face_tube_nodes.hpp"

namespace tpdnet::conduction {

// Cheng, Yu & Zulli, Chem. Eng. Sci. 54 (1999) 4199: heat from isothermal core (radius r_c) to core
// through the solid shell and the gas of the double cone that a Voronoi face of radius r_f subtends.
// Equal spheres of radius R, half centre distance D, contact radius a (0 apart):
//   A = (1/r_c - 1/R)/k_s + 1/(k_f R),  B = 1/(k_f D),  c0 = D/sqrt(r_f^2 + D^2),  c1 = D/sqrt(a^2 + D^2)
//   H = (pi/B) ln[(A - B c0) / (A - B c1)].
// A counts the resistance per steradian of one ray from core to face: shell (1/r_c - 1/R)/k_s and gas
// (1/R - cos(theta)/D)/k_f. The gas's temperature jump at the sphere's surface adds (M/2)/(k_f R^2) to A
// (half of Kennard's M, which counts both surfaces of a gap); M = 0 is Cheng's continuum form.
double voronoi_core_W_per_K(double radius_m, double half_distance_m, double contact_radius_m, double face_radius_m,
                            double core_radius_m, double solid_W_per_mK, double fluid_W_per_mK,
                            double jump_distance_m = 0.0);
// Face radius by the porosity rule (Yang, Zou & Yu, Phys. Rev. E 65 (2002) 041302):
//   r_f = 0.56 R (1 - e)^(-1/3).
double voronoi_face_radius_m(double mean_radius_m, double porosity);

// Upper radius of the gas lens cut by a fluid layer of thickness delta R_max around the larger sphere
// (Rong & Horio 1999; as in Kratos ThermalDEM `surrounding_layer` and MFiX-DEM):
//   P = (R_max (1 + delta))^2;  r_up = R_min if d <= sqrt(P - R_min^2)
//   else sqrt(P - ((P - R_min^2 + d^2) / (2 d))^2).
double fluid_layer_radius_m(double radius_i_m, double radius_j_m, double distance_m, double layer_ratio);

// Gas conductance of the gap between two spheres from radius r_lo to r_up about their axis:
//   H_g = integral_{r_lo}^{r_up} 2 pi r k_f / (gap(r) + M) dr,  gap(r) = d - sqrt(R_i^2 - r^2) - sqrt(R_j^2 - r^2),
// with d at least sqrt(R_i^2 - r_lo^2) + sqrt(R_j^2 - r_lo^2), so the gap is not negative over the range
// (a touching pair passes that distance: spheres flattened to a contact circle of radius a = r_lo,
// whose gap opens from zero at its rim). Closed form for equal spheres
// (the mono-size analytic form of Morris et al., Int. J. Heat Mass Transfer 89 (2015) 1277, derived
// here): with w = sqrt(R^2 - r^2) and c = d + M,
//   H_g = 2 pi k_f [ (w_up - w_lo)/2 + (c/4) ln((c - 2 w_up) / (c - 2 w_lo)) ];  adaptive Simpson otherwise.
// Requires gap + M > 0 over the range (M > 0, or r_lo > 0).
double gas_gap_W_per_K(double radius_i_m, double radius_j_m, double distance_m, double r_lo_m, double r_up_m,
                       double fluid_W_per_mK, double jump_distance_m);
// The same integral by adaptive Simpson quadrature to a relative tolerance, for any radii (tests
// compare it with the closed form).
double gas_gap_quadrature_W_per_K(double radius_i_m, double radius_j_m, double distance_m, double r_lo_m, double r_up_m,
                                  double fluid_W_per_mK, double jump_distance_m, double relative_tolerance = 1e-10);

// Batchelor & O'Brien, Proc. R. Soc. A 355 (1977) 313, as in Kratos `batchelor_obrien_complete` and
// the Peeketi code (alpha = k_s/k_f, r_eff = 2 R_i R_j / (R_i + R_j)):
//   touching, beta = alpha a / r_eff:  beta <= 1: pi k_f r_eff (0.17 beta^2 + ln alpha^2);
//     beta >= 100: pi k_f r_eff (2 beta / pi - 2 ln beta + ln alpha^2);  linear in beta between.
//   apart, lambda = alpha^2 h / r_eff:  lambda <= 0.01: pi k_f r_eff ln alpha^2;
//     lambda >= 100: pi k_f r_eff ln(1 + xi^2 r_eff / h) (xi = 0.71, Peeketi);  linear in ln lambda between.
// The total conductance of the pair (solid and gas together).
double batchelor_obrien_W_per_K(double effective_radius_m, double gap_m, double contact_radius_m, double solid_W_per_mK,
                                double fluid_W_per_mK);

// Parallel flux tubes over a radical face (the radical_face model): each tube runs parallel to the centre
// line from the plane through i's centre to the plane through j's, at distance rho from the line; in
// series through solid i, the gap and solid j, with Kennard's jump distance M added to the gap's length:
//   1/g(rho) = r_i + (L_f + M)/k_f + r_j,  L_i = sqrt(R_i^2 - rho^2) (0 beyond R_i), L_f = d - L_i - L_j
// (where the spheres overlap, the lens is fluid: L_i = d - sqrt(R_j^2 - rho^2), L_f = the lens's thickness).
// A column alone (spreading = 0) has r_i = L_i/k_i. Near the centre line the solid feeds the narrow gap as
// it feeds a spot of radius rho (two half-spaces conduct 2 k rho through a disc of radius rho, which tubes
// of solid length (pi/2) rho reproduce): with spreading = c the solid's length is e_i = min(L_i, c rho) where
// the solid conducts much better than the fluid, the column where it does not:
//   r_i = (L_i - w (L_i - e_i)) / k_i,  w = (1 - k_f/k_i)^2   (L_i/k_i at k_i = k_f: a uniform medium stays exact).
// The tubes where e < L on either side are the spreading part, whose heat crosses the spheres as a contact
// spot's does (radical_face puts the two in series with the spheres' own resistance).
// Outside both spheres' shadows g = k_f/(d + M). The face's part outside the circle of radius r_lo (the
// contact spot or the liquid bridge's cap) is integrated:
//   uniform = g_inf (A - A(r_lo)),  excess = integral_{r_lo} (g - g_inf) dA,
// so that the tubes conduct uniform + excess; with k_i = k_j = k_f and M = 0 the excess vanishes and the
// face conducts k_f A / d, the two-point flux that is exact for a uniform medium. Beside them, the face's
// area outside both spheres' shadows (rho > max(R_i, R_j)), where the tubes are pure fluid. `nodes`
// (face_tube_nodes of the same face, spheres and spreading) saves the face's geometry work, and `columns` (with
// them, the same pair's) the solids' and the spot's at the next call with the same ones: the same result.
struct FaceTubes {
  double uniform_W_per_K = 0.0;
  double excess_W_per_K = 0.0;
  double spreading_excess_W_per_K = 0.0;  // the part of the excess from tubes where e < L
  double outside_shadows_m2 = 0.0;
  // With a contact spot of radius a: the tubes' conductance weighted by the spot's share of the surface
  // temperature at rho, (2/pi) asin(a/rho) (the classical isothermal disc on a half-space, as in Carslaw &
  // Jaeger, Conduction of Heat in Solids), its uniform and excess parts: the heat the spot's own
  // constriction field takes from the gas around it, for radical_face to subtract.
  double spot_shadow_uniform_W_per_K = 0.0;
  double spot_shadow_excess_W_per_K = 0.0;
};
FaceTubes face_tubes_W_per_K(const FaceShape& face, double radius_i_m, double radius_j_m, double distance_m,
                             double r_lo_m, double solid_i_W_per_mK, double solid_j_W_per_mK, double fluid_W_per_mK,
                             double jump_distance_m, double spreading = 0.0, double spot_m = 0.0,
                             const FaceTubeNodes* nodes = nullptr, FaceTubeColumns* columns = nullptr);

// The solid of sphere i in the tubes over a face, integral of L_i dA (the same L_i as above; a wall's face
// is a face with R_j = 0 at distance_m = the wall's distance from i's centre).
double face_prism_solid_m3(const FaceShape& face, double radius_i_m, double radius_j_m, double distance_m);

// radical_face's spreading length per rho (pi/2: the spot's, above).
inline constexpr double radical_face_spreading_length_per_radius = 1.5707963267948966;

// The flux tubes still hold the heat to straight paths with insulated sides; the true field also spreads
// sideways in the fluid (beyond the shadows towards the spheres, along shorter curved paths), by more where
// more of the face lies outside the shadows. The excess's factor C = C0 + C1 s + C2 s^2 (each a function of
// k_s/k_f; s = outside_shadows / A), fitted by least squares within the Hashin-Shtrikman bounds on eighteen
// tpdnet resolve unit cells and three periodic random beds (scripts/calibrate-radical-face.py ->
// data/calibration/radical_face_fit.csv, the rows in data/calibration/radical_face.csv and random_beds.csv);
// C = 1 at k_s/k_f <= 1.
struct SpreadingFactor {
  double base = 1.0;                       // C0
  double per_outside_share = 0.0;          // C1
  double per_outside_share_squared = 0.0;  // C2
};
SpreadingFactor radical_face_spreading_factor(double solid_to_fluid_ratio);

// A contact spot's conductance with each sphere's own resistance in series:
//   H_c = 1 / (1/(2 k_s a) + 1/(2 k_i R_i) + 1/(2 k_j R_j)),
// 2 k_s a being the spot's constriction in two half-spaces (the seed's eq. 4). The network's node is the
// whole sphere at one temperature; the heat reaching the spot crosses the sphere, which adds about 1/(k R)
// (the sphere's own resistance, of the order of a column 2R long of its cross-section). Against tpdnet
// resolve on touching sc cells in vacuum (a/R = 0.02, 0.05, 0.1) 2 k_s a alone is 4%, 10%, 16% high and this
// 0.0%, -0.1%, -2.4%.
double contact_with_spheres_W_per_K(double spot_W_per_K, double radius_i_m, double radius_j_m, double solid_i_W_per_mK,
                                    double solid_j_W_per_mK);

// Radius of the circle where two spheres at centre distance d intersect (0 when they do not).
double overlap_circle_radius_m(double radius_i_m, double radius_j_m, double distance_m);

}  // namespace tpdnet::conduction
