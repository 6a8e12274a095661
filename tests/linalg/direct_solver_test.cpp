// UmfpackSolver, SparseLuSolver and MumpsSolver against the same checks (parameterized by solver
// name).
#include "linalg/direct_solver.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <string>

#include "linalg/mumps_solver.hpp"
#include "linalg/sparse_lu_solver.hpp"
#include "linalg/umfpack_solver.hpp"
#include "test_matrices.hpp"

namespace vesicle {
namespace {

using test::expect_error_containing;
using test::relative_residual;

std::unique_ptr<DirectSolver> make_direct_solver(const std::string& name) {
  if (name == "umfpack") return std::make_unique<UmfpackSolver>();
  if (name == "mumps") return std::make_unique<MumpsSolver>();
  return std::make_unique<SparseLuSolver>();
}

class DirectSolverTest : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<DirectSolver> solver = make_direct_solver(GetParam());

  /// Factorizes A, solves for b = A x_exact, checks residual, error and stats.
  void expect_solves(const SparseMatrix& A, unsigned seed) {
    const VecX x_exact = test::random_vector(static_cast<Index>(A.rows()), seed);
    const VecX b = A * x_exact;
    solver->factorize(A);
    VecX x;
    const SolveStats stats = solver->solve(b, x);
    EXPECT_LT(relative_residual(A, x, b), 1e-12);
    EXPECT_NEAR(stats.relative_residual, relative_residual(A, x, b), 1e-14);
    EXPECT_LT((x - x_exact).norm() / x_exact.norm(), 1e-9);
    EXPECT_EQ(stats.iterations, 1);
    EXPECT_GE(stats.seconds, 0.0);
  }
};

TEST_P(DirectSolverTest, NameMatchesFactoryName) { EXPECT_EQ(solver->name(), GetParam()); }

TEST_P(DirectSolverTest, SolvesRandomNonsymmetricSystem) {
  expect_solves(test::random_nonsymmetric(1000, 5, 1), 2);
}

TEST_P(DirectSolverTest, SolvesPoisson2d) { expect_solves(test::poisson_2d(40), 3); }

TEST_P(DirectSolverTest, SolvesOseenSaddlePoint) {
  expect_solves(test::oseen_saddle_point(20, 2.0), 4);  // 1200 unknowns, indefinite
}

TEST_P(DirectSolverTest, RefactorizationWithSamePatternDoesNotReanalyze) {
  const SparseMatrix A1 = test::oseen_saddle_point(12, 1.0);
  const SparseMatrix A2 = test::oseen_saddle_point(12, 5.0);
  ASSERT_EQ(A1.nonZeros(), A2.nonZeros());
  const VecX b = test::random_vector(static_cast<Index>(A1.rows()), 5);

  solver->factorize(A1);
  VecX x1;
  solver->solve(b, x1);
  solver->factorize(A2);
  VecX x2;
  solver->solve(b, x2);

  EXPECT_EQ(solver->analyze_count(), 1);
  EXPECT_EQ(solver->factorize_count(), 2);
  EXPECT_LT(relative_residual(A2, x2, b), 1e-12);
  EXPECT_GT((x2 - x1).norm(), 1e-3 * x1.norm());  // really the new matrix's solution
}

TEST_P(DirectSolverTest, ExplicitAnalyzeIsReusedByFactorize) {
  const SparseMatrix A = test::poisson_2d(10);
  solver->analyze(A);
  EXPECT_FALSE(solver->is_factorized());
  solver->factorize(A);
  EXPECT_EQ(solver->analyze_count(), 1);
  EXPECT_TRUE(solver->is_factorized());
}

TEST_P(DirectSolverTest, ChangedPatternTriggersReanalysis) {
  SparseMatrix A = test::poisson_2d(10);
  solver->factorize(A);
  EXPECT_EQ(solver->analyze_count(), 1);

  // Same size, one more stored entry.
  SparseMatrix B = A;
  B.coeffRef(0, 99) = 0.5;
  B.makeCompressed();
  const VecX b = test::random_vector(100, 6);
  solver->factorize(B);
  EXPECT_EQ(solver->analyze_count(), 2);
  VecX x;
  solver->solve(b, x);
  EXPECT_LT(relative_residual(B, x, b), 1e-12);

  // Different size.
  const SparseMatrix C = test::random_nonsymmetric(150, 4, 7);
  expect_solves(C, 8);
  EXPECT_EQ(solver->analyze_count(), 3);
}

TEST_P(DirectSolverTest, AcceptsUncompressedMatrix) {
  SparseMatrix A = test::poisson_2d(8);
  solver->factorize(A);
  A.uncompress();  // same pattern, not compressed: no re-analysis
  A.coeffRef(3, 3) = 5.0;
  const VecX b = test::random_vector(64, 9);
  solver->factorize(A);
  EXPECT_EQ(solver->analyze_count(), 1);
  VecX x;
  solver->solve(b, x);
  EXPECT_LT(relative_residual(A, x, b), 1e-12);
}

TEST_P(DirectSolverTest, SolutionDoesNotDependOnCallerKeepingTheMatrix) {
  const VecX b = test::random_vector(100, 10);
  VecX x;
  SparseMatrix copy;
  {
    SparseMatrix A = test::poisson_2d(10);
    copy = A;
    solver->factorize(A);
    A.coeffs() *= 3.0;  // the caller reassembles in place
  }
  solver->solve(b, x);
  EXPECT_LT(relative_residual(copy, x, b), 1e-12);
}

TEST_P(DirectSolverTest, ApplyInverseMatchesSolveAndAllowsAliasing) {
  const SparseMatrix A = test::oseen_saddle_point(8, 1.0);
  VecX b = test::random_vector(static_cast<Index>(A.rows()), 11);
  solver->factorize(A);
  VecX x;
  solver->solve(b, x);
  VecX z;
  solver->apply_inverse(b, z);
  EXPECT_LT((z - x).norm(), 1e-10 * x.norm());
  VecX bb = b;
  solver->solve(bb, bb);
  EXPECT_LT((bb - x).norm(), 1e-12 * x.norm());
  solver->apply_inverse(b, b);
  EXPECT_LT((b - x).norm(), 1e-10 * x.norm());
}

TEST_P(DirectSolverTest, NumericallySingularMatrixThrowsNamingTheSolver) {
  // Row 1 = 2 * row 0: elimination gives an exactly zero pivot.
  const SparseMatrix A =
      test::from_triplets(3, 3, {{0, 0, 1.0}, {0, 1, 2.0}, {1, 0, 2.0}, {1, 1, 4.0}, {2, 2, 1.0}});
  expect_error_containing([&] { solver->factorize(A); }, {GetParam(), "singular"});
  EXPECT_FALSE(solver->is_factorized());
  VecX x;
  expect_error_containing([&] { solver->solve(VecX::Ones(3), x); },
                          {GetParam(), "before a successful factorize"});
}

TEST_P(DirectSolverTest, StructurallySingularMatrixThrows) {
  // Column 1 is empty.
  const SparseMatrix A = test::from_triplets(3, 3, {{0, 0, 1.0}, {1, 2, 1.0}, {2, 2, 1.0}});
  expect_error_containing([&] { solver->factorize(A); }, {GetParam(), "singular"});
}

TEST_P(DirectSolverTest, BadInputThrows) {
  VecX x;
  expect_error_containing([&] { solver->solve(VecX::Ones(4), x); },
                          {GetParam(), "solve called before"});
  const SparseMatrix rectangular = test::from_triplets(2, 3, {{0, 0, 1.0}, {1, 1, 1.0}});
  expect_error_containing([&] { solver->factorize(rectangular); }, {GetParam(), "2 x 3"});
  expect_error_containing([&] { solver->analyze(rectangular); }, {GetParam(), "2 x 3"});

  SparseMatrix with_nan = test::poisson_2d(3);
  with_nan.coeffRef(4, 5) = std::numeric_limits<double>::quiet_NaN();
  expect_error_containing([&] { solver->factorize(with_nan); }, {GetParam(), "(4, 5)"});

  solver->factorize(test::poisson_2d(3));
  expect_error_containing([&] { solver->solve(VecX::Ones(8), x); },
                          {GetParam(), "size 8", "9 x 9"});
  VecX b = VecX::Ones(9);
  b(2) = std::numeric_limits<double>::infinity();
  expect_error_containing([&] { solver->solve(b, x); }, {GetParam(), "non-finite"});
}

TEST_P(DirectSolverTest, ZeroRightHandSideGivesZero) {
  solver->factorize(test::poisson_2d(5));
  VecX x = VecX::Ones(25);
  const SolveStats stats = solver->solve(VecX::Zero(25), x);
  EXPECT_EQ(x.norm(), 0.0);
  EXPECT_EQ(stats.relative_residual, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Linalg, DirectSolverTest,
                         ::testing::Values("umfpack", "sparselu", "mumps"),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace vesicle
