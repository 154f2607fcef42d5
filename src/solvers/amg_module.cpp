// The AMG module's side (libtpdnet_amg.so): MPI start-up and shutdown behind a function-local guard (the
// one process-wide resource MPI imposes) and the entry point that hands the library its table.
#include <HYPRE_utilities.h>
#include <mpi.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#include "solvers/amg_solver.hpp"
#include "solvers/parallel.hpp"
#include "solvers/solver_module.hpp"
#include "solvers/struct_grid_solver.hpp"

namespace tpdnet {

namespace {

// Open MPI's singletons all name their session directory <tmp>/ompi.<host>.<uid>/jf.0, and one that ends
// removes it under another that is starting: "A call to mkdir was unable to create the desired directory
// ... orte_init failed" (seen once in CI between two test processes). Each process that starts MPI alone
// gets a directory of its own as Open MPI's tmpdir base, removed after MPI_Finalize.
std::string private_session_base() {
  std::error_code ec;
  const std::filesystem::path tmp = std::filesystem::temp_directory_path(ec);
  std::string pattern = (ec ? std::filesystem::path("/tmp") : tmp).string() + "/tpdnet-mpi-XXXXXX";
  if (!mkdtemp(pattern.data())) return {};  // then Open MPI's default, as before
  return pattern;
}

struct Guard {
  bool we_started = false;
  std::string session_base;  // ours to remove
  Guard() {
    int initialized = 0;
    MPI_Initialized(&initialized);
    if (!initialized) {
      // A process not started by mpirun is a one-rank world: Open MPI need neither start its runtime
      // daemon nor probe the network transports (measured: MPI_Init 0.36-0.47 s -> 0.10 s). The user's
      // own settings win (overwrite = 0).
      if (!parallel::launched_by_mpi()) {
        setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
        setenv("OMPI_MCA_pml", "ob1", 0);
        setenv("OMPI_MCA_btl", "self", 0);
        if (!std::getenv("OMPI_MCA_orte_tmpdir_base")) {
          session_base = private_session_base();
          if (!session_base.empty()) setenv("OMPI_MCA_orte_tmpdir_base", session_base.c_str(), 1);
        }
      }
      MPI_Init(nullptr, nullptr);
      we_started = true;
    }
    HYPRE_Init();
  }
  ~Guard() {
    HYPRE_Finalize();
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (we_started && !finalized) MPI_Finalize();
    if (!session_base.empty()) {
      std::error_code ec;  // nothing to report at exit: a leftover folder in the temp directory at worst
      std::filesystem::remove_all(session_base, ec);
    }
  }
};

void start() { static const Guard guard; }

int rank() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) return 0;
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int size() {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (!initialized) return 1;
  int s = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
}

void sum_over_ranks(double* values, int count) {
  int initialized = 0;
  MPI_Initialized(&initialized);
  if (initialized && count > 0) MPI_Allreduce(MPI_IN_PLACE, values, count, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
}

std::unique_ptr<SparseSpdSolver> make_solver(const IterativeOptions& options) {
  return std::make_unique<AmgSolver>(options);
}

StructGridSolution struct_grid(StructGridSystem& system) {
  start();
  return solve_struct_grid(system);
}

const SolverModule table{solver_module_abi, &make_solver, &start, &rank, &size, &sum_over_ranks, &struct_grid};

}  // namespace

}  // namespace tpdnet

extern "C" const tpdnet::SolverModule* tpdnet_solver_module_entry() { return &tpdnet::table; }
