// LIGGGHTS/LAMMPS text dumps: atoms and pair forces from small files written here; malformed dumps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <sstream>

#include "test_support.hpp"
#include "tpdnet/base/error.hpp"
#include "tpdnet/input/lammps_dump.hpp"

using namespace tpdnet;

namespace {

// Two snapshots: the reader keeps the last. Atoms are listed out of id order, as MPI runs write them.
const char* atoms_dump = R"(ITEM: TIMESTEP
0
ITEM: NUMBER OF ATOMS
2
ITEM: BOX BOUNDS ff ff ff
-1 1
-1 1
-1 1
ITEM: ATOMS id type x y z radius
1 1 0 0 0 0.001
2 1 0.5 0 0 0.001
ITEM: TIMESTEP
1000
ITEM: NUMBER OF ATOMS
3
ITEM: BOX BOUNDS ff ff ff
-1 1
-1 1
-1 1
ITEM: ATOMS id type x y z vx vy vz radius
30 1 0.004 0 0 0 0 0 0.002
10 1 0 0 0 0 0 0 0.002
20 1 0 0.004 0 0 0 0 0.002
)";

// compute pair/gran/local pos id force: x1 y1 z1 x2 y2 z2 id1 id2 periodic fx fy fz
const char* pairs_dump = R"(ITEM: TIMESTEP
1000
ITEM: NUMBER OF ENTRIES
2
ITEM: BOX BOUNDS ff ff ff
-1 1
-1 1
-1 1
ITEM: ENTRIES c_pg[1] c_pg[2] c_pg[3] c_pg[4] c_pg[5] c_pg[6] c_pg[7] c_pg[8] c_pg[9] c_pg[10] c_pg[11] c_pg[12]
0 0 0 0.004 0 0 10 30 0 -2.5 0.3 0
0 0 0 0 0.004 0 20 10 0 0.1 4.0 0
)";

}  // namespace

TEST(LammpsDump, ReadsTheLastSnapshotAndPairForces) {
  test::TempDir dir;
  const LammpsAtoms atoms = read_lammps_atom_dump(dir.write("atoms.dump", atoms_dump), "ss304");
  EXPECT_EQ(atoms.timestep, 1000);
  ASSERT_EQ(atoms.packing.size(), 3u);
  EXPECT_EQ(atoms.ids, (std::vector<long long>{30, 10, 20}));
  EXPECT_DOUBLE_EQ(atoms.packing.particles[0].position_m[0], 0.004);
  EXPECT_DOUBLE_EQ(atoms.packing.particles[2].radius_m, 0.002);

  const PairDump pairs = read_lammps_pair_dump(dir.write("pairs.dump", pairs_dump), atoms);
  EXPECT_EQ(pairs.layout, "compute pair/gran/local pos id force");  // told by its 12 columns
  const auto& forces = pairs.forces;
  ASSERT_EQ(forces.size(), 2u);
  // ids 10 (index 1) and 30 (index 0): the normal force is the force projected on the line of centres (x).
  EXPECT_EQ(forces[0].i, 0);
  EXPECT_EQ(forces[0].j, 1);
  EXPECT_DOUBLE_EQ(forces[0].force_N, 2.5);
  // ids 20 (index 2) and 10 (index 1), line of centres along y.
  EXPECT_EQ(forces[1].i, 1);
  EXPECT_EQ(forces[1].j, 2);
  EXPECT_DOUBLE_EQ(forces[1].force_N, 4.0);

  PairDumpColumns one{7, 8, {11}};  // a single normal-force column
  const PairDump fy = read_lammps_pair_dump(dir.path() / "pairs.dump", atoms, one);
  EXPECT_EQ(fy.layout, "given columns");
  EXPECT_DOUBLE_EQ(fy.forces[0].force_N, 0.3);
}

