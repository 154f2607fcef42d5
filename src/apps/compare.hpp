// Every conduction model and the resolved solve on one scene: k_eff, the error against the resolved
// value and the run time of each, as compare.csv, compare.png (error against run time, log-log) and
// report.md. The physics' "run time against error".
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tpdnet/bed/materials.hpp"
#include "tpdnet/resolve/resolve.hpp"
#include "tpdnet/scene/scene.hpp"

namespace tpdnet {

struct CompareOptions {
  std::vector<std::string> models;  // empty: every model of conduction_model_names()
  resolve::ResolveOptions resolve;
  std::filesystem::path out_dir;
  int repeats = 3;  // each model's run time is the fastest of this many runs (fresh SceneRunner each)
  std::function<void(const std::string&)> progress;  // one line per step; empty: silent
};

struct ModelRow {
  std::string model;
  std::optional<double> k_eff_W_per_mK;  // none: the model does not apply (the note says why)
  double relative_error = 0.0;           // k_eff / resolved - 1
  double run_s = 0.0;
  double contact_fraction = 0.0;  // of the heat leaving the hot set
  std::string note;
};

struct CompareResult {
  resolve::ResolveResult resolved;
  std::vector<ModelRow> rows;
  std::vector<std::filesystem::path> files;
};

// The models the resolved value cannot tell from the nearest: with the reference anywhere within its
// relative estimate u, a model of error e lies between |e| - u and |e| + u from it, so every model with
// |e| - u <= |e_nearest| + u may be the closest. The nearest first; empty when no model has a k_eff.
std::vector<std::string> possibly_closest_models(const std::vector<ModelRow>& rows, double relative_estimate);

// Throws tpdnet::Error for bad input or an unwritable output folder; models that do not apply to the
// scene (a gas on a model without a gas path) are rows with a note.
CompareResult compare_models(const Scene& scene, const MaterialLibrary& materials, const CompareOptions& options);

}  // namespace tpdnet
