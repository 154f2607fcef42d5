// Shared helpers for the tests: temporary folders, scenes from text, independent Hertz conductance.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tpdnet/bed/materials.hpp"
#include "tpdnet/run/run.hpp"
#include "tpdnet/scene/scene.hpp"

namespace tpdnet::test {

// A fresh folder under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ =
        std::filesystem::temp_directory_path() / ("tpdnet-test-" + std::to_string(rd()) + "-" + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const auto p = path_ / name;
    std::ofstream(p) << text;
    return p;
  }

 private:
  std::filesystem::path path_;
};

// A scene of tests/data/scenes/ as text (its expected values are asserted by the test that reads it).
// Well-formedness of the simple XML we write: every <tag> closed in order, one root.
inline bool well_formed(const std::string& xml, std::string& why) {
  std::vector<std::string> stack;
  std::size_t pos = 0, roots = 0;
  while ((pos = xml.find('<', pos)) != std::string::npos) {
    const std::size_t end = xml.find('>', pos);
    if (end == std::string::npos) return why = "unterminated tag", false;
    const std::string tag = xml.substr(pos + 1, end - pos - 1);
    pos = end + 1;
    if (tag.empty() || tag[0] == '?') continue;
    if (tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (stack.empty() || stack.back() != name) return why = "mismatched </" + name + ">", false;
      stack.pop_back();
      continue;
    }
    const std::string name = tag.substr(0, tag.find_first_of(" \t\n/"));
    if (tag.back() == '/') {
      roots += stack.empty();
      continue;
    }
    roots += stack.empty();
    stack.push_back(name);
  }
  if (!stack.empty()) return why = "unclosed <" + stack.back() + ">", false;
  if (roots != 1) return why = "expected one root element", false;
  return true;
}

inline std::string scene_text(const std::string& name) {
  const auto path = std::filesystem::path(TPDNET_SOURCE_DIR) / "tests" / "data" / "scenes" / (name + ".toml");
  std::ifstream in(path);
  if (!in) throw std::runtime_error("missing test scene " + path.string());
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

inline RunResult run_text(const std::string& toml, const std::filesystem::path& base = ".") {
  return run_scene(parse_scene(toml, "test.toml", base), MaterialLibrary::builtin());
}

// H_c = 2 k a for two equal spheres, computed here from Hertz without the library's helpers:
// a = (3 F R* / (4 E*))^(1/3), R* = r/2, E* = E / (2 (1 - nu^2)).
inline double equal_sphere_contact_conductance(double k, double E, double nu, double r, double F) {
  const double E_star = E / (2.0 * (1.0 - nu * nu));
  const double a = std::cbrt(3.0 * F * (r / 2.0) / (4.0 * E_star));
  return 2.0 * k * a;
}

// SS-304 values of seed Table 1 (Vargas & McCarthy 2002), restated so the tests do not read them back
// from the library they test.
constexpr double ss304_k = 15.0, ss304_E = 193e9, ss304_nu = 0.29;
constexpr double glass_k = 1.06, glass_E = 70e9, glass_nu = 0.25;

inline std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  std::string s = buf;
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // keep TOML floats floats
  return s;
}

// With the seed's model unless told (the default, auto, takes radical_face in 3-D): the exact values these
// scenes are tested against (H / (2r), series chains, the seed's gas lens) are vargas2002's.
inline std::string lattice_scene(const std::string& lattice, const std::string& cells, double radius_m, double force_N,
                                 const std::string& axis, const std::string& material = "ss304",
                                 const std::string& model = "vargas2002") {
  return "[packing]\nsource = \"lattice\"\nlattice = \"" + lattice + "\"\ncells = " + cells +
         "\nradius_m = " + num(radius_m) + "\ncontact_force_N = " + num(force_N) + "\n[solid]\nmaterial = \"" +
         material + "\"\n[conduction]\nmodel = \"" + model + "\"\n[boundary]\nkind = \"slab\"\naxis = \"" + axis +
         "\"\nhot_K = 310\ncold_K = 300\n";
}

// Kushch's exact k_e/k_m of cubic arrays (data/reference/kushch2013.csv, with its source): the one table
// every test compares with.
inline double kushch_k_over_km(const std::string& lattice, double solid_fraction, double conductivity_ratio) {
  std::ifstream in(std::string(TPDNET_SOURCE_DIR) + "/data/reference/kushch2013.csv");
  if (!in) throw std::runtime_error("data/reference/kushch2013.csv: cannot open");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || line.rfind("lattice,", 0) == 0) continue;
    std::istringstream fields(line);
    std::string kind, c, ratio, value;
    std::getline(fields, kind, ',');
    std::getline(fields, c, ',');
    std::getline(fields, ratio, ',');
    std::getline(fields, value, ',');
    if (kind == lattice && std::stod(c) == solid_fraction && std::stod(ratio) == conductivity_ratio)
      return std::stod(value);
  }
  throw std::runtime_error("data/reference/kushch2013.csv has no " + lattice + " " + std::to_string(solid_fraction) +
                           " " + std::to_string(conductivity_ratio));
}

}  // namespace tpdnet::test
