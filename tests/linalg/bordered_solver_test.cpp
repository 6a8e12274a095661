// BorderedSolver (bordered_solver.hpp): eliminating the border gives the solution of the whole
// bordered system, alone and as the lagged factorization under GMRES; a dependent border is
// refused.
#include <gtest/gtest.h>

#include "linalg/bordered_matrix.hpp"
#include "linalg/bordered_solver.hpp"
#include "linalg/make_linear_solver.hpp"
#include "linalg/umfpack_solver.hpp"
#include "test_matrices.hpp"

namespace vesicle {
namespace {

struct BorderedSystem {
  BorderedSystem(unsigned seed, Real shift) {
    A = test::random_nonsymmetric(n, 5, seed);
    C = Eigen::MatrixXd::Random(m, k) + shift * Eigen::MatrixXd::Ones(m, k);
    M = bordered_matrix(A, first, C);
    b = VecX::Random(n + k);
  }
  Index n = 300, first = 30, m = 120;
  int k = 6;
  SparseMatrix A, M;
  Eigen::MatrixXd C;
  VecX b;
};

TEST(BorderedSolver, EqualsTheDirectSolveOfTheBorderedMatrix) {
  const BorderedSystem s(11, 0.0);
  UmfpackSolver whole;
  whole.factorize(s.M);
  VecX expected;
  whole.solve(s.b, expected);
  BorderedSolver eliminated(std::make_shared<UmfpackSolver>(), s.k);
  eliminated.factorize(s.M);
  VecX x;
  const SolveStats stats = eliminated.solve(s.b, x);
  EXPECT_LT((x - expected).norm(), 1e-12 * expected.norm());
  EXPECT_LT(stats.relative_residual, 1e-13);
}

// The lagged solver with the border eliminated: the factorization of one matrix preconditions
// GMRES on a perturbed one, and converges to that one's solution.
TEST(BorderedSolver, PreconditionsTheLaggedSolverOfANearbySystem) {
  const BorderedSystem s(5, 0.0);
  auto lagged = make_linear_solver("lagged_umfpack", s.k);
  lagged->factorize(s.M);
  VecX x;
  lagged->solve(s.b, x);
  const SparseMatrix M2 = bordered_matrix(1.01 * s.A, s.first, 1.02 * s.C);
  lagged->factorize(M2);
  const SolveStats stats = lagged->solve(s.b, x);
  UmfpackSolver whole;
  whole.factorize(M2);
  VecX expected;
  whole.solve(s.b, expected);
  EXPECT_GT(stats.iterations, 1);  // the old factors are used
  EXPECT_LT((x - expected).norm(), 1e-9 * expected.norm());
}

TEST(BorderedSolver, RefusesADependentBorder) {
  BorderedSystem s(3, 0.0);
  s.C.col(1) = 2.0 * s.C.col(0);
  BorderedSolver eliminated(std::make_shared<UmfpackSolver>(), s.k);
  EXPECT_THROW(eliminated.factorize(bordered_matrix(s.A, s.first, s.C)), Error);
}

}  // namespace
}  // namespace vesicle