TEST(LammpsDump, MalformedDumpsNameTheLineAndWhatWasExpected) {
  test::TempDir dir;
  struct Case {
    std::string text, expect;
  };
  const std::string head = "ITEM: TIMESTEP\n5\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n0 1\n0 1\n0 1\n";
  const Case cases[] = {
      {head + "ITEM: ATOMS id x y z\n1 0 0 0\n2 1 0 0\n", "needs a radius (or diameter) column"},
      {head + "ITEM: ATOMS id xs ys zs radius\n1 0 0 0 1\n2 1 0 0 1\n", "unscaled"},
      {head + "ITEM: ATOMS id x y z radius\n1 0 0 0 0.1\n2 1 0 0.1\n", "a.dump:11: expected 5 values"},
      {head + "ITEM: ATOMS id x y z radius\n1 0 0 0 0.1\n", "a.dump:10: unexpected end of file: expected 2 rows"},
      {head + "ITEM: ATOMS id x y z radius\n1 0 0 0 0.1\n2 1 0 zero 0.1\n",
       "a.dump:11: z = \"zero\" is not a finite number"},
      {head + "ITEM: ATOMS id x y z radius\n1 0 0 0 0.1\n1 1 0 0 0.1\n", "a.dump:11: duplicate atom id 1"},
      {head + "ITEM: ATOMS id x y z radius\n1 0 0 0 0.1\n2 1 0 0 -0.1\n", "a.dump:11: radius must be positive"},
      {"ITEM: NUMBER OF ATOMS\n2\n", "a.dump:1: expected \"ITEM: TIMESTEP\""},
      {"", "no snapshot found"},
  };
  for (const auto& c : cases) {
    const auto path = dir.write("a.dump", c.text);
    try {
      read_lammps_atom_dump(path, "ss304");
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what() << "\nexpected: " << c.expect;
    }
  }
  // Pair dumps: an id that is not an atom, a column that does not exist.
  const LammpsAtoms atoms = read_lammps_atom_dump(dir.write("atoms.dump", atoms_dump), "ss304");
  std::string bad = pairs_dump;
  bad.replace(bad.find(" 10 30 "), 7, " 10 99 ");
  try {
    read_lammps_pair_dump(dir.write("p.dump", bad), atoms);
    ADD_FAILURE() << "unknown id accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("p.dump:10: atom id 99 is not in the atom dump"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(read_lammps_pair_dump(dir.path() / "p.dump", atoms, PairDumpColumns{7, 8, {13, 14, 15}}), Error);
}

TEST(LammpsDump, SceneReadsADumpBed) {
  test::TempDir dir;
  dir.write("atoms.dump", atoms_dump);
  dir.write("pairs.dump", pairs_dump);
  const auto scene = dir.write("s.toml", R"([packing]
source = "file"
format = "liggghts"
path = "atoms.dump"
contacts = "pairs.dump"
[boundary]
kind = "slab"
axis = "y"
)");
  // Three particles, two contacts: 10-30 along x and 10-20 along y; the slab along y runs 10 -> 20.
  const RunResult r = run_scene(load_scene(scene), MaterialLibrary::builtin());
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.contacts->size(), 2u);
  EXPECT_GT(r.keff.k_eff_W_per_mK, 0.0);
}

TEST(LammpsDump, AtomAndPairSnapshotsMustBeOfTheSameTimestep) {
  test::TempDir dir;
  // The atom dump's snapshots are of steps 0 and 1000; a pair dump of step 1200 only does not match.
  std::string later = pairs_dump;
  later.replace(later.find("1000"), 4, "1200");
  const auto atoms_path = dir.write("atoms.dump", atoms_dump);
  const LammpsAtoms last = read_lammps_atom_dump(atoms_path, "ss304");
  EXPECT_EQ(last.snapshots, 2u);
  try {
    read_lammps_pair_dump(dir.write("late.dump", later), last);
    ADD_FAILURE() << "a pair dump of another timestep was accepted";
  } catch (const Error& e) {
    const std::string m = e.what();
    for (const char* part : {"late.dump", "timesteps 1200", "atoms.dump", "timestep 1000"})
      EXPECT_NE(m.find(part), std::string::npos) << part << " in: " << m;
  }
  // `timestep` picks a snapshot; one the file lacks is an error that lists those it has.
  const LammpsAtoms first = read_lammps_atom_dump(atoms_path, "ss304", 0);
  EXPECT_EQ(first.timestep, 0);
  EXPECT_EQ(first.packing.size(), 2u);
  try {
    read_lammps_atom_dump(atoms_path, "ss304", 500);
    ADD_FAILURE() << "a missing timestep was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no snapshot of timestep 500 (the file holds timesteps 0, 1000)"),
              std::string::npos)
        << e.what();
  }
  // The forces remember their dump line.
  const auto forces = read_lammps_pair_dump(dir.write("pairs.dump", pairs_dump), last).forces;
  EXPECT_EQ(forces[0].line, 10);
}

