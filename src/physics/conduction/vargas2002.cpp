// vargas2002: the seed's network (Vargas & McCarthy, Int. J. Heat Mass Transfer 45 (2002), eqs. 2-18).
#include <algorithm>

#include "tpdnet/physics/conduction_model.hpp"
#include "tpdnet/physics/gas_models.hpp"
#include "tpdnet/physics/liquid_models.hpp"

namespace tpdnet {

namespace {

// Solid: H_c = 2 k_s a (eq. 2). Gas: H_g = k_g* A_g / l_g with the averaged lens A_g, l_g of eqs. 8-9
// and Kennard's k_g* = k_g / (1 + M / l_g) (eqs. 10-13), at touching pairs only. Liquid: the pendular
// bridge H_l = k_l A_l / l_l and the gas outside it (eqs. 14-18, DESIGN.md 3.3). r is the smaller radius.
class Vargas2002 final : public ConductionModel {
 public:
  const ConductionModelInfo& info() const override {
    static const ConductionModelInfo i{
        .name = "vargas2002",
        .summary =
            "H_c = 2 k_s a; H_g = k_g* A_g / l_g (averaged lens, Kennard jump); H_l = k_l A_l / l_l (pendular bridge)",
        .source = "Vargas & McCarthy, Int. J. Heat Mass Transfer 45 (2002), eqs. 2-18 (the seed)",
        .validity =
            "Bi = 2a/(pi r) << 1 and k_s/k_f large: no resistance inside the particle, no gas between pairs apart; "
            "leaves the Hashin-Shtrikman upper bound at small k_s/k_f (measured on the shipped DEM bed: 3x above it "
            "for glass in "
            "helium, k_s/k_f = 7; within it for glass in air, 40); a warning says so",
        .has_gas_path = true,
        .has_liquid_path = true,
        .interior_note = "none: the seed has no interior resistance"};
    return i;
  }
  FluidConductance fluid_W_per_K(const PairGeometry& p, const PairSolids&, const GasPath* gas, const LiquidPath* liquid,
                                 const BedContext&) const override {
    FluidConductance out;
    const double r = std::min(p.radius_i_m, p.radius_j_m), a = p.contact_radius_m;
    if (liquid) {
      const liquid::BridgeGeometry g = liquid::bridge_geometry(r, a, liquid->filling_angle_rad);
      out.liquid_W_per_K = liquid->conductivity_W_per_mK * g.liquid_area_m2 / g.liquid_length_m;
      if (gas)
        out.gas_W_per_K =
            gas::rarefied_conductivity_W_per_mK(gas->conductivity_W_per_mK, gas->jump_distance_m, g.gas_length_m) *
            g.gas_area_m2 / g.gas_length_m;
    } else if (gas) {
      out.gas_W_per_K = gas::dry_conductance_W_per_K(r, a, gas->conductivity_W_per_mK, gas->jump_distance_m);
    }
    return out;
  }
};

}  // namespace

std::unique_ptr<const ConductionModel> make_vargas2002_model() { return std::make_unique<Vargas2002>(); }

}  // namespace tpdnet
