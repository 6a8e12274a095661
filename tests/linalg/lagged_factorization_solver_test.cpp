// LaggedFactorizationSolver: factorizes only when GMRES with the old factors gets slow, decides
// on iteration counts only, and honours the initial guess.
#include "linalg/lagged_factorization_solver.hpp"

#include <gtest/gtest.h>

#include "linalg/umfpack_solver.hpp"
#include "test_matrices.hpp"

namespace vesicle {
namespace {

using test::relative_residual;

TEST(LaggedFactorizationSolver, KeepsTheFactorsWhileGmresConvergesFast) {
  const SparseMatrix A1 = test::oseen_saddle_point(12, 1.0);
  const SparseMatrix A2 = test::perturbed(A1, 1e-4, 3);
  const VecX b = test::random_vector(static_cast<Index>(A1.rows()), 4);
  LaggedFactorizationSolver solver(std::make_shared<UmfpackSolver>());
  solver.factorize(A1);
  VecX x;
  EXPECT_LE(solver.solve(b, x).iterations, 2);
  solver.factorize(A2);
  VecX y;
  const SolveStats stats = solver.solve(b, y);
  EXPECT_EQ(solver.factorizations(), 1);
  EXPECT_GT(stats.iterations, 1);
  EXPECT_LE(stats.iterations, solver.options().refactor_iterations);
  EXPECT_LE(relative_residual(A2, y, b), solver.options().tolerance);
}

TEST(LaggedFactorizationSolver, ASlowSolveRefactorizesAtTheNextFactorize) {
  const SparseMatrix A1 = test::oseen_saddle_point(12, 1.0);
  const SparseMatrix A2 = test::perturbed(A1, 0.05, 5);  // far enough to need many iterations
  const VecX b = test::random_vector(static_cast<Index>(A1.rows()), 6);
  LaggedFactorizationSolver solver(std::make_shared<UmfpackSolver>(),
                                   {.refactor_iterations = 3, .max_iterations = 200});
  solver.factorize(A1);
  solver.factorize(A2);
  VecX x;
  const SolveStats slow = solver.solve(b, x);
  ASSERT_GT(slow.iterations, 3);
  EXPECT_EQ(solver.factorizations(), 1);  // the slow solve kept its result and the old factors
  EXPECT_LE(relative_residual(A2, x, b), 1e-10);
  solver.factorize(A2);  // now refactorized with A2
  EXPECT_EQ(solver.factorizations(), 2);
  VecX y;
  EXPECT_LE(solver.solve(b, y).iterations, 2);
}

TEST(LaggedFactorizationSolver, FailingGmresRefactorizesAndSolves) {
  const SparseMatrix A1 = test::oseen_saddle_point(12, 1.0);
  const SparseMatrix A2 = test::perturbed(A1, 0.3, 7);
  const VecX b = test::random_vector(static_cast<Index>(A1.rows()), 8);
  LaggedFactorizationSolver solver(std::make_shared<UmfpackSolver>(),
                                   {.refactor_iterations = 2, .max_iterations = 2});
  solver.factorize(A1);
  solver.factorize(A2);
  VecX x;
  const SolveStats stats = solver.solve(b, x);
  EXPECT_EQ(solver.factorizations(), 2);
  EXPECT_GT(stats.iterations, 2);  // the failed lagged iterations are counted
  EXPECT_LE(relative_residual(A2, x, b), 1e-10);
}

TEST(LaggedFactorizationSolver, StartsFromTheInitialGuess) {
  const SparseMatrix A1 = test::oseen_saddle_point(12, 1.0);
  const SparseMatrix A2 = test::perturbed(A1, 1e-3, 9);
  const VecX b = test::random_vector(static_cast<Index>(A1.rows()), 10);
  UmfpackSolver exact;
  exact.factorize(A2);
  VecX solution;
  exact.solve(b, solution);
  LaggedFactorizationSolver solver(std::make_shared<UmfpackSolver>());
  solver.factorize(A1);
  solver.factorize(A2);
  VecX x = solution;
  EXPECT_EQ(solver.solve(b, x).iterations, 0);
  VecX zero;
  EXPECT_GT(solver.solve(b, zero).iterations, 0);
}

TEST(LaggedFactorizationSolver, RejectsARefactorThresholdAboveTheIterationLimit) {
  test::expect_error_containing(
      [] {
        LaggedFactorizationSolver solver(std::make_shared<UmfpackSolver>(),
                                         {.refactor_iterations = 30, .max_iterations = 20});
      },
      {"refactor_iterations"});
}

}  // namespace
}  // namespace vesicle
