// Private: the hypre module's structured-grid solve (CG preconditioned by PFMG or SMG) of a
// StructGridSystem. Consumes the system's arrays as soon as hypre holds its copy.
#pragma once

#include "solvers/struct_grid_system.hpp"

namespace tpdnet {

StructGridSolution solve_struct_grid(StructGridSystem& system);

}  // namespace tpdnet
