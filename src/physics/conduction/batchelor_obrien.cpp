// batchelor_obrien: Batchelor & O'Brien's asymptotic pair conductance for k_s/k_f >> 1 (MODELS.md section 4).
#include <algorithm>

#include "tpdnet/physics/conduction_formulas.hpp"
#include "tpdnet/physics/conduction_model.hpp"

namespace tpdnet {

namespace {

// The pair's total conductance (conduction_formulas.hpp) is split into the contact spot 2 k_s a (its
// large-beta limit, the solid path) and the rest (the gas near the contact, the gas path). In vacuum only
// the contact spot remains. Pairs apart count while h < 0.5 r_eff (beyond it ln(1 + xi^2 r_eff/h) < 0.7).
class BatchelorObrien final : public ConductionModel {
 public:
  static constexpr double cutoff_ratio = 0.5;
  const ConductionModelInfo& info() const override {
    static const ConductionModelInfo i{
        .name = "batchelor_obrien",
        .summary =
            "touching: pi k_f r_eff (0.17 beta^2 + ln alpha^2) .. (2 beta/pi - 2 ln beta + ln alpha^2); apart: "
            "pi k_f r_eff ln alpha^2 .. ln(1 + xi^2 r_eff/h)",
        .source =
            "Batchelor & O'Brien, Proc. R. Soc. A 355 (1977) 313 (as in Kratos batchelor_obrien_complete and "
            "Peeketi's RN model code)",
        .validity =
            "asymptotes for k_s/k_f >> 1: k_s/k_f >= 100 (measured within the Hashin-Shtrikman bounds on sc, fcc and "
            "the "
            "shipped DEM bed from there on; fcc leaves them at 50); at k_s/k_f ~ 7 ln alpha^2 is not large",
        .has_gas_path = true,
        .has_near_pairs = true,
        .resolves_interior = true,
        .interior_note = "none: the asymptotes already contain the conduction inside the spheres"};
    return i;
  }
  FluidConductance fluid_W_per_K(const PairGeometry& p, const PairSolids& s, const GasPath* gas, const LiquidPath*,
                                 const BedContext&) const override {
    FluidConductance out;
    if (!gas) return out;
    const double r_eff = 2.0 * p.radius_i_m * p.radius_j_m / (p.radius_i_m + p.radius_j_m);
    const double k_s = s.pair_conductivity_W_per_mK();
    const double total =
        conduction::batchelor_obrien_W_per_K(r_eff, p.gap_m(), p.contact_radius_m, k_s, gas->conductivity_W_per_mK);
    out.gas_W_per_K = std::max(0.0, total - ConductionModel::solid_W_per_K(p, s));
    return out;
  }
  double near_cutoff_gap_m(double Ri, double Rj) const override { return cutoff_ratio * 2.0 * Ri * Rj / (Ri + Rj); }
  std::string validity_warning(double alpha) const override {
    return alpha >= 100.0 ? std::string() : range_warning("batchelor_obrien", alpha, 100.0);
  }
};

}  // namespace

std::unique_ptr<const ConductionModel> make_batchelor_obrien_model() { return std::make_unique<BatchelorObrien>(); }

}  // namespace tpdnet
