// Private: the interface of the AMG module (libtpdnet_amg.so: hypre BoomerAMG-PCG and MPI), which the
// library loads on demand beside itself, so that MPI and hypre (about twenty shared libraries) cost
// nothing in runs that do not take the AMG path.
#pragma once

#include <memory>

#include "tpdnet/solvers/sparse_spd_solver.hpp"

namespace tpdnet {

// What the module exports (one C entry point returns it). Bump abi when the table changes.
struct AmgModule {
  int abi = 0;
  void (*start)() = nullptr;  // MPI and hypre, once per process
  int (*rank)() = nullptr;    // of MPI_COMM_WORLD (0 before start)
  int (*size)() = nullptr;    // (1 before start)
  std::unique_ptr<SparseSpdSolver> (*make_solver)(const IterativeOptions&) = nullptr;
};
inline constexpr int amg_module_abi = 1;

// Loads the module once (from the folder of the library that holds this code); throws tpdnet::Error
// naming the file and the loader's message when it cannot.
const AmgModule& amg_module();
// The module if it has been loaded, else null (never loads).
const AmgModule* loaded_amg_module();

}  // namespace tpdnet

extern "C" const tpdnet::AmgModule* tpdnet_amg_module_entry();
