// Loading the AMG module (dlopen) on first use, and the MPI world's queries routed through it.
#include <dlfcn.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <initializer_list>
#include <mutex>

#include "solvers/amg_module.hpp"
#include "solvers/parallel.hpp"
#include "tpdnet/error.hpp"

namespace tpdnet {

namespace {

// The loaded module: written once under the mutex, read without it afterwards (a process-wide
// resource, like MPI itself).
std::atomic<const AmgModule*> loaded{nullptr};

std::filesystem::path module_path() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&amg_module), &info) != 0 && info.dli_fname)
    return std::filesystem::path(info.dli_fname).parent_path() / "libtpdnet_amg.so";
  return "libtpdnet_amg.so";
}

}  // namespace

const AmgModule* loaded_amg_module() { return loaded.load(std::memory_order_acquire); }

const AmgModule& amg_module() {
  if (const AmgModule* m = loaded_amg_module()) return *m;
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  if (const AmgModule* m = loaded_amg_module()) return *m;
  const std::filesystem::path path = module_path();
  // Kept loaded for the process's life (MPI cannot be restarted).
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle)
    throw Error("steady solver: ",
                std::string("the AMG back end cannot be loaded (") + dlerror() +
                    "): use solver = \"cholmod\", or rebuild (the module is built beside the library)");
  using Entry = const AmgModule* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, "tpdnet_amg_module_entry"));
  const AmgModule* m = entry ? entry() : nullptr;
  if (!m || m->abi != amg_module_abi)
    throw Error(path.string(), "is not an AMG module of this tpdnet build (rebuild it with the library)");
  loaded.store(m, std::memory_order_release);
  return *m;
}

namespace parallel {

void ensure_started() { amg_module().start(); }

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

int rank() {
  const AmgModule* m = loaded_amg_module();
  return m ? m->rank() : 0;
}

int size() {
  const AmgModule* m = loaded_amg_module();
  return m ? m->size() : 1;
}

}  // namespace parallel

}  // namespace tpdnet
