// Conjugate gradients preconditioned by a diagonal-modified incomplete Cholesky factor (DIC: L's
// off-diagonal entries are the matrix's own, only the pivots are computed; IterativeOptions::ic_relaxation
// moves that fraction of the dropped fill onto them, plain DIC if the relaxed pivots fail), behind
// SparseSpdSolver: an iterative back end for 3-D beds that needs neither MPI nor hypre. Because the factor
// shares A's off-diagonals, CG runs on the split-preconditioned matrix by Eisenstat's trick (SIAM J. Sci.
// Stat. Comput. 2 (1981) 1): one forward and one backward triangular solve an iteration and no product
// with A. The free-node systems are grounded graph Laplacians, diagonally dominant M-matrices; the rows
// keep the network's (RCM) order.
#pragma once

#include <vector>

#include "tpdnet/solvers/sparse_spd_solver.hpp"

namespace tpdnet {

class IcPcgSolver final : public SparseSpdSolver {
 public:
  explicit IcPcgSolver(const IterativeOptions& options) : options_(options) {}

  std::string name() const override { return "pcg-ic"; }
  LinearSolveSummary analyze(const SymmetricCsc& matrix) override;
  LinearSolveSummary factorize(const SymmetricCsc& matrix) override;
  LinearSolveSummary solve(const std::vector<double>& rhs, std::vector<double>& x) override;
  LinearSolveSummary solve_from(const std::vector<double>& rhs, std::vector<double>& x) override;
  bool warm_starts() const override { return true; }
  int last_iterations() const override { return iterations_; }

 private:
  // The pivots of matrix_ with relaxation `omega` into pivot_: -1, or the column whose pivot failed.
  int diagonal_pivots(double omega);
  // y = P^-1 y and y = P^-T y in place, P = D + L (D the pivots, L matrix_'s strictly lower part).
  void forward_solve(double* y) const;
  void backward_solve(double* y) const;
  // q = S P^-1 A P^-T S v (S = D^1/2), the preconditioned matrix, by Eisenstat's splitting
  // A = P + P^T + (diag(A) - 2 D); t and w are work arrays.
  void apply_preconditioned(const double* v, double* q, double* t, double* w) const;
  // y = P S^-1 v (the true residual from the preconditioned one).
  void unscale_residual(const double* v, double* y) const;
  IterativeOptions options_;
  SymmetricCsc matrix_;                 // the analysed pattern with the factorized values
  std::vector<double> inverse_pivot_;   // 1 / D_jj
  std::vector<double> sqrt_pivot_;      // S_jj = D_jj^1/2
  std::vector<double> splitting_diag_;  // A_jj - 2 D_jj
  bool ready_ = false;
  int iterations_ = 0;
};

}  // namespace tpdnet
