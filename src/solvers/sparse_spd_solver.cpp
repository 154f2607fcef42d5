// The solver factory and the symmetric matrix product.
#include "tpdnet/solvers/sparse_spd_solver.hpp"

#include <algorithm>
#include <cmath>

#include "base/format.hpp"
#include "solvers/ic_pcg_solver.hpp"
#include "solvers/solver_module.hpp"
#include "tpdnet/base/error.hpp"

namespace tpdnet {

void SymmetricCsc::multiply(const std::vector<double>& x, std::vector<double>& y) const {
  y.resize(static_cast<std::size_t>(n));
  multiply(x.data(), y.data());
}

void SymmetricCsc::multiply(const double* x, double* y) const {
  // The diagonal comes first in every column: it and the column's lower entries in one pass, the
  // upper triangle's contribution to y[c] gathered in a register.
  const int* cp = col_ptr.data();
  const int* ri = row_index.data();
  const double* v = values.data();
  std::fill(y, y + n, 0.0);
  for (int c = 0; c < n; ++c) {
    const double xc = x[c];
    double yc = y[c] + v[cp[c]] * xc;
    for (int k = cp[c] + 1; k < cp[c + 1]; ++k) {
      const int r = ri[k];
      y[r] += v[k] * xc;
      yc += v[k] * x[r];
    }
    y[c] = yc;
  }
}

LinearSolveSummary check_positive_diagonal(const SymmetricCsc& m, std::string_view solver, int first, int end) {
  for (int c = std::max(first, 0); c < (end < 0 ? m.n : std::min(end, m.n)); ++c) {
    const double d = m.values[static_cast<std::size_t>(m.col_ptr[c])];
    if (!(d > 0.0 && std::isfinite(d)))
      return {SolveStatus::not_positive_definite, std::string(solver) + ": diagonal entry " + std::to_string(c) +
                                                      " is " + detail::format_number(d, "%.3g") +
                                                      " (the matrix is not positive definite)"};
  }
  return {};
}

std::string to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::ok:
      return "ok";
    case SolveStatus::not_positive_definite:
      return "not_positive_definite";
    case SolveStatus::failed:
      return "failed";
  }
  return "?";
}

const std::vector<std::string>& sparse_spd_solver_names() {
  static const std::vector<std::string> names{"cholmod", "amg", "pcg-ic"};
  return names;
}

std::unique_ptr<SparseSpdSolver> make_sparse_spd_solver(std::string_view name, const IterativeOptions& options) {
  // CHOLMOD (with its BLAS) and hypre (with MPI) are loaded on first use.
  if (name == "cholmod") return solver_module(ModuleName::cholmod).make_solver(options);
  if (name == "amg") return solver_module(ModuleName::amg).make_solver(options);
  if (name == "pcg-ic") return std::make_unique<IcPcgSolver>(options);
  throw Error("solver \"" + std::string(name) + "\"",
              "unknown linear solver (known: " + detail::join(sparse_spd_solver_names()) + ")");
}

}  // namespace tpdnet
