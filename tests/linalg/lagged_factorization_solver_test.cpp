// LaggedFactorizationSolver: factorizes only when GMRES with the old factors gets slow, decides
// on iteration counts only, and honours the initial guess.
#include "linalg/lagged_factorization_solver.hpp"

#include <gtest/gtest.h>

#include "linalg/mumps_solver.hpp"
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

// A time-step system M/tau + K (K the Oseen saddle point, M the identity on the velocity) along
// a scripted tau sequence as the adaptive step makes it: growth by 10 % a step, then a rejection
// that halves tau. A change of tau is no reason to refactorize: the factors are kept while GMRES
// converges within refactor_iterations, the step after a slower solve refactorizes, and each
// solution is that of the current matrix to the tolerance. Single-precision MUMPS factors, as in
// the default linear_solver.
TEST(LaggedFactorizationSolver, RefactorizesOnIterationCountsNotOnTauChanges) {
  const Index N = 12, n_velocity = 2 * N * N;
  const SparseMatrix K = test::oseen_saddle_point(N, 1.0);
  SparseMatrix M(K.rows(), K.cols());
  for (Index i = 0; i < n_velocity; ++i) M.insert(i, i) = 1.0;
  const auto system = [&](double tau) {
    SparseMatrix A = K + M / tau;
    A.makeCompressed();
    return A;
  };
  const VecX b = test::random_vector(static_cast<Index>(K.rows()), 11);
  std::vector<double> taus;
  for (double tau = 0.02; taus.size() < 16; tau *= 1.1) taus.push_back(tau);
  taus.push_back(taus.back() / 2);  // a rejection
  taus.push_back(taus.back());
  LaggedFactorizationSolver solver(std::make_shared<MumpsSolver>(
      MumpsSolver::Ordering::pord, MumpsSolver::Precision::single));
  int slow_solves = 0;
  std::vector<int> iterations;
  VecX x;
  for (const double tau : taus) {
    const SparseMatrix A = system(tau);
    const int before = solver.factorizations();
    solver.factorize(A);
    // Only the first call and the call after a slow solve factorize.
    EXPECT_EQ(solver.factorizations() - before,
              before == 0 || iterations.back() > solver.options().refactor_iterations ? 1 : 0)
        << "tau = " << tau;
    const SolveStats stats = solver.solve(b, x);
    iterations.push_back(stats.iterations);
    if (stats.iterations > solver.options().refactor_iterations) ++slow_solves;
    EXPECT_LE(relative_residual(A, x, b), solver.options().tolerance) << "tau = " << tau;
  }
  EXPECT_LE(solver.factorizations(), 1 + slow_solves);
  // The factors outlived several tau changes, and the drift did make them stale.
  EXPECT_GE(slow_solves, 1);
  EXPECT_LE(solver.factorizations(), static_cast<int>(taus.size()) / 3);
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
