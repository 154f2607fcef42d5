// Conjugate gradients preconditioned by an incomplete Cholesky factor (Eigen's IncompleteCholesky,
// AMD-ordered, with its diagonal shift for robustness) behind SparseSpdSolver: an iterative back end for
// 3-D beds that needs neither MPI nor hypre.
#pragma once

#include <memory>

#include "tpdnet/solvers/sparse_spd_solver.hpp"

namespace tpdnet {

class IcPcgSolver final : public SparseSpdSolver {
 public:
  explicit IcPcgSolver(const IterativeOptions& options);
  ~IcPcgSolver() override;
  IcPcgSolver(const IcPcgSolver&) = delete;
  IcPcgSolver& operator=(const IcPcgSolver&) = delete;

  std::string name() const override { return "pcg-ic"; }
  LinearSolveSummary analyze(const SymmetricCsc& matrix) override;
  LinearSolveSummary factorize(const SymmetricCsc& matrix) override;
  LinearSolveSummary solve(const std::vector<double>& rhs, std::vector<double>& x) override;
  int last_iterations() const override { return iterations_; }

 private:
  struct Eigen;
  IterativeOptions options_;
  std::unique_ptr<Eigen> e_;
  SymmetricCsc matrix_;  // the factorized matrix (its product drives CG)
  bool ready_ = false;
  int iterations_ = 0;
};

}  // namespace tpdnet
