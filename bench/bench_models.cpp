// Network assembly per conduction model, against vargas2002 in one run: the near-pair search plus the
// pair conductances and the network (pruning included), on the 22^3 simple cubic lattice (10 648 spheres)
// and on the shipped 3-D DEM bed (10 000), both in air at 1 atm, best of 5 in one process. The issue's
// target: at most 2x vargas2002. Both ratios are printed: of what the model adds (near pairs, conductances,
// network) and of the whole assembly from the packing (with the contact search every model shares).
// Then the radical tessellation alone (voro++, serial), which every face model needs before any
// conductance, against vargas2002's whole assembly: the floor under the face models' ratio.
//   ./build/bench/bench_models [data-dir]      (data-dir defaults to the source tree's data/)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include "tpdnet/physics/conduction_model.hpp"
#include "tpdnet/run/run.hpp"
#include "tpdnet/tessellation/face_pairs.hpp"
#include "tpdnet/tessellation/laguerre.hpp"

namespace {

using namespace tpdnet;

std::string lattice_scene(const std::string& model) {
  return "[packing]\nsource = \"lattice\"\nlattice = \"sc\"\ncells = [22, 22, 22]\nradius_m = 3e-3\n"
         "contact_force_N = 3.0\n[solid]\nmaterial = \"ss304\"\n[fluid]\ngas = \"air\"\npressure_Pa = 101325.0\n"
         "[conduction]\nmodel = \"" +
         model + "\"\n[boundary]\nkind = \"slab\"\naxis = \"z\"\n";
}

std::string dem_scene(const std::string& model) {
  return "[packing]\nsource = \"file\"\npath = \"packings/coaxial3d_ss304_10kg.csv\"\n"
         "contacts = \"packings/coaxial3d_ss304_10kg.contacts.csv\"\n[fluid]\ngas = \"air\"\npressure_Pa = 101325.0\n"
         "[conduction]\nmodel = \"" +
         model + "\"\n[boundary]\nkind = \"coaxial\"\naxis = \"z\"\nR1_m = 0.012\nR2_m = 0.054\n";
}

struct Cost {
  double contacts_s = 1e30, near_s = 1e30, network_s = 1e30;
  // What the model adds to or changes in the assembly: its near pairs, its conductances and the network.
  double assembly_s() const { return near_s + network_s; }
  // Everything from the packing to the network, the contact search and boundary sets (the same for
  // every model) included.
  double whole_s() const { return contacts_s + near_s + network_s; }
};

Cost measure(const std::string& text, const std::filesystem::path& dir, const MaterialLibrary& materials,
             std::shared_ptr<const Packing>* packing = nullptr) {
  Cost best;
  for (int rep = 0; rep < 5; ++rep) {
    const Scene scene = parse_scene(text, "bench.toml", dir);
    SceneRunner runner(scene, materials);
    const RunResult r = runner.run(scene);
    best.contacts_s = std::min(best.contacts_s, r.times.contacts_s);
    best.near_s = std::min(best.near_s, r.times.near_pairs_s);
    best.network_s = std::min(best.network_s, r.times.network_s);
    if (packing) *packing = r.packing;
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path data = argc > 1 ? argv[1] : std::filesystem::path(TPDNET_SOURCE_DIR) / "data";
  const MaterialLibrary materials = MaterialLibrary::builtin();
  std::printf(
      "ratio: near + network against vargas2002's; whole: with the contact search and boundary sets that\n"
      "every model shares (contacts_ms), against vargas2002's whole\n");
  std::printf("%-16s %-8s %12s %10s %12s %12s %8s %8s\n", "model", "bed", "contacts_ms", "near_ms", "network_ms",
              "assembly_ms", "ratio", "whole");
  std::vector<std::string> floors;
  for (const char* bed : {"sc22", "dem10k"}) {
    Cost base;
    std::shared_ptr<const Packing> packing;
    for (const auto& model : conduction_model_names()) {
      if (!make_conduction_model(model)->info().has_gas_path) continue;
      const std::string text = std::string(bed) == "sc22" ? lattice_scene(model) : dem_scene(model);
      const bool is_base = model == "vargas2002";
      const Cost c = measure(text, data, materials, is_base ? &packing : nullptr);
      if (is_base) base = c;
      std::printf("%-16s %-8s %12.3f %10.3f %12.3f %12.3f %8.2f %8.2f\n", model.c_str(), bed, 1e3 * c.contacts_s,
                  1e3 * c.near_s, 1e3 * c.network_s, 1e3 * c.assembly_s(), c.assembly_s() / base.assembly_s(),
                  c.whole_s() / base.whole_s());
    }
    double tessellation_s = 1e30;
    for (int rep = 0; rep < 5; ++rep) {
      const auto t0 = std::chrono::steady_clock::now();
      const auto t = tessellation::laguerre_tessellation(*packing, tessellation::bed_region(*packing));
      tessellation_s =
          std::min(tessellation_s, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      if (t.cells != packing->size()) std::printf("warning: %zu cells of %zu particles\n", t.cells, packing->size());
    }
    char line[200];
    std::snprintf(line, sizeof line, "%-8s tessellation alone %8.3f ms = %6.1f x vargas2002's whole assembly", bed,
                  1e3 * tessellation_s, tessellation_s / base.whole_s());
    floors.emplace_back(line);
  }
  std::printf("\nthe radical tessellation alone (voro++, serial, best of 5):\n");
  for (const auto& line : floors) std::printf("%s\n", line.c_str());
  return 0;
}
