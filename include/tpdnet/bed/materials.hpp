// Material properties (SI units): solids, gases and liquids, read from TOML tables such as
// data/materials.toml and data/fluids.toml.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace tpdnet {

struct Solid {
  std::string name;
  std::string description;
  double density_kg_per_m3 = 0.0;
  double poisson_ratio = 0.0;
  double youngs_modulus_Pa = 0.0;
  double conductivity_W_per_mK = 0.0;
  double heat_capacity_J_per_kgK = 0.0;
  double friction_coefficient = 0.0;
  std::map<std::string, std::string> sources;  // property name -> where the value comes from
};

// A property tabulated against temperature, interpolated linearly; an error outside the table.
struct TemperatureTable {
  std::vector<double> T_K;
  std::vector<double> value;
  double at(double T_K, const std::string& what) const;
};

struct Gas {
  std::string name;
  double molar_mass_kg_per_mol = 0.0;
  double molecular_diameter_m = 0.0;  // hard-sphere diameter for the mean free path
  double prandtl = 0.0;
  double heat_capacity_ratio = 0.0;  // gamma = c_p / c_v
  double heat_capacity_J_per_kgK = 0.0;
  double accommodation = 0.0;  // thermal accommodation coefficient; 0 when none is on record
  TemperatureTable conductivity_W_per_mK;
  std::map<std::string, std::string> sources;
};

struct Liquid {
  std::string name;
  double density_kg_per_m3 = 0.0;
  double surface_tension_N_per_m = 0.0;
  TemperatureTable conductivity_W_per_mK;
  std::map<std::string, std::string> sources;
};

// Materials a scene defines for itself, in the format of the data files.
struct MaterialTables {
  std::vector<Solid> solids;
  std::vector<Gas> gases;
  std::vector<Liquid> liquids;
  bool empty() const { return solids.empty() && gases.empty() && liquids.empty(); }
};

class MaterialLibrary {
 public:
  // The tables compiled into the library from data/materials.toml and data/fluids.toml.
  static MaterialLibrary builtin();
  // Parses tables in the format of those files ([solid.NAME], [gas.NAME], [liquid.NAME]);
  // `source_name` is used in error messages.
  static MaterialLibrary from_toml(std::string_view text, const std::string& source_name);
  // Adds the tables of another file.
  void add_toml(std::string_view text, const std::string& source_name);
  // Adds (or replaces) entries.
  void add(const MaterialTables& tables);
  void add(const Solid& solid) { solids_[solid.name] = solid; }

  // Each throws tpdnet::Error naming the known entries when `name` is unknown.
  const Solid& solid(std::string_view name) const;
  const Gas& gas(std::string_view name) const;
  const Liquid& liquid(std::string_view name) const;
  bool has_solid(std::string_view name) const;
  bool has_gas(std::string_view name) const;
  std::vector<std::string> solid_names() const;
  std::vector<std::string> gas_names() const;
  std::vector<std::string> liquid_names() const;

 private:
  std::map<std::string, Solid, std::less<>> solids_;
  std::map<std::string, Gas, std::less<>> gases_;
  std::map<std::string, Liquid, std::less<>> liquids_;
};

}  // namespace tpdnet
