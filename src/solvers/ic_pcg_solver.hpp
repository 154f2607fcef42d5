// Conjugate gradients preconditioned by a zero-fill incomplete Cholesky factor of the matrix's own
// pattern (IterativeOptions::ic_relaxation; plain IC(0) if the relaxed factor breaks down), behind
// SparseSpdSolver: an iterative back end for 3-D beds that needs neither MPI nor hypre. The free-node
// systems are grounded graph Laplacians, symmetric M-matrices, for which IC(0) exists without breakdown
// (Meijerink & van der Vorst, Math. Comp. 31 (1977) 148); the rows keep the network's (RCM) order.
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
  // z = (L L^T)^-1 r with the factor in factor_ (the pattern of matrix_, diagonal first in a column).
  void precondition(const std::vector<double>& r, std::vector<double>& z) const;
  // The factor of matrix_ with relaxation `omega` into factor_: -1, or the column whose pivot failed.
  int incomplete_cholesky(double omega);
  IterativeOptions options_;
  SymmetricCsc matrix_;                   // the analysed pattern with the factorized values (its product drives CG)
  std::vector<double> factor_;            // L on matrix_'s lower pattern
  std::vector<double> inverse_diagonal_;  // 1 / L_jj: the solves multiply
  bool ready_ = false;
  int iterations_ = 0;
};

}  // namespace tpdnet
