// A scene to k_eff through the installed library: keff_of_scene [SCENE.toml] (the embedded default
// scene when none is given). Prints k_eff in W/(m K) and the solver's reason.
#include <iostream>

#include "tpdnet/base/error.hpp"
#include "tpdnet/run/run.hpp"
#include "tpdnet/scene/scene.hpp"

int main(int argc, char** argv) {
  try {
    const tpdnet::Scene scene = argc > 1 ? tpdnet::load_scene(argv[1]) : tpdnet::default_scene();
    const tpdnet::RunResult result = tpdnet::run_scene(scene, tpdnet::MaterialLibrary::builtin());
    if (!result.ok()) {
      std::cerr << "solve failed: " << result.failure() << "\n";
      return 3;
    }
    std::cout << scene.name << ": k_eff = " << result.keff.k_eff_W_per_mK << " W/(m K) (" << result.solver_reason
              << ")\n";
  } catch (const tpdnet::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
