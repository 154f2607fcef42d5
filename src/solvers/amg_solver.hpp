// hypre BoomerAMG-preconditioned CG behind SparseSpdSolver; the hypre objects live only here. Rows are
// split in contiguous blocks over the MPI ranks (one rank without mpirun); every rank gets the whole x.
#pragma once

#include <memory>

#include "tpdnet/solvers/sparse_spd_solver.hpp"

namespace tpdnet {

class AmgSolver final : public SparseSpdSolver {
 public:
  explicit AmgSolver(const IterativeOptions& options);
  ~AmgSolver() override;
  AmgSolver(const AmgSolver&) = delete;
  AmgSolver& operator=(const AmgSolver&) = delete;

  std::string name() const override { return "amg"; }
  LinearSolveSummary analyze(const SymmetricCsc& matrix) override;
  LinearSolveSummary factorize(const SymmetricCsc& matrix) override;
  LinearSolveSummary solve(const std::vector<double>& rhs, std::vector<double>& x) override;
  int last_iterations() const override { return iterations_; }

 private:
  struct Hypre;
  void release();
  IterativeOptions options_;
  std::unique_ptr<Hypre> h_;
  int n_ = 0;
  std::size_t nnz_ = 0;  // entries of the analysed lower triangle
  int lo_ = 0, hi_ = 0;  // owned rows [lo_, hi_)
  bool ready_ = false;
  int iterations_ = 0;
};

}  // namespace tpdnet
