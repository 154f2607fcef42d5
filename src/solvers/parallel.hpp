// The MPI world of the hypre back end. MPI and hypre live in the AMG module (libtpdnet_amg.so), which is
// loaded and started on first use (or at program start under an MPI launcher); a process that never
// takes the AMG path loads neither. Without mpirun the process is its own one-rank world.
#pragma once

namespace tpdnet::parallel {

// Loads the AMG module and initializes MPI and hypre unless already done; safe to call repeatedly.
// Throws tpdnet::Error when the module cannot be loaded.
void ensure_started();
// True when this process was started by an MPI launcher (mpirun / mpiexec); reads the environment only.
bool launched_by_mpi();
int rank();  // 0 when MPI has not been started
int size();  // 1 when MPI has not been started
inline bool is_root() { return rank() == 0; }
// Sums `count` values over the ranks, in place on every rank (nothing to do in a one-rank world).
void sum_over_ranks(double* values, int count);

}  // namespace tpdnet::parallel
