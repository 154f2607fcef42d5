// Data files compiled into the library (see scripts/cmake/embed_data.cmake): the material and fluid
// tables and the default scene, so that the tpdnet executable runs without a data directory.
#pragma once

namespace tpdnet::embedded {

extern const char* const materials_toml;      // data/materials.toml
extern const char* const fluids_toml;         // data/fluids.toml
extern const char* const default_scene_toml;  // data/scenes/default.toml

// Other data files (the default scene's packing), by their path under data/; ends with {nullptr, nullptr}.
struct EmbeddedFile {
  const char* path;
  const char* text;
};
extern const EmbeddedFile files[];

}  // namespace tpdnet::embedded
