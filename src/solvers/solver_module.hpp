// Private: the linear-solver back ends built as modules beside the library, loaded on first use so that
// their libraries cost nothing in runs that do not take them: libtpdnet_amg.so (hypre BoomerAMG-PCG and
// MPI, about twenty shared libraries) and libtpdnet_cholmod.so (CHOLMOD and its BLAS; OpenBLAS alone
// costs ~7 ms of every start: 14 000 symbol relocations and its thread pool).
#pragma once

#include <memory>
#include <string>

#include "solvers/struct_grid_system.hpp"
#include "tpdnet/solvers/sparse_spd_solver.hpp"

namespace tpdnet {

// What a module exports (one C entry point returns it). Bump abi when the table changes.
struct SolverModule {
  int abi = 0;
  std::unique_ptr<SparseSpdSolver> (*make_solver)(const IterativeOptions&) = nullptr;
  // The MPI world (the AMG module only; null elsewhere).
  void (*start)() = nullptr;                                    // MPI and hypre, once per process
  int (*rank)() = nullptr;                                      // of MPI_COMM_WORLD (0 before start)
  int (*size)() = nullptr;                                      // (1 before start)
  void (*sum_over_ranks)(double* values, int count) = nullptr;  // in place, on every rank
  // The resolved solve's structured-grid CG (the AMG module only): consumes the system's arrays.
  StructGridSolution (*solve_struct_grid)(StructGridSystem& system) = nullptr;
};
inline constexpr int solver_module_abi = 5;

enum class ModuleName { amg = 0, cholmod = 1 };

// Loads libtpdnet_<name>.so once, from the folder of the library that holds this code; throws
// tpdnet::Error naming the file and the loader's message when it cannot.
const SolverModule& solver_module(ModuleName name);
// The module if it has been loaded, else null (never loads).
const SolverModule* loaded_solver_module(ModuleName name);

}  // namespace tpdnet

extern "C" const tpdnet::SolverModule* tpdnet_solver_module_entry();
