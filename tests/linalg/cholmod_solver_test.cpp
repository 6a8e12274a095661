// CholmodSolver: solves SPD systems, reuses the analysis, and refuses what a Cholesky cannot do.
#include "linalg/cholmod_solver.hpp"

#include <gtest/gtest.h>

#include "test_matrices.hpp"

namespace vesicle {
namespace {

using test::expect_error_containing;

TEST(CholmodSolver, SolvesPoissonAndReusesTheAnalysis) {
  CholmodSolver solver;
  const SparseMatrix A = test::poisson_2d(30);
  for (unsigned seed : {1u, 2u}) {
    const VecX x_exact = test::random_vector(static_cast<Index>(A.rows()), seed);
    const SparseMatrix scaled = (1.0 + seed) * A;  // same pattern, new values
    solver.factorize(scaled);
    VecX x;
    const SolveStats stats = solver.solve(scaled * x_exact, x);
    EXPECT_LT(stats.relative_residual, 1e-13);
    EXPECT_LT((x - x_exact).norm() / x_exact.norm(), 1e-10);
  }
  EXPECT_EQ(solver.analyze_count(), 1);
  EXPECT_EQ(solver.factorize_count(), 2);
}

TEST(CholmodSolver, RejectsANonsymmetricMatrix) {
  CholmodSolver solver;
  expect_error_containing([&] { solver.factorize(test::random_nonsymmetric(50, 4, 7)); },
                          {"cholmod", "not symmetric"});
}

TEST(CholmodSolver, RejectsAnIndefiniteMatrix) {
  CholmodSolver solver;
  SparseMatrix A = test::poisson_2d(10);
  for (Index i = 0; i < A.rows(); ++i) A.coeffRef(i, i) -= 4.0;  // eigenvalues down to -3.9
  expect_error_containing([&] { solver.factorize(A); }, {"cholmod", "not positive definite"});
}

}  // namespace
}  // namespace vesicle
