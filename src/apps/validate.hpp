// The validation against measured beds (the seed's fig. 10): every row of data/validation/measurements.csv
// rebuilt as a DEM bed at its porosity, solved with every conduction model that has a gas path, and
// compared, with ZBS and Hadley, in validation.csv, fig10_validation.png and report.md.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "tpdnet/bed/materials.hpp"

namespace tpdnet {

struct ValidateOptions {
  std::filesystem::path data_dir = "data";  // holds validation/measurements.csv and packings/validation/
  std::filesystem::path out_dir;
  int bed_particles = 2000;                          // spheres of a validation bed (coaxial3d, 10 kg load)
  bool settle_missing = true;                        // false: rows without a cached bed are listed as not built
  std::function<void(const std::string&)> progress;  // one line per step; empty: silent
};

struct ValidationSummary {
  std::size_t rows = 0;
  std::size_t rows_built = 0;
  std::vector<std::string> skipped;  // "id: reason" for every row that could not be built
  std::vector<std::filesystem::path> files;
  std::string
      stagnant_summary;  // the best network model on the stagnant rows, raw and normalized, against ZBS and Hadley
  double seconds = 0.0;
};

// Beds missing from data_dir/packings/validation/ are settled (DEM, [dem] target_porosity) and saved
// there; a cached bed whose core porosity is not the row's (within 0.01) is settled again. Throws
// tpdnet::Error for a malformed measurements file or an unwritable output.
ValidationSummary run_validation(const ValidateOptions& options, const MaterialLibrary& materials);

}  // namespace tpdnet
