// A real LIGGGHTS run read back: tests/data/liggghts/pour.in pours and settles 300 steel spheres (walled,
// then periodic in x and y) with LIGGGHTS (Debian's liggghts, installed by scripts/install-deps.sh), and
// tpdnet reads its atom and pair dumps: contacts, hot and cold sets, forces from the pair dump against
// forces from the overlaps at the DEM's softened modulus.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "test_support.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/input/lammps_dump.hpp"

namespace tpdnet::test {
namespace {

// Runs the pour in `dir` (about 6 s on one core); false when LIGGGHTS was not found at configure time.
bool pour(const TempDir& dir, bool periodic) {
  const std::string liggghts = TPDNET_LIGGGHTS;
  if (liggghts.empty()) return false;
  const std::string input = std::string(TPDNET_SOURCE_DIR) + "/tests/data/liggghts/pour.in";
  // LIGGGHTS crashes with -screen none (it prints to the screen file regardless): keep it in a file.
  const std::string command = "cd '" + dir.path().string() + "' && '" + liggghts + "' -var periodic " +
                              (periodic ? "1" : "0") + " -in '" + input +
                              "' -log log.txt -screen screen.txt > liggghts.out 2>&1";
  const int status = std::system(command.c_str());
  if (status != 0) {
    std::ifstream screen(dir.path() / "screen.txt");
    ADD_FAILURE() << "LIGGGHTS failed (" << status << "):\n"
                  << std::string((std::istreambuf_iterator<char>(screen)), {});
  }
  return true;
}

// The count and the periodic entries of the pair dump, read from its text.
struct PairDumpCounts {
  std::size_t entries = 0;
  std::size_t periodic = 0;
};
PairDumpCounts count_pairs(const std::filesystem::path& path) {
  std::ifstream in(path);
  PairDumpCounts out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: NUMBER OF ENTRIES", 0) == 0) {
      std::getline(in, line);
      out.entries = std::stoul(line);
    }
    std::istringstream row(line);
    std::vector<std::string> w;
    for (std::string x; row >> x;) w.push_back(x);
    if (w.size() == 12 && w[8] == "1") ++out.periodic;
  }
  return out;
}

const std::string scene_head = "[packing]\nsource = \"file\"\nformat = \"liggghts\"\npath = \"atoms.dump\"\n";
const std::string scene_tail = "[solid]\nmaterial = \"ss304\"\n[boundary]\nkind = \"slab\"\naxis = \"z\"\n";

void expect_sensible_boundary(const RunResult& r) {
  // The floor layer is hot, the poured surface cold, each over most of the footprint (the default rule).
  EXPECT_GT(r.boundary.hot_count, 20u);
  EXPECT_GT(r.boundary.cold_count, 20u);
  EXPECT_GE(r.boundary.hot_coverage, min_layer_coverage);
  EXPECT_GE(r.boundary.cold_coverage, min_layer_coverage);
  for (const auto& w : r.warnings) EXPECT_EQ(w.find("covers"), std::string::npos) << w;
}

void check_pour(bool periodic) {
  TempDir dir;
  if (!pour(dir, periodic))
    GTEST_SKIP() << "liggghts was not found when CMake ran (scripts/install-deps.sh installs it)";
  const LammpsAtoms atoms = read_lammps_atom_dump(dir.path() / "atoms.dump", "ss304");
  ASSERT_EQ(atoms.packing.size(), 300u);
  EXPECT_EQ(atoms.timestep, 150000);
  EXPECT_EQ(atoms.packing.box.periodic, (std::array<bool, 3>{periodic, periodic, false}));
  const PairDumpCounts pairs = count_pairs(dir.path() / "pairs.dump");
  if (periodic) {
    EXPECT_GT(pairs.periodic, 10u);
  }

  // Forces from the pair dump: every entry is a contact (walls are not in it).
  const RunResult from_pairs = run_text(scene_head + "contacts = \"pairs.dump\"\n" + scene_tail, dir.path());
  EXPECT_EQ(from_pairs.contacts->size(), pairs.entries);
  ASSERT_TRUE(from_pairs.dump);
  EXPECT_EQ(from_pairs.dump->pair_layout, "compute pair/gran/local pos id force");
  expect_sensible_boundary(from_pairs);
  if (periodic) {
    EXPECT_NEAR(from_pairs.keff.cross_section_m2, 0.016 * 0.016, 1e-15);  // the cell's
  }

  // Forces from the overlaps by Hertz at the modulus LIGGGHTS ran with: within 10% of the pair dump's.
  const RunResult from_overlaps =
      run_text(scene_head + "dem_youngs_modulus_Pa = 5e7\ndem_poisson_ratio = 0.3\n" + scene_tail, dir.path());
  EXPECT_NEAR(from_overlaps.keff.k_eff_W_per_mK / from_pairs.keff.k_eff_W_per_mK, 1.0, 0.10);
  expect_sensible_boundary(from_overlaps);
  // At the steel's real modulus the overlaps' forces are E / E_dem too large: a warning says so.
  const RunResult unsoftened = run_text(scene_head + scene_tail, dir.path());
  EXPECT_GT(unsoftened.keff.k_eff_W_per_mK, 5.0 * from_pairs.keff.k_eff_W_per_mK);
  bool warned = false;
  for (const auto& w : unsoftened.warnings) warned = warned || w.find("dem_youngs_modulus_Pa") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST(Liggghts, WalledPourReadBack) { check_pour(false); }

TEST(Liggghts, PeriodicPourReadBack) { check_pour(true); }

}  // namespace
}  // namespace tpdnet::test
