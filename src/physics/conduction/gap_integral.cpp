// gap_integral: the solid contact 2 k_s a plus the gas gap integrated over the lens (MODELS.md section 3),
// with the particle interior in series on the gas path by default (MODELS.md section 1).
#include <algorithm>
#include <cmath>

#include "tpdnet/physics/conduction_formulas.hpp"
#include "tpdnet/physics/conduction_model.hpp"
#include "tpdnet/physics/liquid_models.hpp"

namespace tpdnet {

namespace {

// Gas: H_g = integral from a to r_up of 2 pi r k_f / (gap(r) + M) dr (the rigorous form of the seed's
// averaged lens), r_up where a fluid layer of delta R_max = 0.4 R_max around the larger sphere ends
// (Kratos ThermalDEM `surrounding_layer`; MFiX uses 0.2); pairs apart count while h < delta R_max. A
// minimum gap S = 2.75e-8 m (Kratos) stands in for M where M is smaller (a near-continuum gas), so the
// integrand stays finite at a = 0. A touching pair is two spheres flattened to the contact circle of
// radius a (centre distance sqrt(R_i^2 - a^2) + sqrt(R_j^2 - a^2)), so the gap opens from zero at its rim
// and a larger load narrows it everywhere. With a pendular bridge (seed eqs. 14-18) the liquid fills the lens
// out to r_cap = r sin(phi) and the gas is integrated from r_cap.
class GapIntegral final : public ConductionModel {
 public:
  static constexpr double layer_ratio = 0.4;
  static constexpr double minimum_gap_m = 2.75e-8;
  const ConductionModelInfo& info() const override {
    static const ConductionModelInfo i{
        .name = "gap_integral",
        .summary = "H = 2 k_s a + [integral_a^r_up 2 pi r k_f/(gap(r) + M) dr in series with the interior cylinders]",
        .source =
            "gas lens: Rong & Horio 1999, Morris et al., Int. J. Heat Mass Transfer 89 (2015) 1277 (Kratos "
            "surrounding_layer, MFiX-DEM); interior: Peeketi et al., Fusion Eng. Des. 130 (2018) 80",
        .validity =
            "k_s/k_f >= 30 (measured within the Hashin-Shtrikman bounds on sc, fcc and the shipped DEM bed from there "
            "on; below, the lumped interior cylinder and the overlapping lenses of close neighbours leave them); fluid "
            "layer 0.4 R_max, pairs apart while h < 0.4 R_max",
        .has_gas_path = true,
        .has_liquid_path = true,
        .has_near_pairs = true,
        .default_interior = InteriorModel::cylinder,
        .interior_note = "cylinder: the gas lens alone has nothing in series for the heat's way through the particle"};
    return i;
  }
  FluidConductance fluid_W_per_K(const PairGeometry& p, const PairSolids&, const GasPath* gas, const LiquidPath* liquid,
                                 const BedContext&) const override {
    FluidConductance out;
    double r_lo = p.contact_radius_m;
    const bool touching = p.contact_radius_m > 0.0 || p.gap_m() <= 0.0;
    const double a = p.contact_radius_m;
    const double d =
        touching ? std::sqrt(p.radius_i_m * p.radius_i_m - a * a) + std::sqrt(p.radius_j_m * p.radius_j_m - a * a)
                 : p.distance_m;
    if (liquid) {
      const double r = std::min(p.radius_i_m, p.radius_j_m);
      const liquid::BridgeGeometry g = liquid::bridge_geometry(r, p.contact_radius_m, liquid->filling_angle_rad);
      out.liquid_W_per_K = liquid->conductivity_W_per_mK * g.liquid_area_m2 / g.liquid_length_m;
      r_lo = g.cap_radius_m;
    }
    if (gas) {
      const double r_up = conduction::fluid_layer_radius_m(p.radius_i_m, p.radius_j_m, d, layer_ratio);
      out.gas_W_per_K =
          conduction::gas_gap_W_per_K(p.radius_i_m, p.radius_j_m, d, r_lo, r_up, gas->conductivity_W_per_mK,
                                      std::max(gas->jump_distance_m, minimum_gap_m));
    }
    return out;
  }
  double near_cutoff_gap_m(double Ri, double Rj) const override { return layer_ratio * std::max(Ri, Rj); }
  std::string validity_warning(double alpha) const override {
    return alpha >= min_ratio ? std::string() : range_warning("gap_integral", alpha, min_ratio);
  }
  static constexpr double min_ratio = 30.0;
};

}  // namespace

std::unique_ptr<const ConductionModel> make_gap_integral_model() { return std::make_unique<GapIntegral>(); }

}  // namespace tpdnet
