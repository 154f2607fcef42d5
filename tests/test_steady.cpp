// The sparse SPD solver interface: CHOLMOD against a dense Cholesky (Eigen), symbolic re-use, and
// failures as a status rather than a wrong answer.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

#include "tpdnet/error.hpp"
#include "tpdnet/solvers/sparse_spd_solver.hpp"

namespace tpdnet {
namespace {

// The lower triangle of a dense symmetric matrix as CSC (its nonzeros and every diagonal entry).
SymmetricCsc lower_csc(const Eigen::MatrixXd& dense) {
  const int n = static_cast<int>(dense.rows());
  SymmetricCsc m;
  m.n = n;
  m.col_ptr.push_back(0);
  for (int c = 0; c < n; ++c) {
    for (int r = c; r < n; ++r)
      if (r == c || dense(r, c) != 0.0) m.row_index.push_back(r), m.values.push_back(dense(r, c));
    m.col_ptr.push_back(static_cast<int>(m.row_index.size()));
  }
  return m;
}

// A random weighted graph Laplacian plus a positive diagonal shift (a grounded network), as lower CSC.
SymmetricCsc random_grounded_laplacian(int n, unsigned seed, Eigen::MatrixXd& dense, double shift = 0.1) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> w(0.1, 10.0);
  std::uniform_int_distribution<int> pick(0, n - 1);
  dense = Eigen::MatrixXd::Zero(n, n);
  for (int e = 0; e < 4 * n; ++e) {
    const int a = pick(rng), b = pick(rng);
    if (a == b) continue;
    const double h = w(rng);
    dense(a, a) += h, dense(b, b) += h, dense(a, b) -= h, dense(b, a) -= h;
  }
  for (int i = 0; i < n; ++i) dense(i, i) += shift;
  return lower_csc(dense);
}

class SolverConformance : public ::testing::TestWithParam<std::string> {};

// The iterative back end runs to a relative residual well below the accuracy these tests ask for.
const IterativeOptions tight{1e-14, 2000, 0.5};

TEST_P(SolverConformance, MatchesDenseCholesky) {
  Eigen::MatrixXd dense;
  const SymmetricCsc m = random_grounded_laplacian(300, 7, dense);
  auto solver = make_sparse_spd_solver(GetParam(), tight);
  ASSERT_TRUE(solver->analyze(m).ok());
  ASSERT_TRUE(solver->factorize(m).ok());
  Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(300, -1.0, 2.0);
  std::vector<double> rhs(b.data(), b.data() + b.size()), x;
  ASSERT_TRUE(solver->solve(rhs, x).ok());
  const Eigen::VectorXd ref = dense.llt().solve(b);
  for (int i = 0; i < 300; ++i) EXPECT_NEAR(x[static_cast<std::size_t>(i)], ref(i), 1e-10 * ref.cwiseAbs().maxCoeff());
  // The product used for residuals agrees with the dense one.
  std::vector<double> y;
  m.multiply(x, y);
  for (int i = 0; i < 300; ++i) EXPECT_NEAR(y[static_cast<std::size_t>(i)], b(i), 1e-9);
}

TEST_P(SolverConformance, RefactorizesNewValuesWithTheSameAnalysis) {
  Eigen::MatrixXd dense;
  SymmetricCsc m = random_grounded_laplacian(200, 11, dense);
  auto solver = make_sparse_spd_solver(GetParam(), tight);
  ASSERT_TRUE(solver->analyze(m).ok());
  for (double scale : {1.0, 3.0, 0.01}) {
    SymmetricCsc s = m;
    for (double& v : s.values) v *= scale;
    ASSERT_TRUE(solver->factorize(s).ok());
    std::vector<double> rhs(200, 1.0), x;
    ASSERT_TRUE(solver->solve(rhs, x).ok());
    const Eigen::VectorXd ref = (scale * dense).llt().solve(Eigen::VectorXd::Ones(200));
    for (int i = 0; i < 200; ++i) EXPECT_NEAR(x[static_cast<std::size_t>(i)] / ref(i), 1.0, 1e-10);
  }
}

TEST_P(SolverConformance, SingularOrIndefiniteIsAStatusNotAnAnswer) {
  Eigen::MatrixXd dense;
  SymmetricCsc m = random_grounded_laplacian(50, 3, dense, 0.0);          // a pure Laplacian: singular
  for (std::size_t k = 0; k < m.values.size(); ++k) m.values[k] *= -1.0;  // negative definite
  auto solver = make_sparse_spd_solver(GetParam(), tight);
  ASSERT_TRUE(solver->analyze(m).ok());
  const LinearSolveSummary f = solver->factorize(m);
  EXPECT_EQ(f.status, SolveStatus::not_positive_definite) << f.message;
  std::vector<double> rhs(50, 1.0), x;
  EXPECT_FALSE(solver->solve(rhs, x).ok());
}

INSTANTIATE_TEST_SUITE_P(Backends, SolverConformance, ::testing::Values("cholmod", "amg", "pcg-ic"));

TEST(PcgIc, ZeroFillFactorIsExactOnATree) {
  // A weighted random tree (each node joined to one earlier node) plus grounding: Cholesky of a tree in
  // this order makes no fill, so IC(0) is the exact factor and CG converges in one iteration (Meijerink &
  // van der Vorst 1977). Any error in the factorization shows as more iterations.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> w(0.1, 10.0);
  const int n = 200;
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  for (int i = 1; i < n; ++i) {
    const int parent = std::uniform_int_distribution<int>(0, i - 1)(rng);
    const double h = w(rng);
    // Node i before its parent: eliminating a leaf first adds nothing outside the pattern.
    const int a = n - 1 - i, b = n - 1 - parent;
    dense(a, a) += h, dense(b, b) += h, dense(a, b) -= h, dense(b, a) -= h;
  }
  dense(n - 1, n - 1) += 1.0;  // the root is grounded
  const SymmetricCsc m = lower_csc(dense);
  // A tolerance rounding reaches in one exact step (1e-14 may need a second).
  auto solver = make_sparse_spd_solver("pcg-ic", IterativeOptions{1e-10, 100, 0.5});
  ASSERT_TRUE(solver->analyze(m).ok());
  ASSERT_TRUE(solver->factorize(m).ok());
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 1.0, 2.0);
  std::vector<double> rhs(b.data(), b.data() + n), x;
  ASSERT_TRUE(solver->solve(rhs, x).ok());
  EXPECT_EQ(solver->last_iterations(), 1);
  const Eigen::VectorXd ref = dense.ldlt().solve(b);
  for (int i = 0; i < n; ++i) EXPECT_NEAR(x[static_cast<std::size_t>(i)] / ref(i), 1.0, 1e-10);
}

TEST(SolverFactory, UnknownNameIsAnError) { EXPECT_THROW(make_sparse_spd_solver("mumps"), Error); }

}  // namespace
}  // namespace tpdnet
