// Private: the resolved solve's linear system on a structured grid (a symmetric 7-point stencil) and what
// its solve returns, as handed to hypre's Struct interface in the hypre module (libtpdnet_amg.so).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace tpdnet {

// A coupling off the stencil between two cells (a contact neck smaller than the cells, resolve/neck_link):
// rows a and b read -G x_b and -G x_a, and G is already in both diagonals.
struct GridLink {
  std::size_t a = 0, b = 0;
  double conductance_W_per_K = 0.0;
};

// Cells are numbered x fastest, then y, then z. Row c reads
//   diagonal[c] x_c - west[c] x_{c-x} - south[c] x_{c-y} - down[c] x_{c-z} - (the same of the +x, +y, +z
//   neighbours, whose own west/south/down entries hold them) = rhs[c],
// so the matrix is symmetric by construction. An entry that would reach outside the grid must be 0, but
// along a periodic axis, where the first cell's west (south, down) entry couples it to the last cell.
struct StructGridSystem {
  std::array<int, 3> cells{0, 0, 0};
  std::array<bool, 3> periodic{false, false, false};  // axes whose last cell neighbours the first
  std::vector<double> west, south, down;              // couplings to the -x, -y, -z neighbour (>= 0)
  std::vector<double> diagonal;                       // > 0 on every row
  std::vector<GridLink> links;                        // off-stencil couplings (none: hypre's CG alone)
  // With links: the body (sphere) of each cell, -1 for none, for the preconditioner's coarse correction on the
  // bodies (the network the links make between them); empty: none.
  std::vector<std::int32_t> aggregate;
  std::vector<double> rhs;
  std::vector<double> guess;          // initial iterate (empty: zero)
  double relative_tolerance = 1e-10;  // of ||b - A x||_2 / ||b||_2
  int max_iterations = 2000;
  bool smg = false;  // SMG instead of PFMG as CG's preconditioner (more robust, several times slower)
  // Called with each converged iterate: false asks for more, and CG goes on from it with a tolerance 100
  // times smaller, down to min_tolerance (the caller's physical check, e.g. that the heat flows balance).
  std::function<bool(const std::vector<double>& x)> accept;
  double min_tolerance = 1e-15;
};

struct StructGridSolution {
  std::vector<double> x;
  int iterations = 0;
  double relative_residual = 0.0;
  bool converged = false;
  double final_tolerance = 0.0;  // the tolerance the last CG run met (smaller than asked when accept wanted more)
  std::string message;           // why not, when not
  std::string note;              // what else happened (a PFMG breakdown solved again with SMG), when anything
  double setup_s = 0.0, solve_s = 0.0;
};

}  // namespace tpdnet
