// Result output: the machine-readable JSON result, a human summary, and a per-particle CSV.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tpdnet/run/keff_tensor.hpp"
#include "tpdnet/run/run.hpp"
#include "tpdnet/scene/scene.hpp"
#include "tpdnet/scene/scene_keys.hpp"

namespace tpdnet {

// The scene as parsed: every key of the options schema (scene_keys) by section, defaults filled in,
// null for an optional key left out; plus its source and the materials it defines.
nlohmann::json scene_to_json(const Scene& scene);
// One key's value as JSON (null when left out).
nlohmann::json scene_value_to_json(const SceneValue& value);
// What a DEM settling run did (steps, criteria reached, softening, fraction, coordination).
nlohmann::json dem_summary_to_json(const dem::DemSummary& summary);
// The result of a run (keys are a contract; see docs/results.md "Result JSON").
nlohmann::json result_to_json(const Scene& scene, const RunResult& result);
// A few lines for a person.
std::string summary_text(const Scene& scene, const RunResult& result);
// A periodic cell's k_eff tensor (run --tensor): the matrix by rows (flux along b, gradient along a), the
// eigenvalues of its symmetric part, the anisotropy and the asymmetry; and its lines of the summary.
nlohmann::json tensor_to_json(const KeffTensor& tensor);
std::string tensor_summary_text(const KeffTensor& tensor);
nlohmann::json fluid_to_json(const FluidReport& fluid);
nlohmann::json correlations_to_json(const CorrelationReport& correlations);
// Every particle kept in the network, in input row order (`particle` is the input row).
struct ParticleTable {
  std::vector<int> particle;
  std::vector<Vec3> position_m;
  std::vector<double> radius_m;
  std::vector<std::string> role;  // hot | cold | free
  std::vector<double> temperature_K;
};
ParticleTable particle_table(const RunResult& result);
// Every pair of the network by input rows (i < j): the contacts, then near pairs apart (gap_m > 0).
struct PairTable {
  std::vector<int> i, j;
  std::vector<double> force_N, contact_radius_m, H_contact_W_per_K, H_gas_W_per_K, H_liquid_W_per_K, gap_m;
};
PairTable pair_table(const RunResult& result);
// pair_table as `i,j,force_N,contact_radius_m,H_contact_W_per_K,H_gas_W_per_K,H_liquid_W_per_K,gap_m`.
void write_contacts_csv(const RunResult& result, const std::filesystem::path& path);
// particle_table as `particle,x_m,y_m,z_m,radius_m,role,temperature_K`.
void write_temperatures_csv(const RunResult& result, const std::filesystem::path& path);

}  // namespace tpdnet
