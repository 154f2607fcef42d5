// radical_face: pair conductances on the bed's radical (Laguerre) faces: flux tubes over the face in
// series through solid, gap and solid, the contact spot in parallel (issue 28; MODELS.md section 8).
#include <algorithm>
#include <cmath>

#include "tpdnet/error.hpp"
#include "tpdnet/physics/conduction_formulas.hpp"
#include "tpdnet/physics/conduction_model.hpp"
#include "tpdnet/physics/liquid_models.hpp"

namespace tpdnet {

namespace {

// Solid: the contact spot 2 k_s a. Gas: the flux tubes of conduction::face_tubes_W_per_K over the face
// outside the spot (or the bridge's cap), their excess over the uniform medium times the spreading factor
// (radical_face_spreading_factor); the gap's Kennard jump by each tube's own gap, so vacuum, the
// transition regime and the continuum follow from the local gap. Liquid: the seed's pendular bridge
// (eqs. 14-18). Unequal solids: each tube sees each sphere's own k.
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
  explicit RadicalFace(bool spread) : spread_(spread) {}
  const ConductionModelInfo& info() const override {
    static const ConductionModelInfo calibrated = face_model_info(
        "radical_face",
        "H = 2 k_s a + [k_f A/(d+M) + C(k_s/k_f) integral over the face of (g(rho) - k_f/(d+M)) dA], g = "
        "1/(L_i/k_i + (L_f + M)/k_f + L_j/k_j) per flux tube along the centre line",
        "tpdnet (issue 28): two-point fluxes on the radical tessellation (voro++); spreading factor C "
        "calibrated on tpdnet resolve unit cells (scripts/calibrate-radical-face.py, "
        "data/calibration/radical_face.csv)",
        "any k_s/k_f, 3-D beds (box or periodic cells; a coaxial bed's region is its box); k_s = k_f gives k_f "
        "exactly; measured against tpdnet resolve: bcc and fcc unit cells -2% to +9%, sc -16% to 0%, the "
        "shipped DEM bed (glass, air 10 MPa) -6%; each tube takes the gas's rarefaction by its own gap");
    static const ConductionModelInfo tubes = face_model_info(
        "face_tubes",
        "radical_face without its spreading factor (C = 1): H = 2 k_s a + integral over the face of g(rho) dA, "
        "insulated flux tubes",
        "tpdnet (issue 28); the tubes alone, the calibration's baseline",
        "as radical_face; a lower bound on sc cells (their face prisms are the cells): -22% to 0% of the resolved "
        "k_eff; bcc and fcc -9% to +5%");
    return spread_ ? calibrated : tubes;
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
      const conduction::FaceTubes t = conduction::face_tubes_W_per_K(
          *p.face, p.radius_i_m, p.radius_j_m, p.distance_m, r_lo, s.conductivity_i_W_per_mK, s.conductivity_j_W_per_mK,
          gas->conductivity_W_per_mK, gas->jump_distance_m);
      const double alpha = s.pair_conductivity_W_per_mK() / gas->conductivity_W_per_mK;
      const double factor = spread_ ? conduction::radical_face_spreading_factor(alpha) : 1.0;
      out.gas_W_per_K = std::max(0.0, t.uniform_W_per_K + factor * t.excess_W_per_K);
    }
    return out;
  }

 private:
  bool spread_ = true;
};

}  // namespace

std::unique_ptr<const ConductionModel> make_radical_face_model() { return std::make_unique<RadicalFace>(true); }
std::unique_ptr<const ConductionModel> make_face_tubes_model() { return std::make_unique<RadicalFace>(false); }

}  // namespace tpdnet
