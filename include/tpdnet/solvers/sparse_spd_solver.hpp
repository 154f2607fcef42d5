// Sparse symmetric positive definite linear solvers behind one interface, chosen by name: CHOLMOD
// (direct), hypre BoomerAMG-preconditioned CG and incomplete-Cholesky CG (iterative). No C library types appear here.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace tpdnet {

// A symmetric matrix by its lower triangle in compressed sparse columns; row indices ascend within a
// column and the diagonal entry comes first.
struct SymmetricCsc {
  int n = 0;
  std::vector<int> col_ptr;    // size n + 1
  std::vector<int> row_index;  // size nnz
  std::vector<double> values;  // size nnz

  // y = A x using both triangles (y resized to n; x and y of n entries for the pointer form).
  void multiply(const std::vector<double>& x, std::vector<double>& y) const;
  void multiply(const double* x, double* y) const;
};

enum class SolveStatus { ok, not_positive_definite, failed };
std::string to_string(SolveStatus status);

struct LinearSolveSummary {
  SolveStatus status = SolveStatus::ok;
  std::string message;
  bool ok() const { return status == SolveStatus::ok; }
};

// A cheap necessary condition of positive definiteness for the back ends that do not factorize exactly:
// every diagonal entry positive and finite. Not ok (not_positive_definite, naming `solver`, the column and
// its value) otherwise. Columns [first, end) only, when given (a rank's own rows).
LinearSolveSummary check_positive_diagonal(const SymmetricCsc& matrix, std::string_view solver, int first = 0,
                                           int end = -1);

// Settings of an iterative back end.
struct IterativeOptions {
  double tolerance = 1e-12;  // relative residual ||b - A x|| / ||b|| to reach
  int max_iterations = 1000;
  double strong_threshold = 0.5;  // BoomerAMG strength threshold (0.25 suits 2-D, 0.5 3-D)
  // pcg-ic: the fraction of each dropped fill-in moved onto the pivots (relaxed modified incomplete
  // Cholesky: 0 is plain DIC, 1 the row-sum-preserving modified factor of Gustafsson, BIT 18 (1978) 142).
  // Measured: CG iterations on the 1e4 sc lattice 52 at 0, 36 at 0.9, 47 at 1 (with IC(0), which equals
  // DIC on a graph without triangles); on the shipped 3-D DEM bed 35 at 0.9.
  double ic_relaxation = 0.9;
};

class SparseSpdSolver {
 public:
  virtual ~SparseSpdSolver() = default;
  virtual std::string name() const = 0;
  // Symbolic analysis (fill-reducing ordering) of the pattern; re-used by every factorize() until the
  // next analyze().
  virtual LinearSolveSummary analyze(const SymmetricCsc& matrix) = 0;
  // Numeric factorization of a matrix with the analysed pattern (values may differ).
  virtual LinearSolveSummary factorize(const SymmetricCsc& matrix) = 0;
  // x = A^-1 rhs with the current factorization.
  virtual LinearSolveSummary solve(const std::vector<double>& rhs, std::vector<double>& x) = 0;
  // The same, starting from the guess in x (of n entries) where the back end iterates: the tolerance
  // stays relative to rhs, so a close guess only saves iterations. A direct back end ignores the guess.
  virtual LinearSolveSummary solve_from(const std::vector<double>& rhs, std::vector<double>& x) {
    return solve(rhs, x);
  }
  // Whether solve_from uses the guess.
  virtual bool warm_starts() const { return false; }
  // Iterations of the last solve (0 for a direct solver).
  virtual int last_iterations() const { return 0; }
};

// The back ends by name: "cholmod" (CHOLMOD supernodal Cholesky), "amg" (hypre BoomerAMG-PCG, loaded
// on first use with MPI), "pcg-ic" (CG with a diagonal-modified incomplete Cholesky preconditioner, single process).
const std::vector<std::string>& sparse_spd_solver_names();
// The back end `name` with `options` (iterative ones). Throws tpdnet::Error listing the known names otherwise.
std::unique_ptr<SparseSpdSolver> make_sparse_spd_solver(std::string_view name, const IterativeOptions& options = {});

}  // namespace tpdnet
