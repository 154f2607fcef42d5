// Reading material tables ([solid.NAME], [gas.NAME], [liquid.NAME]) out of a parsed TOML document, for
// the data files and for the materials a scene defines. Internal to the library.
#pragma once

#include "base/toml_access.hpp"
#include "tpdnet/bed/materials.hpp"

namespace tpdnet::detail {

// Every table of `group` (a table of NAME -> material table). With `require_sources`, every property
// given needs an entry in the material's source table (a scene's own materials: "user" will do).
std::vector<Solid> read_solids(const TableView& group, bool require_sources);
std::vector<Gas> read_gases(const TableView& group, bool require_sources);
std::vector<Liquid> read_liquids(const TableView& group, bool require_sources);

}  // namespace tpdnet::detail
