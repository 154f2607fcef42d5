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

// The same at each gas pressure of a list (issue 37: the models across the seed's range of rarefaction):
// compare_pressure.csv (a row per pressure and model, the resolved value's first), compare_pressure.png
// (k_eff against pressure, the resolved values as points) and report.md (each model's error at each
// pressure). Where the resolve refuses a pressure (a gas beyond its slip range) the models still run and the
// resolved row carries the refusal; when it refuses every pressure the compare fails with the first refusal.
struct PressurePoint {
  double pressure_Pa = 0.0;
  std::optional<double> resolved_W_per_mK;  // none: the resolve refused (resolved_note says why)
  double resolved_estimate_W_per_mK = 0.0;
  double resolve_s = 0.0;
  std::string resolved_note;
  std::vector<ModelRow> rows;  // relative_error against the resolved value where there is one
};
struct PressureCompareResult {
  std::vector<PressurePoint> points;
  std::vector<std::filesystem::path> files;
};
PressureCompareResult compare_models_over_pressure(const Scene& scene, const MaterialLibrary& materials,
                                                   const CompareOptions& options,
                                                   const std::vector<double>& pressures_Pa);

}  // namespace tpdnet
