// The CHOLMOD module's side (libtpdnet_cholmod.so): the entry point that hands the library its table.
#include <dlfcn.h>

#include <cstdlib>

#include "solvers/cholmod_solver.hpp"
#include "solvers/solver_module.hpp"

namespace tpdnet {

namespace {

// OpenBLAS's threads busy-wait (sched_yield) between BLAS calls. For CHOLMOD on these beds they cost
// more than they give, and ruinously when the cores are shared: a 1e4-sphere model re-solved through
// its re-used factorization took 150 ms per point with OpenBLAS's 2 threads while another build ran,
// 7.7 ms with one (bench/bench_python.py's bed, Model.k_eff; 6.6 -> 4.6 ms on an idle machine). One
// thread unless the user asks otherwise (OPENBLAS_NUM_THREADS); a BLAS other than OpenBLAS is left alone.
void single_threaded_openblas() {
  if (std::getenv("OPENBLAS_NUM_THREADS")) return;
  for (const char* name : {"libopenblas.so.0", "libblas.so.3"}) {
    void* blas = dlopen(name, RTLD_LAZY | RTLD_NOLOAD);
    if (!blas) continue;
    using SetThreads = void (*)(int);
    const auto set = reinterpret_cast<SetThreads>(dlsym(blas, "openblas_set_num_threads"));
    dlclose(blas);
    if (set) {
      set(1);
      return;
    }
  }
}

std::unique_ptr<SparseSpdSolver> make_solver(const IterativeOptions&) {
  static const bool once = (single_threaded_openblas(), true);
  (void)once;
  return std::make_unique<CholmodSolver>();
}

const SolverModule table{solver_module_abi, &make_solver};

}  // namespace

}  // namespace tpdnet

extern "C" const tpdnet::SolverModule* tpdnet_solver_module_entry() { return &tpdnet::table; }
