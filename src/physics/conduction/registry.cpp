// The conduction-model registry (one line per model) and what every model shares: the defaults of the
// evaluator interface and the particle interior in series (MODELS.md section 1).
#include <cstdio>
#include <numbers>

#include "tpdnet/base/error.hpp"
#include "tpdnet/physics/conduction_model.hpp"

namespace tpdnet {

// Each model's factory lives in its own file.
std::unique_ptr<const ConductionModel> make_vargas2002_model();
std::unique_ptr<const ConductionModel> make_voronoi_core_model();
std::unique_ptr<const ConductionModel> make_gap_integral_model();
std::unique_ptr<const ConductionModel> make_batchelor_obrien_model();
std::unique_ptr<const ConductionModel> make_liggghts_model();
std::unique_ptr<const ConductionModel> make_lammps_radius_model();
std::unique_ptr<const ConductionModel> make_radical_face_model();
std::unique_ptr<const ConductionModel> make_face_tubes_model();

namespace {

struct Entry {
  const char* name;
  std::unique_ptr<const ConductionModel> (*make)();
};

constexpr Entry registry[] = {
    {"vargas2002", make_vargas2002_model},     {"voronoi_core", make_voronoi_core_model},
    {"gap_integral", make_gap_integral_model}, {"batchelor_obrien", make_batchelor_obrien_model},
    {"liggghts", make_liggghts_model},         {"lammps_radius", make_lammps_radius_model},
    {"radical_face", make_radical_face_model}, {"face_tubes", make_face_tubes_model},
};

}  // namespace

std::vector<std::string> conduction_model_names() {
  std::vector<std::string> names;
  for (const auto& e : registry) names.emplace_back(e.name);
  return names;
}

std::string conduction_model_for(std::string_view name, int dimension) {
  if (name != auto_conduction_model) return std::string(name);
  return dimension == 3 ? "radical_face" : "vargas2002";
}

std::unique_ptr<const ConductionModel> make_conduction_model(std::string_view name) {
  std::string known;
  for (const auto& e : registry) {
    if (name == e.name) return e.make();
    known += (known.empty() ? "" : ", ") + std::string(e.name);
  }
  throw Error("conduction model \"" + std::string(name) + "\"",
              "unknown model (known: " + std::string(auto_conduction_model) + ", " + known + ")");
}

double PairSolids::pair_conductivity_W_per_mK() const {
  const double ki = conductivity_i_W_per_mK, kj = conductivity_j_W_per_mK;
  return ki + kj > 0.0 ? 2.0 * ki * kj / (ki + kj) : 0.0;
}

FluidConductance ConductionModel::fluid_W_per_K(const PairGeometry&, const PairSolids&, const GasPath*,
                                                const LiquidPath*, const BedContext&) const {
  return {};
}

double ConductionModel::solid_W_per_K(const PairGeometry& p, const PairSolids& s) const {
  return 2.0 * s.pair_conductivity_W_per_mK() * p.contact_radius_m;
}

double ConductionModel::near_cutoff_gap_m(double, double) const { return 0.0; }

std::string ConductionModel::validity_warning(double) const { return {}; }

std::string range_warning(const std::string& model, double alpha, double min_ratio) {
  char buf[160];
  std::snprintf(buf, sizeof buf, " holds for k_s/k_f >= %g (tpdnet models); at k_s/k_f = %.3g it is outside its range",
                min_ratio, alpha);
  return model + buf;
}

InteriorModel interior_model_from_string(std::string_view name) {
  if (name == "none") return InteriorModel::none;
  if (name == "cylinder") return InteriorModel::cylinder;
  throw Error("interior \"" + std::string(name) + "\"", "unknown choice (known: none, cylinder)");
}

std::string to_string(InteriorModel model) { return model == InteriorModel::none ? "none" : "cylinder"; }

double interior_cylinder_W_per_K(double k_s, double R, double R_other) {
  const double r_eff = 2.0 * R * R_other / (R + R_other);
  const double rc = interior_cylinder_xi * r_eff;
  return std::numbers::pi * k_s * rc * rc / R;
}

double in_series_W_per_K(double H, double Ci, double Cj) {
  if (!(H > 0.0)) return 0.0;
  return 1.0 / (1.0 / Ci + 1.0 / H + 1.0 / Cj);
}

}  // namespace tpdnet
