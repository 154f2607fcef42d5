// Data files compiled into the library (see scripts/cmake/embed_data.cmake): the default scene and its
// packing, so that the tpdnet executable runs without a data directory (the material and fluid tables are
// compiled as literal tables: src/tools/embed_materials.cpp).
#pragma once

namespace tpdnet::embedded {

extern const char* const default_scene_toml;  // data/scenes/default.toml

// Other data files (the default scene's packing), by their path under data/; ends with {nullptr, nullptr}.
struct EmbeddedFile {
  const char* path;
  const char* text;
};
extern const EmbeddedFile files[];

}  // namespace tpdnet::embedded
