// The seed's computational figures (Vargas & McCarthy 2002, figs. 4-9) regenerated from the shipped
// DEM packings: each figure's data as CSV beside its PNG, and a Markdown report that links them.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "tpdnet/bed/materials.hpp"

namespace tpdnet {

struct FigureOptions {
  std::filesystem::path out_dir;            // figures, CSVs and report.md go here
  std::filesystem::path data_dir = "data";  // holds packings/ (the repository's data folder)
  // A 2-D bed of the load series that is missing from data_dir/packings is settled by DEM and saved there
  // (so the command also regenerates the shipped set) unless settle_missing is false (then it is an
  // error: nothing is written into data_dir); 3-D beds must be present.
  bool settle_missing = true;
  std::function<void(const std::string&)> progress;  // one line per step; empty: silent
};

struct FigureSummary {
  std::vector<std::filesystem::path> files;  // everything written
  double seconds = 0.0;
};

// Throws tpdnet::Error for a missing packing or a failed plot; a failed solve is an error naming the run.
FigureSummary make_figures(const FigureOptions& options, const MaterialLibrary& materials);

// The loads (kg) of the 2-D series of figs. 8 and 9 and of the 3-D beds of fig. 6.
const std::vector<double>& figure_loads_2d_kg();
const std::vector<double>& figure_loads_3d_kg();

}  // namespace tpdnet
