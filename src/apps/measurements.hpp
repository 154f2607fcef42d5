// Measured beds for validation (data/validation/measurements.csv): one row per bed with its source,
// read and checked row by row (a bad row is an error naming the file and line).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace tpdnet {

struct Measurement {
  std::string id;
  std::string source;           // the paper, table and transcription
  std::string how;              // table value | stated in text | digitized
  std::string solid;            // as the source names it
  double solid_W_per_mK = 0.0;  // k_s
  std::string fluid;            // a gas of data/fluids.toml
  double temperature_K = 0.0;
  double pressure_Pa = 0.0;
  double saturation = 0.0;           // liquid volume / pore volume (0: dry)
  std::optional<double> diameter_m;  // none: not given by the source
  double porosity = 0.0;
  std::string shape;                     // sphere | cylinder | pellet | sand | broken | not stated
  bool extrapolated = false;             // from flow experiments extrapolated to no flow, not a stagnant bed
  std::string estimated;                 // inputs the source marks as estimated, ';'-separated
  double k_e_over_k_g_measured = 0.0;    // as published
  double k_eff_measured_W_per_mK = 0.0;  // k_e/k_g times the project's k_g at temperature_K
  std::string line;                      // file:line, for messages
};

// Throws tpdnet::Error naming file:line and the column for a missing column, a malformed or
// out-of-range value, an unknown `how`, or a repeated id.
std::vector<Measurement> read_measurements(const std::filesystem::path& path);

}  // namespace tpdnet
