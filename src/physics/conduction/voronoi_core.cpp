// voronoi_core: isothermal cores in Voronoi cells (Cheng, Yu & Zulli, Chem. Eng. Sci. 54 (1999) 4199).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "tpdnet/physics/conduction_formulas.hpp"
#include "tpdnet/physics/conduction_model.hpp"

namespace tpdnet {

namespace {

// Solid: the contact spot 2 k_s a in parallel. Gas: core to core through the shell and the gas of the
// double cone on the shared Voronoi face (MODELS.md section 2), core radius 0.5 R, face radius by the
// porosity rule 0.56 R (1 - e)^(-1/3), pairs apart counted while h < 1.0 R. The gas's temperature jump
// (the seed's Kennard M) enters each ray at the sphere's surface (conduction_formulas.hpp). Unequal
// spheres: the equal-sphere formula at the pair's mean radius (Chen et al. 2019 give the unequal form;
// not implemented). Overlapping pairs: the cone's
// contact circle is the larger of Hertz's and the geometric overlap's (so that A - B c1 stays positive).
class VoronoiCore final : public ConductionModel {
 public:
  static constexpr double core_ratio = 0.5;
  static constexpr double cutoff_ratio = 1.0;
  const ConductionModelInfo& info() const override {
    static const ConductionModelInfo i{
        .name = "voronoi_core",
        .summary =
            "H = 2 k_s a + (pi/B) ln[(A - B c0)/(A - B c1)], isothermal core 0.5 R, Voronoi face by the porosity rule",
        .source =
            "Cheng, Yu & Zulli, Chem. Eng. Sci. 54 (1999) 4199; face rule Yang, Zou & Yu, Phys. Rev. E 65 (2002) "
            "041302",
        .validity =
            "k_s/k_f >= 30 (the core is isothermal only for k_s >> k_f; measured within the Hashin-Shtrikman bounds on "
            "sc, fcc and the shipped DEM bed from there on; at 10 the bed is 2.5% under the lower bound); near-equal "
            "spheres; pairs apart while h < 1.0 R",
        .has_gas_path = true,
        .has_near_pairs = true,
        .resolves_interior = true,
        .interior_note = "none: the solid shell between core and surface is the model's own interior resistance"};
    return i;
  }
  FluidConductance fluid_W_per_K(const PairGeometry& p, const PairSolids& s, const GasPath* gas, const LiquidPath*,
                                 const BedContext& bed) const override {
    FluidConductance out;
    if (!gas) return out;
    const double R = 0.5 * (p.radius_i_m + p.radius_j_m);
    const double D = 0.5 * p.distance_m;
    const double a = std::max(p.contact_radius_m, conduction::overlap_circle_radius_m(R, R, p.distance_m));
    const double r_f = conduction::voronoi_face_radius_m(R, bed.porosity);
    // The harmonic mean of unlike solids stands for k_s in the shell.
    out.gas_W_per_K = conduction::voronoi_core_W_per_K(R, D, a, r_f, core_ratio * R, s.pair_conductivity_W_per_mK(),
                                                       gas->conductivity_W_per_mK, gas->jump_distance_m);
    return out;
  }
  double near_cutoff_gap_m(double Ri, double Rj) const override { return cutoff_ratio * 0.5 * (Ri + Rj); }
  std::string validity_warning(double alpha) const override {
    return alpha >= 30.0 ? std::string() : range_warning("voronoi_core", alpha, 30.0);
  }
};

}  // namespace

std::unique_ptr<const ConductionModel> make_voronoi_core_model() { return std::make_unique<VoronoiCore>(); }

}  // namespace tpdnet
