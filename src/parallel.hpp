// The MPI environment, for the hypre back end: started on first use (or at program start under an MPI
// launcher) and finalized at exit. Without mpirun the process is its own one-rank world.
#pragma once

namespace tpdnet::parallel {

// Initializes MPI (and hypre) unless already done; safe to call repeatedly.
void ensure_started();
// True when this process was started by an MPI launcher (mpirun / mpiexec).
bool launched_by_mpi();
int rank();  // 0 when MPI has not been started
int size();  // 1 when MPI has not been started
inline bool is_root() { return rank() == 0; }

}  // namespace tpdnet::parallel