TEST(LammpsDump, IdsInExponentFormAreRefusedWithTheFormatHint) {
  test::TempDir dir;
  const LammpsAtoms atoms = read_lammps_atom_dump(dir.write("atoms.dump", atoms_dump), "ss304");
  std::string g = pairs_dump;
  g.replace(g.find(" 10 30 "), 7, " 1e+01 30 ");  // dump local's default %g
  try {
    read_lammps_pair_dump(dir.write("g.dump", g), atoms);
    ADD_FAILURE() << "an id in exponent form was accepted";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("g.dump:10: id1 = \"1e+01\" is in exponent form"), std::string::npos) << m;
    EXPECT_NE(m.find("dump_modify"), std::string::npos) << m;
  }
}

TEST(LammpsDump, SceneRecordsTheDumpsAndPicksATimestep) {
  test::TempDir dir;
  dir.write("atoms.dump", atoms_dump);
  dir.write("pairs.dump", pairs_dump);
  const auto scene = dir.write("s.toml", test::scene_text("dump_bed_step1000"));
  const RunResult r = run_scene(load_scene(scene), MaterialLibrary::builtin());
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE(r.dump.has_value());
  EXPECT_EQ(r.dump->timestep, 1000);
  EXPECT_EQ(r.dump->atom_snapshots, 2u);
  EXPECT_EQ(r.dump->atom_dump.filename(), "atoms.dump");
  ASSERT_TRUE(r.dump->pair_dump.has_value());
  EXPECT_EQ(r.dump->pair_dump->filename(), "pairs.dump");
  // Asking for step 0 reads the two-atom snapshot, and the pair dump (step 1000 only) no longer matches.
  std::string text = test::scene_text("dump_bed_step1000");
  text.replace(text.find("timestep = 1000"), 15, "timestep = 0");
  const auto step0 = dir.write("s0.toml", text);
  try {
    run_scene(load_scene(step0), MaterialLibrary::builtin());
    ADD_FAILURE() << "mismatched snapshots accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("the pair dump holds timesteps 1000"), std::string::npos) << e.what();
  }
}

TEST(LammpsDump, ForcesFromOverlapsUseTheModulusTheDemUsed) {
  // A 4 x 4 x 4 steel lattice whose neighbours overlap by 1 um, read without forces: Hertz makes them
  // from the overlaps. At the real modulus each force (about 3 N) far exceeds the bed's weight (0.02 N),
  // which the run flags; with the DEM's softened modulus (1/1000) every force is 1000x smaller, and in
  // vacuum H = 2 k a with a = (3 F R / 4 E*)^(1/3) at the real E*: the heat flow falls by 1000^(1/3) = 10.
  test::TempDir dir;
  const double r = 1e-3, spacing = 2 * r - 1e-6;
  std::string csv = "x_m,y_m,z_m,radius_m\n";
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i)
        csv += test::num(i * spacing) + "," + test::num(j * spacing) + "," + test::num(k * spacing) + ",0.001\n";
  dir.write("bed.csv", csv);
  const std::string base = test::scene_text("overlap_bed_steel");
  const RunResult real = test::run_text(base, dir.path());
  const RunResult soft = test::run_text(base + "dem_youngs_modulus_Pa = 1.93e8\n", dir.path());
  ASSERT_TRUE(real.ok() && soft.ok());
  EXPECT_NEAR(soft.contacts->front().force_N / real.contacts->front().force_N, 1e-3, 1e-12);
  EXPECT_NEAR(real.keff.heat_flow_W / soft.keff.heat_flow_W, 10.0, 1e-9);
  auto warned = [](const RunResult& x) {
    for (const auto& w : x.warnings)
      if (w.find("exceeds the weight of the whole bed") != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(warned(real));
  EXPECT_FALSE(warned(soft));
  // The modulus only means something for forces from overlaps.
  EXPECT_THROW(test::run_text(base + "dem_youngs_modulus_Pa = 1.93e8\ncontact_force_N = 1.0\n", dir.path()), Error);
}

namespace {
// A 6 x 6 x 6 simple cubic lattice of r = 1 mm spheres in a 12 mm cell, as an atom dump whose BOX
// BOUNDS declares `flags` (x and y periodic: the first and last columns touch across the boundary).
std::string lattice_dump(const std::string& flags) {
  std::string s = "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n216\nITEM: BOX BOUNDS " + flags +
                  "\n0 0.012\n0 0.012\n0 0.012\nITEM: ATOMS id type x y z radius\n";
  int id = 1;
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i)
        s += std::to_string(id++) + " 1 " + test::num(1e-3 + 2e-3 * i) + " " + test::num(1e-3 + 2e-3 * j) + " " +
             test::num(1e-3 + 2e-3 * k) + " 0.001\n";
  return s;
}
}  // namespace

