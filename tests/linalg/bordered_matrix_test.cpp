// The bordered system of linear constraints with Lagrange multipliers (bordered_matrix.hpp):
// a solve recovers a known (x, lambda), the pattern does not depend on the values, and bad
// sizes are refused.
#include <gtest/gtest.h>

#include "linalg/bordered_matrix.hpp"
#include "linalg/make_linear_solver.hpp"
#include "test_matrices.hpp"

namespace vesicle {
namespace {

TEST(BorderedMatrix, SolveRecoversSolutionAndMultipliers) {
  const Index n = 200, first = 40, m = 90;
  const SparseMatrix A = test::random_nonsymmetric(n, 5, 7);
  const Eigen::MatrixXd C = Eigen::MatrixXd::Random(m, 3);
  const VecX x = VecX::Random(n), lambda = VecX::Random(3);
  Eigen::MatrixXd C_full = Eigen::MatrixXd::Zero(n, 3);
  C_full.middleRows(first, m) = C;
  VecX b(n + 3);
  b << A * x + C_full * lambda, C_full.transpose() * x;
  auto solver = make_linear_solver("umfpack");
  solver->factorize(bordered_matrix(A, first, C));
  VecX solution;
  solver->solve(b, solution);
  EXPECT_LT((solution.head(n) - x).norm(), 1e-12 * x.norm());
  EXPECT_LT((solution.tail(3) - lambda).norm(), 1e-12 * lambda.norm());
}

TEST(BorderedMatrix, PatternDependsOnlyOnThePatternOfA) {
  const SparseMatrix A = test::random_nonsymmetric(50, 4, 3);
  const Eigen::MatrixXd C = Eigen::MatrixXd::Random(10, 2);
  Eigen::MatrixXd C_zero = C;
  C_zero.col(1).setZero();  // zero values stay in the pattern
  const SparseMatrix M1 = bordered_matrix(A, 5, C);
  const SparseMatrix M2 = bordered_matrix(2.0 * A, 5, C_zero);
  ASSERT_EQ(M1.nonZeros(), A.nonZeros() + 2 * 10 * 2);
  ASSERT_EQ(M1.nonZeros(), M2.nonZeros());
  for (Index j = 0; j <= M1.cols(); ++j) EXPECT_EQ(M1.outerIndexPtr()[j], M2.outerIndexPtr()[j]);
  for (Index k = 0; k < M1.nonZeros(); ++k) EXPECT_EQ(M1.innerIndexPtr()[k], M2.innerIndexPtr()[k]);
  // The blocks are where they belong: A, C on rows 5..14, C^T below, zero corner.
  const Eigen::MatrixXd D = Eigen::MatrixXd(M1);
  EXPECT_EQ((D.topLeftCorner(50, 50) - Eigen::MatrixXd(A)).norm(), 0.0);
  EXPECT_EQ((D.block(5, 50, 10, 2) - C).norm(), 0.0);
  EXPECT_EQ(D.block(0, 50, 5, 2).norm() + D.block(15, 50, 35, 2).norm(), 0.0);
  EXPECT_EQ(D.block(50, 5, 2, 10), D.block(5, 50, 10, 2).transpose());
  EXPECT_EQ(D.bottomRightCorner(2, 2).norm(), 0.0);
}

TEST(BorderedMatrix, RefusesConstraintRowsOutsideTheMatrix) {
  const SparseMatrix A = test::random_nonsymmetric(20, 3, 1);
  EXPECT_THROW(bordered_matrix(A, 15, Eigen::MatrixXd::Ones(10, 1)), Error);
  EXPECT_THROW(bordered_matrix(A, 0, Eigen::MatrixXd::Ones(5, 0)), Error);
}

}  // namespace
}  // namespace vesicle
