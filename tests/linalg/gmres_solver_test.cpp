#include "linalg/gmres_solver.hpp"

#include <gtest/gtest.h>

#include <memory>

#include "linalg/sparse_lu_solver.hpp"
#include "linalg/umfpack_solver.hpp"
#include "test_matrices.hpp"

namespace vesicle {
namespace {

using test::expect_error_containing;
using test::relative_residual;

TEST(GmresSolver, ExactFactorizationConvergesInOneOrTwoIterations) {
  const SparseMatrix A = test::oseen_saddle_point(16, 2.0);
  const VecX b = test::random_vector(static_cast<Index>(A.rows()), 1);
  auto lu = std::make_shared<UmfpackSolver>();
  lu->factorize(A);
  GmresSolver gmres(lu, {.tolerance = 1e-10});
  gmres.factorize(A);
  VecX x;
  const SolveStats stats = gmres.solve(b, x);
  EXPECT_LE(stats.iterations, 2);
  EXPECT_LE(stats.relative_residual, 1e-10);
  EXPECT_NEAR(stats.relative_residual, relative_residual(A, x, b), 1e-15);
}

TEST(GmresSolver, FactorizationOfPerturbedMatrixConvergesInAHandfulOfIterations) {
  const SparseMatrix A = test::oseen_saddle_point(16, 2.0);
  const SparseMatrix A_earlier = test::perturbed(A, 0.01, 2);  // values changed by up to 1%
  const VecX b = test::random_vector(static_cast<Index>(A.rows()), 3);
  for (const auto& lu : {std::shared_ptr<LinearSolver>(std::make_shared<UmfpackSolver>()),
                         std::shared_ptr<LinearSolver>(std::make_shared<SparseLuSolver>())}) {
    lu->factorize(A_earlier);
    GmresSolver gmres(lu, {.tolerance = 1e-10});
    gmres.factorize(A);
    VecX x;
    const SolveStats stats = gmres.solve(b, x);
    EXPECT_LE(stats.iterations, 8) << gmres.name();
    EXPECT_LE(relative_residual(A, x, b), 1e-10) << gmres.name();
    RecordProperty(lu->name() + "_preconditioned_iterations", stats.iterations);
  }
}

TEST(GmresSolver, FactorizeDoesNotRefactorThePreconditionerButRefactorDoes) {
  const SparseMatrix A = test::oseen_saddle_point(10, 1.0);
  const SparseMatrix A_earlier = test::perturbed(A, 0.05, 4);
  const VecX b = test::random_vector(static_cast<Index>(A.rows()), 5);
  auto lu = std::make_shared<UmfpackSolver>();
  lu->factorize(A_earlier);
  GmresSolver gmres(lu);
  gmres.factorize(A);
  EXPECT_EQ(lu->factorize_count(), 1);
  VecX x;
  const int stale_iterations = gmres.solve(b, x).iterations;

  gmres.refactor_preconditioner();
  EXPECT_EQ(lu->factorize_count(), 2);
  EXPECT_EQ(lu->analyze_count(), 1);  // same pattern: symbolic analysis reused
  x.resize(0);
  const SolveStats fresh = gmres.solve(b, x);
  EXPECT_LE(fresh.iterations, 2);
  EXPECT_LT(fresh.iterations, stale_iterations);
  EXPECT_LE(relative_residual(A, x, b), 1e-10);
}

TEST(GmresSolver, UnpreconditionedConvergesOnSmallSpdMatrix) {
  const SparseMatrix A = test::poisson_2d(10);
  const VecX x_exact = test::random_vector(100, 6);
  const VecX b = A * x_exact;
  GmresSolver gmres({.tolerance = 1e-10, .max_iterations = 1000, .restart = 30});
  EXPECT_EQ(gmres.name(), "gmres[identity]");
  gmres.factorize(A);
  VecX x;
  const SolveStats stats = gmres.solve(b, x);
  EXPECT_LE(stats.relative_residual, 1e-10);
  EXPECT_LE(relative_residual(A, x, b), 1e-10);
  EXPECT_LT((x - x_exact).norm() / x_exact.norm(), 1e-8);
  EXPECT_GT(stats.iterations, 1);
}

TEST(GmresSolver, RestartsWithSmallKrylovDimension) {
  const SparseMatrix A = test::random_nonsymmetric(400, 5, 7);
  const VecX b = test::random_vector(400, 8);
  GmresSolver gmres({.tolerance = 1e-11, .max_iterations = 500, .restart = 3});
  gmres.factorize(A);
  VecX x;
  const SolveStats stats = gmres.solve(b, x);
  EXPECT_GT(stats.iterations, 3);  // needed more than one cycle
  EXPECT_LE(relative_residual(A, x, b), 1e-11);
}

TEST(GmresSolver, HittingMaxIterationsThrowsWithIterationsAndResidual) {
  const SparseMatrix A = test::poisson_2d(40);
  const VecX b = test::random_vector(1600, 9);
  GmresSolver gmres({.tolerance = 1e-10, .max_iterations = 5, .restart = 30});
  gmres.factorize(A);
  VecX x;
  expect_error_containing([&] { gmres.solve(b, x); },
                          {"gmres[identity]", "no convergence after 5 iterations",
                           "relative residual", "tolerance 1e-10"});
  EXPECT_LT(relative_residual(A, x, b), 1.0);  // x holds the last iterate
}

TEST(GmresSolver, HittingMaxIterationsAcrossRestartsThrows) {
  const SparseMatrix A = test::poisson_2d(40);
  const VecX b = test::random_vector(1600, 10);
  GmresSolver gmres({.tolerance = 1e-10, .max_iterations = 7, .restart = 2});
  gmres.factorize(A);
  VecX x;
  expect_error_containing([&] { gmres.solve(b, x); }, {"no convergence after 7 iterations"});
}

TEST(GmresSolver, ExactInitialGuessAndZeroRightHandSideNeedNoIteration) {
  const SparseMatrix A = test::poisson_2d(6);
  const VecX x_exact = test::random_vector(36, 11);
  const VecX b = A * x_exact;
  GmresSolver gmres;
  gmres.factorize(A);
  VecX x = x_exact;
  SolveStats stats = gmres.solve(b, x);
  EXPECT_EQ(stats.iterations, 0);
  EXPECT_EQ(x, x_exact);

  x = VecX::Ones(36);
  stats = gmres.solve(VecX::Zero(36), x);
  EXPECT_EQ(stats.iterations, 0);
  EXPECT_EQ(x.norm(), 0.0);
}

TEST(GmresSolver, ReportsMisuse) {
  VecX x;
  GmresSolver gmres;
  expect_error_containing([&] { gmres.solve(VecX::Ones(4), x); }, {"gmres", "before factorize"});
  expect_error_containing([&] { gmres.refactor_preconditioner(); }, {"no preconditioner"});
  gmres.factorize(test::poisson_2d(3));
  expect_error_containing([&] { gmres.solve(VecX::Ones(4), x); }, {"size 4", "9 x 9"});
  x = VecX::Ones(5);
  expect_error_containing([&] { gmres.solve(VecX::Ones(9), x); }, {"initial guess has size 5"});

  auto lu = std::make_shared<UmfpackSolver>();  // never factorized
  GmresSolver preconditioned(lu);
  preconditioned.factorize(test::poisson_2d(3));
  x.resize(0);
  expect_error_containing([&] { preconditioned.solve(VecX::Ones(9), x); },
                          {"gmres[umfpack]", "preconditioner failed", "umfpack"});

  expect_error_containing([] { GmresSolver bad({.tolerance = 0.0}); }, {"tolerance"});
  expect_error_containing([] { GmresSolver bad({.restart = 0}); }, {"restart"});
  expect_error_containing([] { GmresSolver bad({.max_iterations = 0}); }, {"max_iterations"});
}

}  // namespace
}  // namespace vesicle