TEST(LammpsDump, PeriodicBoxesUseTheMinimumImage) {
  test::TempDir dir;
  auto run = [&](const std::string& flags) {
    dir.write("lattice.dump", lattice_dump(flags));
    return test::run_text(test::scene_text("periodic_lattice_dump"), dir.path());
  };
  const RunResult walled = run("ff ff ff"), periodic = run("pp pp ff");
  ASSERT_TRUE(walled.ok() && periodic.ok());
  EXPECT_EQ(walled.contacts->size(), 3u * 36u * 5u);           // 540: five layers of bonds along each axis
  EXPECT_EQ(periodic.contacts->size(), 36u * 6u * 2u + 180u);  // 612: six along x and y, wrapping around
  // Heat along z: the infinite simple cubic lattice's k = H / (2 r), exactly, with the cell's cross-section.
  const double H = test::equal_sphere_contact_conductance(1.06, 70e9, 0.25, 1e-3, 1.0);
  EXPECT_NEAR(periodic.keff.k_eff_W_per_mK / (H / 2e-3), 1.0, 1e-12);
  EXPECT_NEAR(periodic.keff.cross_section_m2, 0.012 * 0.012, 1e-18);
  // A pair force across the periodic boundary: atoms 1 (x = 1 mm) and 6 (x = 11 mm) touch by the minimum
  // image; in a walled box the same pair is 10 mm apart and refused.
  const std::string pair =
      "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ENTRIES\n1\nITEM: BOX BOUNDS pp pp ff\n0 0.012\n0 "
      "0.012\n0 0.012\nITEM: ENTRIES a b c d e f g h i j k l\n0 0 0 0 0 0 1 6 1 2.0 0 0\n";
  dir.write("lattice.dump", lattice_dump("pp pp ff"));
  const LammpsAtoms atoms = read_lammps_atom_dump(dir.path() / "lattice.dump", "glass");
  const auto forces = read_lammps_pair_dump(dir.write("pair.dump", pair), atoms).forces;
  ASSERT_EQ(forces.size(), 1u);
  EXPECT_DOUBLE_EQ(forces[0].force_N, 2.0);  // along the line of centres by the minimum image (x)
  const std::string scene = test::scene_text("periodic_lattice_dump") + "contacts = \"pair.dump\"\n";
  std::string with_forces = scene;
  with_forces.replace(with_forces.find("contact_force_N = 1.0\n"), 22, "");
  dir.write("lattice.dump", lattice_dump("ff ff ff"));
  try {
    test::run_text(with_forces, dir.path());
    ADD_FAILURE() << "a pair 10 mm apart in a walled box was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("BOX BOUNDS must say pp"), std::string::npos) << e.what();
  }
  // A slab along a periodic axis has no ends.
  dir.write("lattice.dump", lattice_dump("ff ff pp"));
  EXPECT_THROW(test::run_text(test::scene_text("periodic_lattice_dump"), dir.path()), Error);
}

