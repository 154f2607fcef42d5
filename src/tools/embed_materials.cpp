// Build-time tool: reads data/materials.toml and data/fluids.toml through the library's own readers (every
// check they make applies) and writes them as a C++ source of literal tables, so that a run does not parse
// TOML for its built-in materials (toml11 took 5 ms for the two files, about an eighth of a 1e4-sphere run).
//   tpdnet_embed_materials MATERIALS.toml FLUIDS.toml OUTPUT.cpp
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "base/atomic_file.hpp"
#include "base/input_file.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/bed/materials.hpp"

namespace {

using namespace tpdnet;

std::string read_file(const char* path) {
  detail::require_input_file(path, "material table");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A string as a raw literal (the delimiter must not occur in it).
std::string text(const std::string& s) {
  const std::string delim = "tpdnet_material";
  if (s.find(")" + delim + "\"") != std::string::npos) throw Error("embed_materials", "text holds the delimiter");
  return "R\"" + delim + "(" + s + ")" + delim + "\"";
}

// A double that reads back to the same value.
std::string number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string numbers(const std::vector<double>& v) {
  std::string out = "{";
  for (std::size_t k = 0; k < v.size(); ++k) out += (k ? ", " : "") + number(v[k]);
  return out + "}";
}

std::string sources(const std::map<std::string, std::string>& m) {
  std::string out = "{";
  for (const auto& [key, value] : m) out += "\n       {" + text(key) + ", " + text(value) + "},";
  return out + "}";
}

std::string table(const TemperatureTable& t) {
  std::string out = "{";
  out += numbers(t.T_K);
  out += ", ";
  out += numbers(t.value);
  return out + "}";
}

// Designated initializers: a field renamed or reordered in materials.hpp stops the build instead of
// shifting values; a field added keeps its default until this tool writes it.
std::string generate(const MaterialLibrary& lib) {
  std::string out =
      "// Generated at build time by src/tools/embed_materials.cpp from data/materials.toml and data/fluids.toml;\n"
      "// do not edit.\n#include \"tpdnet/bed/materials.hpp\"\n\nnamespace tpdnet {\n\n"
      "MaterialLibrary MaterialLibrary::builtin() {\n  MaterialTables t;\n";
  for (const auto& name : lib.solid_names()) {
    const Solid& s = lib.solid(name);
    out += "  t.solids.push_back(Solid{.name = " + text(s.name) + ",\n    .description = " + text(s.description) +
           ",\n    .density_kg_per_m3 = " + number(s.density_kg_per_m3) +
           ", .poisson_ratio = " + number(s.poisson_ratio) + ", .youngs_modulus_Pa = " + number(s.youngs_modulus_Pa) +
           ",\n    .conductivity_W_per_mK = " + number(s.conductivity_W_per_mK) +
           ", .heat_capacity_J_per_kgK = " + number(s.heat_capacity_J_per_kgK) +
           ", .friction_coefficient = " + number(s.friction_coefficient) + ",\n    .sources = " + sources(s.sources) +
           "});\n";
  }
  for (const auto& name : lib.gas_names()) {
    const Gas& g = lib.gas(name);
    out += "  t.gases.push_back(Gas{.name = " + text(g.name) +
           ", .molar_mass_kg_per_mol = " + number(g.molar_mass_kg_per_mol) +
           ", .molecular_diameter_m = " + number(g.molecular_diameter_m) + ",\n    .prandtl = " + number(g.prandtl) +
           ", .heat_capacity_ratio = " + number(g.heat_capacity_ratio) +
           ", .heat_capacity_J_per_kgK = " + number(g.heat_capacity_J_per_kgK) +
           ", .accommodation = " + number(g.accommodation) +
           ",\n    .conductivity_W_per_mK = " + table(g.conductivity_W_per_mK) +
           ",\n    .sources = " + sources(g.sources) + "});\n";
  }
  for (const auto& name : lib.liquid_names()) {
    const Liquid& l = lib.liquid(name);
    out += "  t.liquids.push_back(Liquid{.name = " + text(l.name) +
           ", .density_kg_per_m3 = " + number(l.density_kg_per_m3) +
           ", .surface_tension_N_per_m = " + number(l.surface_tension_N_per_m) +
           ",\n    .conductivity_W_per_mK = " + table(l.conductivity_W_per_mK) +
           ",\n    .sources = " + sources(l.sources) + "});\n";
  }
  return out + "  MaterialLibrary lib;\n  lib.add(t);\n  return lib;\n}\n\n}  // namespace tpdnet\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: tpdnet_embed_materials MATERIALS.toml FLUIDS.toml OUTPUT.cpp\n";
    return 2;
  }
  try {
    MaterialLibrary lib = MaterialLibrary::from_toml(read_file(argv[1]), argv[1]);
    lib.add_toml(read_file(argv[2]), argv[2]);
    write_text_atomically(argv[3], generate(lib));
  } catch (const std::exception& e) {
    std::cerr << "tpdnet_embed_materials: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
