// MumpsSolver beyond the checks every direct solver passes (direct_solver_test.cpp): each
// ordering of this MUMPS build, the factorization statistics, several live instances, the
// solver as the preconditioner of the lagged-factorization GMRES ("lagged_mumps"), and the
// single-precision factors ("lagged_mumps_single").
#include "linalg/mumps_solver.hpp"

#include <gtest/gtest.h>

#include <string>

#include "linalg/bordered_matrix.hpp"
#include "linalg/make_linear_solver.hpp"
#include "test_matrices.hpp"

namespace vesicle {
namespace {

using test::relative_residual;

class MumpsOrderingTest : public ::testing::TestWithParam<MumpsSolver::Ordering> {};

TEST_P(MumpsOrderingTest, SolvesOseenSaddlePoint) {
  MumpsSolver solver(GetParam());
  const SparseMatrix A = test::oseen_saddle_point(20, 2.0);  // 1200 unknowns, indefinite
  const VecX x_exact = test::random_vector(static_cast<Index>(A.rows()), 1);
  const VecX b = A * x_exact;
  solver.factorize(A);
  VecX x;
  solver.solve(b, x);
  EXPECT_LT(relative_residual(A, x, b), 1e-12);
  EXPECT_LT((x - x_exact).norm() / x_exact.norm(), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(
    Linalg, MumpsOrderingTest,
    ::testing::Values(MumpsSolver::Ordering::amd, MumpsSolver::Ordering::amf,
                      MumpsSolver::Ordering::scotch, MumpsSolver::Ordering::pord,
                      MumpsSolver::Ordering::qamd, MumpsSolver::Ordering::automatic),
    [](const auto& info) {
      switch (info.param) {
        case MumpsSolver::Ordering::amd: return std::string("amd");
        case MumpsSolver::Ordering::amf: return std::string("amf");
        case MumpsSolver::Ordering::scotch: return std::string("scotch");
        case MumpsSolver::Ordering::pord: return std::string("pord");
        case MumpsSolver::Ordering::qamd: return std::string("qamd");
        case MumpsSolver::Ordering::automatic: return std::string("automatic");
      }
      return std::string("unknown");
    });

TEST(MumpsSolver, DefaultOrderingHandlesTinyMatrices) {
  // PORD alone would abort the process on these (see MumpsSolver::Ordering::pord).
  for (const SparseMatrix& A :
       {test::from_triplets(1, 1, {{0, 0, 2.0}}),
        test::from_triplets(2, 2, {{0, 0, 1.0}, {1, 0, 2.0}, {0, 1, 3.0}, {1, 1, 4.0}})}) {
    MumpsSolver solver;
    const VecX b = VecX::Ones(A.rows());
    solver.factorize(A);
    VecX x;
    EXPECT_LT(solver.solve(b, x).relative_residual, 1e-14);
  }
}

TEST(MumpsSolver, ReportsFactorizationStatistics) {
  MumpsSolver solver;
  EXPECT_EQ(solver.factorization_megabytes(), 0.0);
  EXPECT_EQ(solver.factor_entries(), 0.0);
  const SparseMatrix A = test::poisson_2d(30);
  solver.factorize(A);
  EXPECT_GT(solver.factorization_megabytes(), 0.0);
  // At least the stored entries of A (the factors of a 2D Laplacian fill in), at most dense.
  EXPECT_GE(solver.factor_entries(), static_cast<double>(A.nonZeros()));
  EXPECT_LE(solver.factor_entries(), static_cast<double>(A.rows()) * A.rows());
}

// The Oseen saddle point of N = 20 delays about 500 of its 1200 pivots, which overflows MUMPS's
// default workspace (ICNTL(14) = 20 %: one retry, a second full factorization); the 60 % this
// solver reserves holds them, and the factors solve to double accuracy.
TEST(MumpsSolver, DelayedPivotsFitTheWorkspaceWithoutARetry) {
  const SparseMatrix A = test::oseen_saddle_point(20, 1.0);
  const VecX b = test::random_vector(static_cast<Index>(A.rows()), 5);
  MumpsSolver solver;
  solver.factorize(A);
  EXPECT_GT(solver.delayed_pivots(), A.rows() / 4);
  EXPECT_EQ(solver.workspace_retries(), 0);
  VecX x;
  EXPECT_LT(solver.solve(b, x).relative_residual, 1e-13);
}

TEST(MumpsSolver, InstancesAreIndependent) {
  MumpsSolver first, second;
  const SparseMatrix A = test::oseen_saddle_point(10, 1.0);
  const SparseMatrix B = test::random_nonsymmetric(500, 6, 2);
  const VecX a = test::random_vector(static_cast<Index>(A.rows()), 3);
  const VecX b = test::random_vector(500, 4);
  first.factorize(A);
  second.factorize(B);
  VecX x, y;
  first.solve(a, x);
  second.solve(b, y);
  EXPECT_LT(relative_residual(A, x, a), 1e-12);
  EXPECT_LT(relative_residual(B, y, b), 1e-12);
  {
    MumpsSolver third;  // created and destroyed while the others live
    third.factorize(A);
  }
  first.solve(a, x);
  EXPECT_LT(relative_residual(A, x, a), 1e-12);
}

TEST(MumpsSolver, ReanalysisAfterFailureRecovers) {
  MumpsSolver solver;
  const SparseMatrix singular = test::from_triplets(2, 2, {{0, 0, 1.0}, {1, 0, 1.0}});
  test::expect_error_containing([&] { solver.factorize(singular); }, {"mumps", "singular"});
  const SparseMatrix A = test::poisson_2d(6);
  const VecX b = test::random_vector(36, 5);
  solver.factorize(A);
  VecX x;
  EXPECT_LT(solver.solve(b, x).relative_residual, 1e-12);
}

TEST(MumpsSolver, PreconditionsLaggedGmres) {
  const auto solver = make_linear_solver("lagged_mumps");
  const SparseMatrix A1 = test::oseen_saddle_point(12, 1.0);
  const SparseMatrix A2 = test::perturbed(A1, 1e-3, 6);  // the next "time step"
  const VecX b = test::random_vector(static_cast<Index>(A1.rows()), 7);
  solver->factorize(A1);
  VecX x;
  EXPECT_LT(solver->solve(b, x).relative_residual, 1e-8);
  solver->factorize(A2);
  const SolveStats stats = solver->solve(b, x);
  EXPECT_LT(relative_residual(A2, x, b), 1e-8);
  EXPECT_GT(stats.iterations, 1);  // GMRES with the lagged factorization, not a fresh LU
}

// Rounded to float, the factors solve to about float precision times the condition number:
// enough for a preconditioner, visibly not a double-precision solve.
TEST(MumpsSolver, SinglePrecisionFactorsSolveToFloatAccuracy) {
  MumpsSolver single(MumpsSolver::Ordering::pord, MumpsSolver::Precision::single);
  EXPECT_EQ(single.name(), "mumps_single");
  const SparseMatrix A = test::oseen_saddle_point(20, 2.0);
  const VecX b = test::random_vector(static_cast<Index>(A.rows()), 8);
  single.factorize(A);
  VecX x;
  const double residual = single.solve(b, x).relative_residual;
  EXPECT_LT(residual, 1e-4);
  EXPECT_GT(residual, 1e-12);
  // The same factors in less memory: the reals take half, the integer arrays as much
  // (INFOG(18) counts whole megabytes, hence a larger A; 7 against 9 MB here).
  const SparseMatrix P = test::poisson_2d(120);
  MumpsSolver full, rounded(MumpsSolver::Ordering::pord, MumpsSolver::Precision::single);
  full.factorize(P);
  rounded.factorize(P);
  EXPECT_EQ(rounded.factor_entries(), full.factor_entries());
  EXPECT_LT(rounded.factorization_megabytes(), 0.85 * full.factorization_megabytes());
}

// Under GMRES (double-precision residual) the single-precision factors of an earlier matrix
// reach the double-precision tolerance, with and without an eliminated border.
TEST(MumpsSolver, SinglePrecisionFactorsPreconditionLaggedGmresToDoubleAccuracy) {
  const SparseMatrix A1 = test::oseen_saddle_point(12, 1.0);
  const SparseMatrix A2 = test::perturbed(A1, 1e-3, 6);
  const VecX b = test::random_vector(static_cast<Index>(A1.rows()), 7);
  const Eigen::MatrixXd C = Eigen::MatrixXd::Random(A1.rows(), 3);
  for (const int border : {0, 3}) {
    const auto solver = make_linear_solver("lagged_mumps_single", border);
    EXPECT_EQ(solver->name(), border == 0 ? "lagged_mumps_single"
                                          : "lagged_bordered[mumps_single]");
    const SparseMatrix M1 = border == 0 ? A1 : bordered_matrix(A1, 0, C);
    const SparseMatrix M2 = border == 0 ? A2 : bordered_matrix(A2, 0, C);
    const VecX c = test::random_vector(static_cast<Index>(M1.rows()), 7);
    solver->factorize(M1);
    VecX x;
    EXPECT_LT(solver->solve(c, x).relative_residual, 1e-10);
    solver->factorize(M2);
    const SolveStats stats = solver->solve(c, x);
    EXPECT_LT(relative_residual(M2, x, c), 1e-10);
    EXPECT_LE(stats.iterations, 10);  // the same factors, no refactorization
  }
}

TEST(MumpsSolver, SinglePrecisionIsNotOfferedAsADirectSolver) {
  test::expect_error_containing([] { make_linear_solver("mumps_single"); },
                                {"'mumps_single'", "lagged_mumps_single"});
}

}  // namespace
}  // namespace vesicle