TEST(LammpsDump, ABoxPeriodicOnAllThreeAxesIsAPeriodicCell) {
  // Issue 36: `kind = "periodic"` was for lattices only. A dump whose BOX BOUNDS say pp pp pp is a periodic cell:
  // the 6 x 6 x 6 sc lattice as such a dump gives the periodic lattice's own k_eff (the same spheres) for the
  // seed's chain in vacuum and for radical_face's faces (voro++'s periodic tessellation) in air.
  test::TempDir dir;
  dir.write("lattice.dump", lattice_dump("pp pp pp"));
  const std::string lattice =
      "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [6, 6, 6]\nradius_m = 1e-3\n"
      "contact_force_N = 1.0\n";
  for (const auto& [model, fluid] : std::vector<std::pair<std::string, std::string>>{
           {"vargas2002", ""}, {"radical_face", "[fluid]\ngas = \"air\"\npressure_Pa = 101325\n"}}) {
    const std::string common = "[solid]\nmaterial = \"glass\"\n[conduction]\nmodel = \"" + model + "\"\n" + fluid +
                               "[boundary]\nkind = \"periodic\"\naxis = \"z\"\n";
    const RunResult from_dump = test::run_text(
        common +
            "[packing]\nsource = \"file\"\nformat = \"liggghts\"\npath = \"lattice.dump\"\ncontact_force_N = 1.0\n",
        dir.path());
    const RunResult from_lattice = test::run_text(common + lattice);
    ASSERT_TRUE(from_dump.ok() && from_lattice.ok()) << model;
    EXPECT_NEAR(from_dump.keff.k_eff_W_per_mK / from_lattice.keff.k_eff_W_per_mK, 1.0, 1e-10) << model;
  }
  // Walls on one axis: no periodic cell, and the axis is named.
  dir.write("lattice.dump", lattice_dump("pp pp ff"));
  try {
    test::run_text(
        test::scene_text("periodic_lattice_dump")
            .replace(test::scene_text("periodic_lattice_dump").find("kind = \"slab\""), 13, "kind = \"periodic\""),
        dir.path());
    ADD_FAILURE() << "a box walled along z was taken as a periodic cell";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("periodic on all three axes, and z is not"), std::string::npos) << e.what();
  }
}

TEST(LammpsDump, ARandomPeriodicBedAtEqualConductivitiesConductsAsTheFluid) {
  // 216 polydisperse spheres (r 95-100 mm) jittered off an sc lattice of 240 mm in a pp pp pp box, none touching,
  // k_s = k_f in air at 10 MPa: radical_face gives k_f less the temperature jump's share (3 nm against gaps of
  // 10-50 mm; measured -1.03e-8 here, -1.03e-6 with the same bed at 1 mm), and no bound warning.
  std::mt19937 random(5);
  std::uniform_real_distribution<double> jitter(-1.5e-2, 1.5e-2), radius(0.095, 0.1);
  const double L = 6 * 0.24;
  std::string dump = "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n216\nITEM: BOX BOUNDS pp pp pp\n0 " + test::num(L) +
                     "\n0 " + test::num(L) + "\n0 " + test::num(L) + "\nITEM: ATOMS id type x y z radius\n";
  for (int id = 1, k = 0; k < 6; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i, ++id) {
        dump += std::to_string(id) + " 1";
        for (int c : {i, j, k}) dump += " " + test::num(std::fmod(0.12 + 0.24 * c + jitter(random) + L, L));
        dump += " " + test::num(radius(random)) + "\n";
      }
  test::TempDir dir;
  dir.write("random.dump", dump);
  const RunResult r = test::run_text(
      "[solid]\nmaterial = \"glass\"\nconductivity_W_per_mK = 0.0262\n[conduction]\nmodel = \"radical_face\"\n"
      "[fluid]\ngas = \"air\"\npressure_Pa = 1e7\ntemperature_K = 300\n[boundary]\nkind = \"periodic\"\naxis = \"z\"\n"
      "[packing]\nsource = \"file\"\nformat = \"liggghts\"\npath = \"random.dump\"\ncontact_force_N = 1.0\n",
      dir.path());
  ASSERT_TRUE(r.ok());
  ASSERT_EQ(r.contacts->size(), 0u);
  EXPECT_NEAR(r.keff.k_eff_W_per_mK / r.fluid.gas_conductivity_W_per_mK, 1.0, 5e-8);
  for (const auto& w : r.warnings) EXPECT_EQ(w.find("Hashin-Shtrikman"), std::string::npos) << w;
}

