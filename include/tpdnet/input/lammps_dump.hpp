// Packings from LIGGGHTS/LAMMPS text dumps (plain or gzip): `dump custom` atom snapshots (ITEM: ATOMS id
// [type] x y z radius) and `dump local` pair entries (LIGGGHTS' compute pair/gran/local).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tpdnet/bed/packing.hpp"

namespace tpdnet {

struct LammpsAtoms {
  Packing packing;
  std::vector<long long> ids;  // the dump's atom id of each particle, in packing order
  long long timestep = 0;      // of the snapshot read
  std::size_t snapshots = 0;   // in the file
  std::filesystem::path path;
  std::map<long long, std::size_t> type_counts;  // atoms per value of the type column (empty: no column)
};

// The solid of each atom type (LAMMPS' `type` column), e.g. {1: "ss304", 2: "glass"}.
using TypeMaterials = std::map<long long, std::string>;

// Reads one snapshot of an atom dump: the one of `timestep`, or the last. Needs the columns id, x, y, z
// and radius (or diameter); errors name the file, the line and what was expected (a timestep the file
// does not hold: the ones it does). Every atom is of `material` unless `types` is given: then each atom's
// type column picks its material, and a type without one is an error naming it. Binary and VTK files
// are refused by name.
LammpsAtoms read_lammps_atom_dump(const std::filesystem::path& path, const std::string& material,
                                  std::optional<long long> timestep = std::nullopt, const TypeMaterials& types = {});

// Where a bed read from dumps came from (recorded in the result).
struct DumpRecord {
  std::filesystem::path atom_dump;
  std::optional<std::filesystem::path> pair_dump;
  long long timestep = 0;
  std::size_t atom_snapshots = 0;  // snapshots in the atom dump (one of them read)
  std::string pair_layout;         // how the pair dump's columns were read (PairDumpLayout::name)
  std::map<long long, std::size_t> type_counts;
};

// Which 1-based columns of the ENTRIES line hold the two atom ids and the force. Three force columns
// are a vector (projected on the line of centres); one is the normal force itself. The default is the
// layout of LIGGGHTS' `compute pair/gran/local pos id force` (pos: 1-6, id: 7-9, force: 10-12).
struct PairDumpColumns {
  int id1 = 7;
  int id2 = 8;
  std::vector<int> force{10, 11, 12};
};

// A layout of compute pair/gran/local that is recognised by its column count when the scene gives no
// columns: `pos id force` (12 columns) and no keywords (25: pos 1-6, vel 7-12, id 13-15, force 16-18,
// torque 19-21, the three tangential history values 22-24 of a hertz/hooke history model, contact area
// 25; the order of the LIGGGHTS 3.8 compute pair/gran/local documentation, counted from a LIGGGHTS 3.8 run).
struct PairDumpLayout {
  std::string name;
  std::size_t width = 0;
  PairDumpColumns columns;
};
const std::vector<PairDumpLayout>& known_pair_dump_layouts();

struct PairDump {
  std::vector<ContactForce> forces;  // sorted by (i, j)
  std::string layout;                // the layout's name, or "given columns"
};

// Reads the snapshot of the pair dump with the atoms' timestep into normal forces between particles of
// `atoms` (a pair dump without that timestep is an error naming both files and their timesteps).
// Without `columns` the layout is told by the column count (known_pair_dump_layouts; another count is
// an error that lists them). Entries that name an id not in the atom dump (a wall, say) are errors;
// duplicate pairs are merged by keeping the first. Each force records its dump line (ContactForce::line).
PairDump read_lammps_pair_dump(const std::filesystem::path& path, const LammpsAtoms& atoms,
                               const std::optional<PairDumpColumns>& columns = std::nullopt);

}  // namespace tpdnet
