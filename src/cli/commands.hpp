// The tpdnet command-line commands; each returns the process exit code.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tpdnet/resolve/resolve.hpp"

namespace tpdnet::cli {

// Exit codes of the tpdnet executable.
enum ExitCode : int {
  exit_ok = 0,
  exit_input_error = 1,      // bad scene, packing, material or other input; nothing was written
  exit_usage_error = 2,      // bad command line
  exit_numerical_error = 3,  // the solver failed; nothing was written
  exit_internal_error = 4,   // a bug: please report
};

struct RunArgs {
  std::optional<std::string> scene_path;         // none: the embedded default scene
  std::optional<std::string> json_path;          // "-" for stdout
  std::optional<std::string> temperatures_path;  // per-particle CSV
  std::optional<std::string> contacts_path;      // per-contact CSV (forces, radii, H parts)
  std::optional<std::string> out_dir;            // transient outputs (CSV, VTK)
  std::optional<std::string> vtk_path;           // the final field with the network's edges (VTU)
  bool quiet = false;                            // no human summary
  bool tensor = false;                           // a periodic cell's full k_eff tensor (three gradients)
};

int run_command(const RunArgs& args);

struct SweepArgs {
  std::string scene_path;
  std::string param;               // a sweepable scene key
  std::optional<std::string> log;  // FROM:TO:COUNT
  std::optional<std::string> lin;
  std::optional<std::string> values;  // a,b,c
  std::string out_prefix;             // writes PREFIX.csv and PREFIX.png
  bool no_plot = false;
  unsigned threads = 0;  // SweepSpec::threads
};

int sweep_command(const SweepArgs& args);

struct ResolveArgs {
  std::string scene_path;
  std::optional<std::string> json_path;          // "-" for stdout
  std::optional<std::string> temperatures_path;  // per-particle CSV (beds)
  std::optional<std::string> vtk_path;           // the finest field (.vti, or .vtr on a graded grid)
  resolve::ResolveOptions options;               // the command line sets its fields (keep_field by --vtk)
  bool quiet = false;
};

int resolve_command(const ResolveArgs& args);

struct CompareArgs {
  std::string scene_path;
  std::string out_dir;
  std::vector<std::string> models;  // empty: all
  int repeats = 3;
  std::vector<double> pressures_Pa;  // empty: the scene's own pressure only
  resolve::ResolveOptions resolve;
};

int compare_command(const CompareArgs& args);
struct PackArgs {
  std::string scene_path;
  std::string out_path;  // PATH.csv; contacts go to PATH.contacts.csv, the settling report to PATH.dem.json
};

int pack_command(const PackArgs& args);

struct FiguresArgs {
  std::string out_dir;
  std::string data_dir = "data";  // the repository's data folder (packings/)
};

int figures_command(const FiguresArgs& args);
int materials_command();
int models_command();
// Prints the options schema: every scene key with its type, unit, default, allowed values and doc; with
// `markdown`, as the page docs/scene-keys.md.
int keys_command(bool markdown);

struct ValidateArgs {
  std::string out_dir;
  std::string data_dir = "data";
};
int validate_command(const ValidateArgs& args);
int default_scene_command();

}  // namespace tpdnet::cli