// Real LIGGGHTS 3.8 dumps (tests/data/liggghts/small.in: 59 spheres of two types, poured and settled).
namespace {

std::filesystem::path liggghts_data(const std::string& name) {
  return std::filesystem::path(TPDNET_SOURCE_DIR) / "tests" / "data" / "liggghts" / name;
}

std::string what_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(LammpsDump, RealLiggghtsDumpsInBothPairLayouts) {
  const LammpsAtoms atoms = read_lammps_atom_dump(liggghts_data("atoms.dump"), "ss304");
  EXPECT_EQ(atoms.snapshots, 2u);
  EXPECT_EQ(atoms.timestep, 81000);
  ASSERT_EQ(atoms.packing.size(), 59u);
  ASSERT_EQ(atoms.type_counts.size(), 2u);
  EXPECT_EQ(atoms.type_counts.at(1) + atoms.type_counts.at(2), 59u);
  // The same compute dumped as pos id force (12 columns) and without keywords (25): each layout told by
  // its width, the same pairs and forces.
  const PairDump twelve = read_lammps_pair_dump(liggghts_data("pairs.dump"), atoms);
  const PairDump all = read_lammps_pair_dump(liggghts_data("pairs25.dump"), atoms);
  EXPECT_EQ(twelve.layout, known_pair_dump_layouts()[0].name);
  EXPECT_EQ(all.layout, known_pair_dump_layouts()[1].name);
  ASSERT_GT(twelve.forces.size(), 50u);
  ASSERT_EQ(twelve.forces.size(), all.forces.size());
  for (std::size_t k = 0; k < twelve.forces.size(); ++k) {
    EXPECT_EQ(twelve.forces[k].i, all.forces[k].i);
    EXPECT_EQ(twelve.forces[k].j, all.forces[k].j);
    EXPECT_DOUBLE_EQ(twelve.forces[k].force_N, all.forces[k].force_N);
    EXPECT_GT(twelve.forces[k].force_N, 0.0);
  }
  // A width no known layout has: the error lists the ones tpdnet knows.
  test::TempDir dir;
  std::ifstream in(liggghts_data("pairs.dump"));
  std::string text((std::istreambuf_iterator<char>(in)), {}), cut;
  for (std::istringstream lines(text); std::getline(lines, text);) {
    if (text.rfind("ITEM: ENTRIES", 0) == 0)
      text += " extra";
    else if (std::isdigit(static_cast<unsigned char>(text[0])) && text.find(' ') != std::string::npos &&
             text.find('.') != std::string::npos)
      text += " 0";
    cut += text + "\n";
  }
  const std::string message = what_of([&] { read_lammps_pair_dump(dir.write("p13.dump", cut), atoms); });
  for (const char* part :
       {"13 columns", "pair_id_columns", "12 columns: compute pair/gran/local pos id force", "25 columns"})
    EXPECT_NE(message.find(part), std::string::npos) << message;
}

TEST(LammpsDump, GzipDumpsReadAsTheirTextAndOtherKindsAreRefusedByName) {
  const LammpsAtoms plain = read_lammps_atom_dump(liggghts_data("atoms.dump"), "ss304");
  const LammpsAtoms gz = read_lammps_atom_dump(liggghts_data("atoms.dump.gz"), "ss304");
  ASSERT_EQ(gz.packing.size(), plain.packing.size());
  EXPECT_EQ(gz.ids, plain.ids);
  EXPECT_EQ(gz.snapshots, 2u);
  for (std::size_t k = 0; k < plain.packing.size(); ++k)
    EXPECT_EQ(gz.packing.particles[k].position_m, plain.packing.particles[k].position_m);
  // A gzip file cut short names the file.
  test::TempDir dir;
  std::ifstream in(liggghts_data("atoms.dump.gz"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const auto cut = dir.write("cut.dump.gz", bytes.substr(0, bytes.size() / 2));
  const std::string truncated = what_of([&] { read_lammps_atom_dump(cut, "ss304"); });
  EXPECT_NE(truncated.find("cut.dump.gz:"), std::string::npos) << truncated;
  EXPECT_NE(truncated.find("corrupt or cut short"), std::string::npos) << truncated;
  // LIGGGHTS' binary and VTK dumps of the same atoms: refused by name, with the dump to write instead.
  const std::string binary = what_of([] { read_lammps_atom_dump(liggghts_data("atoms.bin"), "ss304"); });
  EXPECT_NE(binary.find("is a binary file"), std::string::npos) << binary;
  EXPECT_NE(binary.find("dump custom"), std::string::npos) << binary;
  const std::string vtk = what_of([] { read_lammps_atom_dump(liggghts_data("atoms.vtk"), "ss304"); });
  EXPECT_NE(vtk.find("is a VTK file"), std::string::npos) << vtk;
  EXPECT_NE(vtk.find("dump custom"), std::string::npos) << vtk;
}

TEST(LammpsDump, RealDumpsOfAnotherStepAreRefusedNamingBoth) {
  // The atom dump holds steps 80000 and 81000, the pair dump 81000 only.
  const LammpsAtoms earlier = read_lammps_atom_dump(liggghts_data("atoms.dump"), "ss304", 80000);
  EXPECT_EQ(earlier.timestep, 80000);
  const std::string message = what_of([&] { read_lammps_pair_dump(liggghts_data("pairs.dump"), earlier); });
  for (const char* part : {"pairs.dump", "timesteps 81000", "atoms.dump", "timestep 80000"})
    EXPECT_NE(message.find(part), std::string::npos) << message;
}

TEST(LammpsDump, AtomTypesPickTheirMaterials) {
  const TypeMaterials types{{1, "ss304"}, {2, "glass"}};
  const LammpsAtoms typed = read_lammps_atom_dump(liggghts_data("atoms.dump"), "ss304", std::nullopt, types);
  // Each particle's material is that of its type column (read here independently from the text).
  std::ifstream in(liggghts_data("atoms.dump"));
  std::map<long long, long long> type_of_id;
  std::string line;
  int snapshot = 0;
  while (std::getline(in, line)) {
    if (line.rfind("ITEM: TIMESTEP", 0) == 0) ++snapshot;
    long long id = 0, type = 0;
    if (snapshot == 2 && std::sscanf(line.c_str(), "%lld %lld", &id, &type) == 2 &&
        line.find(' ') != std::string::npos && line.rfind("ITEM", 0) != 0 &&
        std::count(line.begin(), line.end(), ' ') >= 5)
      type_of_id[id] = type;
  }
  ASSERT_EQ(type_of_id.size(), 59u);
  for (std::size_t k = 0; k < typed.packing.size(); ++k)
    EXPECT_EQ(typed.packing.material_of(k), types.at(type_of_id.at(typed.ids[k])));
  // A type without a material, and type materials without a type column.
  const std::string unmapped = what_of([] {
    read_lammps_atom_dump(liggghts_data("atoms.dump"), "ss304", std::nullopt, {{1, "ss304"}});
  });
  EXPECT_NE(unmapped.find("atoms.dump:"), std::string::npos) << unmapped;
  EXPECT_NE(unmapped.find("is of type 2, which has no material"), std::string::npos) << unmapped;
  test::TempDir dir;
  std::string without_types = atoms_dump;
  for (std::size_t at; (at = without_types.find("id type x")) != std::string::npos;)
    without_types.replace(at, 9, "id x");
  for (const char* row : {"\n1 1 ", "\n2 1 ", "\n30 1 ", "\n10 1 ", "\n20 1 "}) {
    const std::string r = row;
    without_types.replace(without_types.find(r), r.size(), r.substr(0, r.size() - 2));
  }
  const auto untyped = dir.write("untyped.dump", without_types);
  ASSERT_EQ(read_lammps_atom_dump(untyped, "ss304").packing.size(), 3u);
  const std::string no_column = what_of([&] { read_lammps_atom_dump(untyped, "ss304", std::nullopt, types); });
  EXPECT_NE(no_column.find("has no type column"), std::string::npos) << no_column;
}

TEST(LammpsDump, TypedBedRunsAsTheSameBedWithAMaterialColumn) {
  // The two-type LIGGGHTS bed through [packing] type_materials against the same positions written as a
  // CSV with a material column (the other reader): the same k_eff; forces from the overlaps at the DEM's
  // modulus in both.
  test::TempDir dir;
  const TypeMaterials types{{1, "ss304"}, {2, "glass"}};
  const LammpsAtoms typed = read_lammps_atom_dump(liggghts_data("atoms.dump"), "ss304", std::nullopt, types);
  std::string csv = "x_m,y_m,z_m,radius_m,material\n";
  for (std::size_t k = 0; k < typed.packing.size(); ++k) {
    const auto& p = typed.packing.particles[k];
    csv += test::num(p.position_m[0]) + "," + test::num(p.position_m[1]) + "," + test::num(p.position_m[2]) + "," +
           test::num(p.radius_m) + "," + typed.packing.material_of(k) + "\n";
  }
  dir.write("bed.csv", csv);
  const std::string tail =
      "dem_youngs_modulus_Pa = 5e7\n[solid]\nmaterial = \"ss304\"\n[boundary]\nkind = \"slab\"\naxis = \"z\"\n";
  const std::string dump_scene = "[packing]\nsource = \"file\"\nformat = \"liggghts\"\npath = \"" +
                                 liggghts_data("atoms.dump").string() +
                                 "\"\ntype_materials = { 1 = \"ss304\", 2 = \"glass\" }\n" + tail;
  const RunResult from_types = test::run_text(dump_scene, dir.path());
  const RunResult from_csv = test::run_text("[packing]\nsource = \"file\"\npath = \"bed.csv\"\n" + tail, dir.path());
  EXPECT_NEAR(from_types.keff.k_eff_W_per_mK / from_csv.keff.k_eff_W_per_mK, 1.0, 1e-12);
  // No warning about materials: the scene named them.
  for (const auto& w : from_types.warnings) EXPECT_EQ(w.find("material"), std::string::npos) << w;
  // All steel, all glass: the mixed bed lies between, and two types read as one material warn.
  std::string steel = dump_scene;
  steel.replace(steel.find("type_materials"),
                steel.find('\n', steel.find("type_materials")) - steel.find("type_materials"), "timestep = 81000");
  const RunResult all_steel = test::run_text(steel, dir.path());
  std::string glass = dump_scene;
  glass.replace(glass.find("2 = \"glass\""), 11, "2 = \"ss304\"");
  glass.replace(glass.find("1 = \"ss304\""), 11, "1 = \"glass\"");
  glass.replace(glass.find("2 = \"ss304\""), 11, "2 = \"glass\"");
  const RunResult all_glass = test::run_text(glass, dir.path());
  EXPECT_LT(from_types.keff.k_eff_W_per_mK, all_steel.keff.k_eff_W_per_mK);
  EXPECT_GT(from_types.keff.k_eff_W_per_mK, all_glass.keff.k_eff_W_per_mK);
  bool warned = false;
  for (const auto& w : all_steel.warnings) warned = warned || w.find("atoms are of 2 types") != std::string::npos;
  EXPECT_TRUE(warned);
  // A type mapped to an unknown solid names the scene key.
  std::string unknown = dump_scene;
  unknown.replace(unknown.find("\"glass\""), 7, "\"basalt\"");
  const std::string message = what_of([&] { test::run_text(unknown, dir.path()); });
  EXPECT_NE(message.find("[packing] type_materials"), std::string::npos) << message;
  EXPECT_NE(message.find("unknown solid \"basalt\""), std::string::npos) << message;
}
