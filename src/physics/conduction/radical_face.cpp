// radical_face: pair conductances on the bed's radical (Laguerre) faces: flux tubes over the face in
// series through solid, gap and solid; near the centre line the solid spreads heat to the gap as to a spot,
// and those tubes with the contact spot cross the spheres' own resistance (issue 28; MODELS.md section 8).
#include <algorithm>
#include <cmath>
#include <optional>

#include "tpdnet/base/error.hpp"
#include "tpdnet/physics/conduction_formulas.hpp"
#include "tpdnet/physics/conduction_model.hpp"
#include "tpdnet/physics/liquid_models.hpp"

namespace tpdnet {

namespace {

// The share of a dry contact's excess over the bare pair that radical_face keeps: (k_s - k_g) / k_s, with k_g
// the gas's conductivity across the pair's distance d, k_f / (1 + M/d) (a rarefied gas carries little beside a
// spot); none where the solid conducts no better than that.
double contact_excess_weight(double k_solid_W_per_mK, double k_gas_W_per_mK, double jump_m, double distance_m) {
  const double k_across = k_gas_W_per_mK / (1.0 + jump_m / distance_m);
  return k_solid_W_per_mK > k_across ? 1.0 - k_across / k_solid_W_per_mK : 0.0;
}

// Solid: the contact spot 2 k_s a in series with the spheres' own resistance (contact_with_spheres_W_per_K).
// Gas: the flux tubes of conduction::face_tubes_W_per_K over the face outside the spot (or the bridge's
// cap), their excess over the uniform medium times the spreading factor (radical_face_spreading_factor);
// the tubes where the solid spreads (spreading length pi/2 rho) and the spot together cross the spheres'
// resistance, and the gas's conductance is what those tubes add to the spot's, less the heat the spot's
// constriction field takes from the gas around it (never below the pair without its spot, and the excess over that
// weighted by (k_s - k_g)/k_s, so that k_s = k_f gives k_f with contacts too). The gap's Kennard jump by
// each tube's own gap, so vacuum, the transition regime and the continuum follow from the local gap.
// Liquid: the seed's pendular bridge (eqs. 14-18). Unequal solids: each tube sees each sphere's own k.
ConductionModelInfo face_model_info(const char* name, const char* summary, const char* source, const char* validity) {
  return {.name = name,
          .summary = summary,
          .source = source,
          .validity = validity,
          .has_gas_path = true,
          .has_liquid_path = true,
          .has_near_pairs = true,
          .resolves_interior = true,
          .uses_faces = true,
          .interior_note = "none: the tubes run through the solid from centre to face"};
}

class RadicalFace final : public ConductionModel {
 public:
  // spread: the calibrated spreading factor on the tubes' excess (radical_face), or none (face_tubes).
  explicit RadicalFace(bool spread, std::optional<conduction::SpreadingFactor> held = std::nullopt)
      : spread_(spread), held_(held) {}
  const ConductionModelInfo& info() const override {
    static const ConductionModelInfo calibrated = face_model_info(
        "radical_face",
        "H = 1/(1/(H_spot + C S) + R_spheres) + k_f A/(d+M) + C (E - S) - (the spot's shadow on the gas, "
        "at most what the spot adds; the contact's excess over the bare pair times (k_s - k_g)/k_s, k_g = k_f/(1 + "
        "M/d)); "
        "H_spot = 2 k_s a, R_spheres = "
        "1/(2 k_i R_i) + 1/(2 k_j R_j), E = integral over the face of (g(rho) - k_f/(d+M)) dA with g = 1/(r_i + "
        "(L_f + M)/k_f + r_j) per flux tube along the centre line (solid length min(L, pi rho/2) where the solid "
        "spreads), S its spreading part, C = C0 + C1 s + C2 s^2 (functions of k_s/k_f; s the face's share outside the "
        "shadows)",
        "tpdnet (issues 28, 36): two-point fluxes on the radical tessellation (voro++); C0, C1, C2 fitted on 18 "
        "tpdnet resolve unit cells and 3 periodic random beds within the Hashin-Shtrikman bounds "
        "(scripts/calibrate-radical-face.py, data/calibration/radical_face_fit.csv)",
        "any k_s/k_f, 3-D beds (box or periodic cells; a coaxial bed's region is its box); k_s = k_f gives k_f "
        "exactly; measured against tpdnet resolve: periodic random beds apart -2.7% to +0.02% (a held-out bed "
        "-2.4% to -0.1%), sc, bcc and fcc unit cells from c = 0.1 to gaps of 0.1% of R -3.5% to +9.6% (the "
        "dilute bcc and fcc cells the most), Kushch's values within 4.1%; each tube takes the gas's "
        "rarefaction by its own gap");
    static const ConductionModelInfo tubes = face_model_info(
        "face_tubes",
        "radical_face without its fitted factor (C = 1): its spreading tubes, contact spot and the spheres' "
        "resistance, the rest insulated flux tubes",
        "tpdnet (issue 28); the tubes alone, the calibration's baseline",
        "as radical_face; below on sc cells (their face prisms are the cells, the tubes' insulated sides a lower "
        "bound): -17% to 0% of the resolved k_eff; bcc and fcc -2% to +5%");
    return spread_ ? calibrated : tubes;
  }
  double solid_W_per_K(const PairGeometry& p, const PairSolids& s) const override {
    return conduction::contact_with_spheres_W_per_K(ConductionModel::solid_W_per_K(p, s), p.radius_i_m, p.radius_j_m,
                                                    s.conductivity_i_W_per_mK, s.conductivity_j_W_per_mK);
  }
  std::optional<conduction::FaceTubeNodes> pair_quadrature(const PairGeometry& p) const override {
    if (!p.face) return std::nullopt;
    return conduction::face_tube_nodes(*p.face, p.radius_i_m, p.radius_j_m, p.distance_m,
                                       conduction::radical_face_spreading_length_per_radius);
  }
  FluidConductance fluid_W_per_K(const PairGeometry& p, const PairSolids& s, const GasPath* gas,
                                 const LiquidPath* liquid, const BedContext&) const override {
    if (gas && !p.face)
      throw InternalError("radical_face", "the pair has no face (the model needs the bed's tessellation)");
    FluidConductance out;
    double r_lo = p.contact_radius_m;
    if (liquid) {
      const double r = std::min(p.radius_i_m, p.radius_j_m);
      const liquid::BridgeGeometry g = liquid::bridge_geometry(r, p.contact_radius_m, liquid->filling_angle_rad);
      out.liquid_W_per_K = liquid->conductivity_W_per_mK * g.liquid_area_m2 / g.liquid_length_m;
      r_lo = g.cap_radius_m;
    }
    if (gas && gas->conductivity_W_per_mK > 0.0 && p.face->area_m2 > 0.0) {
      const double ki = s.conductivity_i_W_per_mK, kj = s.conductivity_j_W_per_mK;
      const double spreading = conduction::radical_face_spreading_length_per_radius;
      // A dry contact's spot shadows the gas around it (a bridge's cap replaces the spot).
      const double shadowing_spot_m = liquid ? 0.0 : p.contact_radius_m;
      const conduction::FaceTubes t = conduction::face_tubes_W_per_K(
          *p.face, p.radius_i_m, p.radius_j_m, p.distance_m, r_lo, ki, kj, gas->conductivity_W_per_mK,
          gas->jump_distance_m, spreading, shadowing_spot_m, p.face_nodes, p.face_columns);
      double factor = 1.0;
      if (spread_) {
        const conduction::SpreadingFactor C = held_ ? *held_
                                                    : conduction::radical_face_spreading_factor(
                                                          s.pair_conductivity_W_per_mK() / gas->conductivity_W_per_mK);
        const double share = t.outside_shadows_m2 / p.face->area_m2;
        factor = C.base + (C.per_outside_share + C.per_outside_share_squared * share) * share;
      }
      // The spreading tubes and the contact spot draw their heat through the spheres: together in series with
      // the spheres' own resistance; the gas's share is what it adds to the spot's conductance.
      const double spot = ConductionModel::solid_W_per_K(p, s);
      const double H_c = solid_W_per_K(p, s);  // the spot with the spheres in series
      auto gas_of = [&](const conduction::FaceTubes& tubes, double spot_W_per_K, double H_spot) {
        const double near = spot_W_per_K + factor * tubes.spreading_excess_W_per_K;
        const double with_spheres =
            near > 0.0 ? conduction::contact_with_spheres_W_per_K(near, p.radius_i_m, p.radius_j_m, ki, kj)
                       : factor * tubes.spreading_excess_W_per_K;
        return tubes.uniform_W_per_K + factor * (tubes.excess_W_per_K - tubes.spreading_excess_W_per_K) + with_spheres -
               H_spot;
      };
      double gas_W_per_K = gas_of(t, spot, H_c);
      if (shadowing_spot_m > 0.0 && spot > 0.0) {
        // The spot's constriction field lowers the temperature difference the gas around it sees, by the share
        // of the pair's difference across the constriction (1/(2 k_s a) of 1/H_c). Yet a solid neck cannot
        // lower a bed's conductance (Rayleigh): the pair conducts at least what it would without the spot.
        gas_W_per_K -= H_c / spot * (t.spot_shadow_uniform_W_per_K + factor * t.spot_shadow_excess_W_per_K);
        const conduction::FaceTubes bare = conduction::face_tubes_W_per_K(
            *p.face, p.radius_i_m, p.radius_j_m, p.distance_m, 0.0, ki, kj, gas->conductivity_W_per_mK,
            gas->jump_distance_m, spreading, 0.0, p.face_nodes, p.face_columns);
        const double bare_W_per_K = gas_of(bare, 0.0, 0.0);
        gas_W_per_K = std::max(gas_W_per_K, bare_W_per_K - H_c);
        // A neck of the gas's own conductivity changes nothing, and at a low contrast a neck's excess over
        // the bare pair is first order in k_s - k_f; the spot's, whose shadow the face's edge cuts off, is
        // not (+0.1% of k_f at k_s = k_f on a random bed): the excess is weighted (contact_excess_weight).
        const double weight = contact_excess_weight(s.pair_conductivity_W_per_mK(), gas->conductivity_W_per_mK,
                                                    gas->jump_distance_m, p.distance_m);
        gas_W_per_K = bare_W_per_K - H_c + weight * (gas_W_per_K + H_c - bare_W_per_K);
      }
      out.gas_W_per_K = std::max(0.0, gas_W_per_K);
    }
    return out;
  }

 private:
  bool spread_ = true;
  std::optional<conduction::SpreadingFactor> held_;  // instead of the table
};

}  // namespace

std::unique_ptr<const ConductionModel> make_radical_face_model() { return std::make_unique<RadicalFace>(true); }
std::unique_ptr<const ConductionModel> make_face_tubes_model() { return std::make_unique<RadicalFace>(false); }
std::unique_ptr<const ConductionModel> make_radical_face_model(double factor_base, double factor_per_outside_share,
                                                               double factor_per_outside_share_squared) {
  return std::make_unique<RadicalFace>(
      true, conduction::SpreadingFactor{factor_base, factor_per_outside_share, factor_per_outside_share_squared});
}

}  // namespace tpdnet
