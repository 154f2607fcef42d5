// The sparse SPD solver interface: CHOLMOD against a dense Cholesky (Eigen), symbolic re-use, and
// failures as a status rather than a wrong answer.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "solvers/galerkin_guess.hpp"
#include "tpdnet/base/error.hpp"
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

TEST_P(SolverConformance, SolveFromAGuessReachesTheSameAnswer) {
  // A back end that warm-starts iterates from the guess to the same tolerance; a direct one ignores it.
  Eigen::MatrixXd dense;
  const SymmetricCsc m = random_grounded_laplacian(300, 5, dense);
  auto solver = make_sparse_spd_solver(GetParam(), tight);
  ASSERT_TRUE(solver->analyze(m).ok());
  ASSERT_TRUE(solver->factorize(m).ok());
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(300, 1.0, 2.0);
  const std::vector<double> rhs(b.data(), b.data() + b.size());
  const Eigen::VectorXd ref = dense.llt().solve(b);
  std::vector<double> x(300);
  for (int i = 0; i < 300; ++i) x[static_cast<std::size_t>(i)] = ref(i) * (1.0 + 0.01 * std::sin(i));
  ASSERT_TRUE(solver->solve_from(rhs, x).ok());
  for (int i = 0; i < 300; ++i) EXPECT_NEAR(x[static_cast<std::size_t>(i)] / ref(i), 1.0, 1e-10);
  if (solver->warm_starts()) {
    std::vector<double> cold;
    ASSERT_TRUE(solver->solve(rhs, cold).ok());
    const int cold_iterations = solver->last_iterations();
    std::vector<double> near(ref.data(), ref.data() + ref.size());
    ASSERT_TRUE(solver->solve_from(rhs, near).ok());
    EXPECT_LT(solver->last_iterations(), cold_iterations) << "a guess at the answer must save iterations";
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
  // this order makes no fill, so the diagonal incomplete factor (DIC) is the exact one and CG converges in
  // one iteration (Meijerink & van der Vorst 1977). Any error in the pivots or in Eisenstat's splitting
  // shows as more iterations.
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

// A side x side grid Laplacian with varied weights, grounded at one corner; with `triangulated`, each
// square also gets a diagonal (a triangular lattice, as a hexagonal 2-D bed's contacts form).
Eigen::MatrixXd grid_laplacian(int side, bool triangulated) {
  const int n = side * side;
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(n, n);
  auto join = [&](int a, int b, double h) { dense(a, a) += h, dense(b, b) += h, dense(a, b) -= h, dense(b, a) -= h; };
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x) {
      const int i = y * side + x;
      if (x + 1 < side) join(i, i + 1, 1.0 + 0.1 * (i % 7));
      if (y + 1 < side) join(i, i + side, 1.0 + 0.1 * (i % 5));
      if (triangulated && x + 1 < side && y + 1 < side) join(i, i + side + 1, 0.5 + 0.1 * (i % 3));
    }
  dense(0, 0) += 2.0;
  return dense;
}

TEST(PcgIc, ModifiedFactorKeepsRowSums) {
  // Modified DIC (relaxation 1) moves every dropped fill-in onto the pivots, so L D^-1 L^T has A's row
  // sums: (L D^-1 L^T) 1 = A 1. With b = A 1, the first preconditioned direction is then exactly 1 and CG
  // ends in one iteration at x = 1 (Gustafsson 1978). A 12 x 12 grid Laplacian grounded at one corner
  // fills in, so plain DIC (relaxation 0) needs more: the test sees whether the compensation is right. The
  // triangulated grid also has fill onto entries the pattern holds, which DIC drops as well (its
  // off-diagonals stay A's) and must compensate the same way.
  for (const bool triangulated : {false, true}) {
    SCOPED_TRACE(triangulated ? "triangulated grid" : "square grid");
    const Eigen::MatrixXd dense = grid_laplacian(12, triangulated);
    const SymmetricCsc m = lower_csc(dense);
    const Eigen::VectorXd b = dense * Eigen::VectorXd::Ones(dense.rows());
    const std::vector<double> rhs(b.data(), b.data() + b.size());
    auto iterations_at = [&](double relaxation, std::vector<double>& x) {
      IterativeOptions options{1e-10, 500, 0.5};
      options.ic_relaxation = relaxation;
      auto solver = make_sparse_spd_solver("pcg-ic", options);
      EXPECT_TRUE(solver->analyze(m).ok());
      EXPECT_TRUE(solver->factorize(m).ok());
      EXPECT_TRUE(solver->solve(rhs, x).ok());
      return solver->last_iterations();
    };
    std::vector<double> x;
    EXPECT_EQ(iterations_at(1.0, x), 1);
    for (double v : x) EXPECT_NEAR(v, 1.0, 1e-9);
    EXPECT_GT(iterations_at(0.0, x), 1);
  }
}

TEST(PcgIc, EisenstatSplittingSolvesTheSystem) {
  // CG on the split-preconditioned matrix never forms A x: the answer comes back through the triangular
  // solves. On the triangulated grid (fill onto held entries) with a non-trivial right-hand side it must
  // still reach the dense solution, with the true residual ||b - A x|| / ||b|| at the tolerance.
  const Eigen::MatrixXd dense = grid_laplacian(12, true);
  const SymmetricCsc m = lower_csc(dense);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(dense.rows(), -1.0, 3.0);
  const std::vector<double> rhs(b.data(), b.data() + b.size());
  IterativeOptions options{1e-12, 500, 0.5};
  auto solver = make_sparse_spd_solver("pcg-ic", options);
  ASSERT_TRUE(solver->analyze(m).ok());
  ASSERT_TRUE(solver->factorize(m).ok());
  std::vector<double> x;
  ASSERT_TRUE(solver->solve(rhs, x).ok());
  EXPECT_GT(solver->last_iterations(), 1);
  const Eigen::Map<const Eigen::VectorXd> xv(x.data(), static_cast<Eigen::Index>(x.size()));
  EXPECT_LE((b - dense * xv).norm() / b.norm(), 1e-12);
  const Eigen::VectorXd ref = dense.ldlt().solve(b);
  EXPECT_LE((xv - ref).norm() / ref.norm(), 1e-9);
}

TEST(PcgIc, BrokenRelaxedFactorFallsBackToPlainIc) {
  // A star whose hub is eliminated first: every fill-in among the three leaves is dropped. Its entries of
  // 0.6 make it indefinite (smallest eigenvalue -0.039); the relaxed factor's pivots fail there while
  // plain DIC completes, so factorize falls back and succeeds (CG then meets the indefiniteness).
  Eigen::MatrixXd dense = Eigen::MatrixXd::Identity(4, 4);
  for (int i = 1; i < 4; ++i) dense(0, i) = dense(i, 0) = 0.6;
  const SymmetricCsc m = lower_csc(dense);
  auto solver = make_sparse_spd_solver("pcg-ic");
  ASSERT_TRUE(solver->analyze(m).ok());
  EXPECT_TRUE(solver->factorize(m).ok());
  IterativeOptions options;
  options.ic_relaxation = 0.0;
  // Plain DIC alone completes too: the fallback's factor.
  auto plain = make_sparse_spd_solver("pcg-ic", options);
  ASSERT_TRUE(plain->analyze(m).ok());
  EXPECT_TRUE(plain->factorize(m).ok());
}

// The sweeps' starting guess against its definition: the residual of the guess is orthogonal to the
// earlier vectors (the Galerkin condition), an exact solution in their span is found, and repeated or
// missing vectors do no harm.
TEST(GalerkinGuess, ResidualIsOrthogonalToTheEarlierSolutions) {
  Eigen::MatrixXd dense;
  const SymmetricCsc m = random_grounded_laplacian(120, 13, dense);
  std::mt19937_64 rng(4);
  std::normal_distribution<double> normal;
  auto random_vector = [&] {
    std::vector<double> v(120);
    for (double& x : v) x = normal(rng);
    return v;
  };
  const std::vector<double> b = random_vector();
  const std::vector<std::vector<double>> earlier{random_vector(), random_vector(), random_vector()};
  const std::vector<double> x = galerkin_guess(m, b, earlier);
  const Eigen::VectorXd residual =
      Eigen::Map<const Eigen::VectorXd>(b.data(), 120) - dense * Eigen::Map<const Eigen::VectorXd>(x.data(), 120);
  for (const auto& e : earlier)
    EXPECT_NEAR(Eigen::Map<const Eigen::VectorXd>(e.data(), 120).dot(residual), 0.0, 1e-10 * residual.norm());
  // x lies in their span: the least-squares fit by the three leaves nothing.
  Eigen::MatrixXd basis(120, 3);
  for (int j = 0; j < 3; ++j) basis.col(j) = Eigen::Map<const Eigen::VectorXd>(earlier[j].data(), 120);
  const Eigen::VectorXd xv = Eigen::Map<const Eigen::VectorXd>(x.data(), 120);
  const Eigen::VectorXd fit = basis * basis.colPivHouseholderQr().solve(xv);
  EXPECT_LT((xv - fit).norm(), 1e-10 * xv.norm());

  // The same vectors with one repeated give the same guess.
  const std::vector<std::vector<double>> repeated{earlier[0], earlier[1], earlier[1], earlier[2]};
  const std::vector<double> again = galerkin_guess(m, b, repeated);
  for (int i = 0; i < 120; ++i) EXPECT_NEAR(again[i], x[i], 1e-9 * xv.norm());
  EXPECT_EQ(galerkin_guess(m, b, {}), std::vector<double>(120, 0.0));
}

TEST(GalerkinGuess, FindsASolutionInTheSpan) {
  Eigen::MatrixXd dense;
  const SymmetricCsc m = random_grounded_laplacian(80, 21, dense);
  const Eigen::VectorXd exact = Eigen::VectorXd::LinSpaced(80, 1.0, 2.0);
  const Eigen::VectorXd bv = dense * exact;
  const std::vector<double> b(bv.data(), bv.data() + 80);
  // The exact solution mixed into two vectors with an unrelated third.
  const Eigen::VectorXd other = Eigen::VectorXd::Ones(80);
  const Eigen::VectorXd bump = Eigen::VectorXd::LinSpaced(80, 0.0, 1.0).array().square();
  const Eigen::VectorXd v1 = exact + other, v2 = exact - 2.0 * other, v3 = bump;
  const std::vector<std::vector<double>> earlier{
      {v1.data(), v1.data() + 80}, {v2.data(), v2.data() + 80}, {v3.data(), v3.data() + 80}};
  const std::vector<double> x = galerkin_guess(m, b, earlier);
  for (int i = 0; i < 80; ++i) EXPECT_NEAR(x[i], exact[i], 1e-11);
}

TEST(SolverFactory, UnknownNameIsAnError) { EXPECT_THROW(make_sparse_spd_solver("mumps"), Error); }

}  // namespace
}  // namespace tpdnet
