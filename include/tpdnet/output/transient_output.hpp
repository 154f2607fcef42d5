// Output of a transient or explicit run into a folder: heat_flow.csv (heat through the hot and cold sets
// against time), layers.csv (mean temperature of each slab layer or coaxial shell at the snapshot times),
// probes.csv (temperature of the scene's probe particles at every sample), and the temperature field as VTK
// (temperature_NNNN.vtu per snapshot and temperature.pvd, for ParaView).
#pragma once

#include <filesystem>
#include <vector>

#include "tpdnet/run/run.hpp"
#include "tpdnet/scene/scene.hpp"

namespace tpdnet {

// Writes the files above into `dir` (created if missing); each file is written atomically.
void write_transient_outputs(const Scene& scene, const RunResult& result, const std::filesystem::path& dir);

}  // namespace tpdnet
