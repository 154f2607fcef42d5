// Loading the solver modules (dlopen) on first use, and the MPI world's queries routed through the AMG one.
#include <dlfcn.h>

#include <array>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <mutex>

#include "solvers/parallel.hpp"
#include "solvers/solver_module.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet {

namespace {

// The loaded modules: each written once under the mutex, read without it afterwards (a process-wide
// resource, like MPI itself).
std::array<std::atomic<const SolverModule*>, 2> loaded{};

// Each module's back-end name and file, in ModuleName's order.
struct ModuleFile {
  const char* solver;
  const char* file;
};
constexpr std::array<ModuleFile, 2> files{{{"amg", "libtpdnet_amg.so"}, {"cholmod", "libtpdnet_cholmod.so"}}};

std::size_t slot(ModuleName name) { return static_cast<std::size_t>(name); }

std::filesystem::path module_path(ModuleName name) {
  const char* file = files[slot(name)].file;
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&solver_module), &info) != 0 && info.dli_fname)
    return std::filesystem::path(info.dli_fname).parent_path() / file;
  return file;
}

}  // namespace

const SolverModule* loaded_solver_module(ModuleName name) { return loaded[slot(name)].load(std::memory_order_acquire); }

const SolverModule& solver_module(ModuleName name) {
  if (const SolverModule* m = loaded_solver_module(name)) return *m;
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  if (const SolverModule* m = loaded_solver_module(name)) return *m;
  const std::filesystem::path path = module_path(name);
  // Kept loaded for the process's life (MPI cannot be restarted).
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle)
    throw Error("steady solver: ", std::string("the ") + files[slot(name)].solver + " back end cannot be loaded (" +
                                       dlerror() + "): rebuild (the module is built beside the library)");
  using Entry = const SolverModule* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, "tpdnet_solver_module_entry"));
  const SolverModule* m = entry ? entry() : nullptr;
  if (!m || m->abi != solver_module_abi)
    throw Error(path.string(), "is not a solver module of this tpdnet build (rebuild it with the library)");
  loaded[slot(name)].store(m, std::memory_order_release);
  return *m;
}

namespace parallel {

void ensure_started() { solver_module(ModuleName::amg).start(); }

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

int rank() {
  const SolverModule* m = loaded_solver_module(ModuleName::amg);
  return m ? m->rank() : 0;
}

int size() {
  const SolverModule* m = loaded_solver_module(ModuleName::amg);
  return m ? m->size() : 1;
}

void sum_over_ranks(double* values, int count) {
  const SolverModule* m = loaded_solver_module(ModuleName::amg);
  if (m) m->sum_over_ranks(values, count);
}

}  // namespace parallel

}  // namespace tpdnet
