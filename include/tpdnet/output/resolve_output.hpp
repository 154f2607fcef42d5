// The resolved solve's outputs: the result as JSON, the per-particle temperatures as CSV (the rows of
// `tpdnet run --temperatures`, with the network's beside), and the finest field as VTK (.vti, or .vtr on a graded
// grid).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tpdnet/resolve/resolve.hpp"
#include "tpdnet/scene/scene.hpp"

namespace tpdnet {

nlohmann::json resolve_to_json(const Scene& scene, const resolve::ResolveResult& result,
                               const resolve::ResolveOptions& options);
// Written atomically; empty fields where a temperature is not defined.
void write_resolve_temperatures_csv(const resolve::ResolveResult& result, const std::filesystem::path& path);
// Cell data temperature_K (NaN outside the bed or where no conducting path reaches) as ImageData (.vti) on
// a uniform grid, RectilinearGrid (.vtr) on a graded one; needs keep_field.
void write_resolve_vtk(const resolve::ResolveResult& result, const std::filesystem::path& path);
// The human summary.
std::string resolve_summary_text(const Scene& scene, const resolve::ResolveResult& result);

}  // namespace tpdnet
