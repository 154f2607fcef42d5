// The CHOLMOD module's side (libtpdnet_cholmod.so): the entry point that hands the library its table.
#include "solvers/cholmod_solver.hpp"
#include "solvers/solver_module.hpp"

namespace tpdnet {

namespace {

std::unique_ptr<SparseSpdSolver> make_solver(const IterativeOptions&) { return std::make_unique<CholmodSolver>(); }

const SolverModule table{solver_module_abi, &make_solver};

}  // namespace

}  // namespace tpdnet

extern "C" const tpdnet::SolverModule* tpdnet_solver_module_entry() { return &tpdnet::table; }
