// Output of a sweep: a CSV table (one row per point) and a PNG plot of k_eff against the parameter with
// the correlations as lines (drawn by gnuplot).
#pragma once

#include <filesystem>
#include <string>

#include "tpdnet/run/sweep.hpp"

namespace tpdnet {

// Columns: the parameter, k_eff_W_per_mK, the breakdown fractions, energy_balance, relative_residual,
// max_biot, filling_angle_deg and saturation (wet beds), the correlations, status.
void write_sweep_csv(const SweepResult& sweep, const std::filesystem::path& path);

// Axis label with units for a sweepable key ("gas pressure (Pa)").
std::string sweep_axis_label(const std::string& key);

// Runs gnuplot (pngcairo); throws tpdnet::Error when gnuplot is missing or fails. Atomic like every output.
void write_sweep_png(const SweepResult& sweep, const std::string& title, const std::filesystem::path& path);

}  // namespace tpdnet
