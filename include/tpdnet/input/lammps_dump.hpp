// Packings from LIGGGHTS/LAMMPS text dumps: `dump custom` atom snapshots (ITEM: ATOMS id ... x y z
// radius) and `dump local` pair entries (e.g. LIGGGHTS' compute pair/gran/local pos id force).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "tpdnet/packing.hpp"

namespace tpdnet {

struct LammpsAtoms {
  Packing packing;
  std::vector<long long> ids;  // the dump's atom id of each particle, in packing order
  long long timestep = 0;      // of the snapshot read
  std::size_t snapshots = 0;   // in the file
  std::filesystem::path path;
};

// Reads one snapshot of an atom dump: the one of `timestep`, or the last. Needs the columns id, x, y, z
// and radius (or diameter); errors name the file, the line and what was expected (a timestep the file
// does not hold: the ones it does).
LammpsAtoms read_lammps_atom_dump(const std::filesystem::path& path, const std::string& material,
                                  std::optional<long long> timestep = std::nullopt);

// Where a bed read from dumps came from (recorded in the result).
struct DumpRecord {
  std::filesystem::path atom_dump;
  std::optional<std::filesystem::path> pair_dump;
  long long timestep = 0;
  std::size_t atom_snapshots = 0;  // snapshots in the atom dump (one of them read)
};

// Which 1-based columns of the ENTRIES line hold the two atom ids and the force. Three force columns
// are a vector (projected on the line of centres); one is the normal force itself. The default is the
// layout of LIGGGHTS' `compute pair/gran/local pos id force` (pos: 1-6, id: 7-9, force: 10-12).
struct PairDumpColumns {
  int id1 = 7;
  int id2 = 8;
  std::vector<int> force{10, 11, 12};
};

// Reads the snapshot of the pair dump with the atoms' timestep into normal forces between particles of
// `atoms` (a pair dump without that timestep is an error naming both files and their timesteps).
// Entries that name an id not in the atom dump (a wall, say) are errors; duplicate pairs are merged by
// keeping the first. Each force records its dump line (ContactForce::line).
std::vector<ContactForce> read_lammps_pair_dump(const std::filesystem::path& path, const LammpsAtoms& atoms,
                                                const PairDumpColumns& columns);

}  // namespace tpdnet
