// Conduction models: one evaluator type per named model (vargas2002, voronoi_core, gap_integral, ...)
// giving the solid-contact, gas and liquid conductance of one pair of spheres. Chosen by name from the
// registry; each model's formula, source and validity range live in its own file under
// src/physics/conduction/. SI units; conductances in W/K.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tpdnet/physics/face_shape.hpp"
#include "tpdnet/physics/face_tube_nodes.hpp"

namespace tpdnet {

// One pair of spheres as the models see it.
struct PairGeometry {
  double radius_i_m = 0.0;
  double radius_j_m = 0.0;
  double distance_m = 0.0;          // centre distance d
  double contact_radius_m = 0.0;    // Hertz contact radius a from the normal force (0 when apart)
  const FaceShape* face = nullptr;  // the pair's radical face, for the models that use faces (else null)
  // The face's quadrature points from this model's pair_quadrature, kept for many queries (else null).
  const conduction::FaceTubeNodes* face_nodes = nullptr;
  // With them, this pair's columns from the last query, which the model may re-use and rewrite (else null).
  conduction::FaceTubeColumns* face_columns = nullptr;
  double gap_m() const { return distance_m - radius_i_m - radius_j_m; }  // h (negative: overlap)
};

struct PairSolids {
  double conductivity_i_W_per_mK = 0.0;
  double conductivity_j_W_per_mK = 0.0;
  double pair_conductivity_W_per_mK() const;  // 2 k_i k_j / (k_i + k_j)
};

// The interstitial gas: continuum conductivity and Kennard's temperature-jump distance M (the gap
// conducts k_f / (gap + M) per unit area).
struct GasPath {
  double conductivity_W_per_mK = 0.0;
  double jump_distance_m = 0.0;
};

// A pendular bridge (seed eqs. 14-18) at a touching pair.
struct LiquidPath {
  double conductivity_W_per_mK = 0.0;
  double filling_angle_rad = 0.0;
};

// What a model may need from the bed as a whole.
struct BedContext {
  double porosity = 0.4;  // of the bed's region (see bed_porosity)
};

// The gas (and liquid) conductance of one pair, in W/K.
struct FluidConductance {
  double gas_W_per_K = 0.0;
  double liquid_W_per_K = 0.0;
};

enum class InteriorModel { none, cylinder };
InteriorModel interior_model_from_string(std::string_view name);  // "none" | "cylinder"
std::string to_string(InteriorModel model);

// Which heat paths a model has, and where it holds.
struct ConductionModelInfo {
  std::string name;
  std::string summary;   // the formula in one line
  std::string source;    // the publication (and the code it was read from)
  std::string validity;  // the range of k_s/k_f, gap and load where it holds
  bool has_solid_path = true;
  bool has_gas_path = false;
  bool has_liquid_path = false;
  bool has_near_pairs = false;     // apart pairs carry gas (near_cutoff_gap_m > 0)
  bool resolves_interior = false;  // the formula itself holds the conduction inside the spheres
  // The pairs are the bed's radical-tessellation neighbours, each with its face (PairGeometry::face);
  // near_cutoff_gap_m is then unused.
  bool uses_faces = false;
  InteriorModel default_interior = InteriorModel::none;
  std::string interior_note;  // why this default
};

class ConductionModel {
 public:
  virtual ~ConductionModel() = default;
  virtual const ConductionModelInfo& info() const = 0;
  // Solid-solid conductance through the contact spot; 0 for pairs apart. By default the flux through a
  // small circular contact between two half-spaces, H_c = 2 k_s a (the seed's eq. 2; Batchelor & O'Brien).
  virtual double solid_W_per_K(const PairGeometry& pair, const PairSolids& solids) const;
  // Gas (and, at touching pairs with a bridge, liquid) conductance. Models without a gas path are
  // never asked (the scene refuses a gas for them). Throws tpdnet::Error outside the model's geometry.
  virtual FluidConductance fluid_W_per_K(const PairGeometry& pair, const PairSolids& solids, const GasPath* gas,
                                         const LiquidPath* liquid, const BedContext& bed) const;
  // Pairs whose surface gap is below this carry gas as near neighbours (0: touching pairs only).
  virtual double near_cutoff_gap_m(double radius_i_m, double radius_j_m) const;
  // A note for the run's warnings when the scene lies outside the model's validity (empty: none).
  virtual std::string validity_warning(double solid_to_fluid_ratio) const;
  // The geometry-only work on a pair's face that its fluid_W_per_K can be given back (PairGeometry::face_nodes)
  // at every later query of the same bed (a sweep, the Python Model): none for the models without faces.
  virtual std::optional<conduction::FaceTubeNodes> pair_quadrature(const PairGeometry&) const { return std::nullopt; }
};

// The particle's own resistance in series (MODELS.md section 1; Peeketi et al., Fusion Eng. Des. 130
// (2018) 80): a solid cylinder of radius xi r_eff and length R_i per particle,
//   C_s,i = pi k_s,i (xi r_eff)^2 / R_i,  r_eff = 2 R_i R_j / (R_i + R_j),  xi = 0.71.
inline constexpr double interior_cylinder_xi = 0.71;
double interior_cylinder_W_per_K(double conductivity_W_per_mK, double radius_m, double other_radius_m);
// 1 / (1/C_i + 1/H + 1/C_j), 0 when H is 0.
double in_series_W_per_K(double conductance_W_per_K, double interior_i_W_per_K, double interior_j_W_per_K);

// "MODEL holds for k_s/k_f >= MIN (tpdnet models); at k_s/k_f = ALPHA it is outside its range".
std::string range_warning(const std::string& model, double solid_to_fluid_ratio, double min_ratio);

// [conduction] model = "auto", the default: radical_face on a 3-D bed, the seed's vargas2002 on a bed one
// particle deep, which has no 3-D tessellation (docs/models.md, "The default model": what decided it).
inline constexpr std::string_view auto_conduction_model = "auto";
// The model `name` stands for on a bed of `dimension` (2 or 3): itself, unless it is "auto".
std::string conduction_model_for(std::string_view name, int dimension);

// The registry: the known models in the order `tpdnet models` lists them.
std::vector<std::string> conduction_model_names();
// Throws tpdnet::Error listing the known names.
std::unique_ptr<const ConductionModel> make_conduction_model(std::string_view name);
// radical_face with its spreading factor held at C = base + per_outside_share * s + per_outside_share_squared
// * s^2 (s: the face's share outside the shadows) at every contrast instead of the calibrated table ([conduction]
// face_factor_base, face_factor_outside and face_factor_outside_squared: for calibration and sensitivity studies).
std::unique_ptr<const ConductionModel> make_radical_face_model(double factor_base, double factor_per_outside_share,
                                                               double factor_per_outside_share_squared = 0.0);

}  // namespace tpdnet
