#include "linalg/make_linear_solver.hpp"

#include <gtest/gtest.h>

#include "test_matrices.hpp"

namespace vesicle {
namespace {

TEST(MakeLinearSolver, BuildsEveryListedSolver) {
  const SparseMatrix A = test::poisson_2d(5);
  const VecX b = test::random_vector(25, 1);
  for (const auto& name : linear_solver_names()) {
    const auto solver = make_linear_solver(name);
    ASSERT_TRUE(solver);
    EXPECT_EQ(solver->name(), name);
    solver->factorize(A);
    VecX x;
    EXPECT_LT(solver->solve(b, x).relative_residual, 1e-12);
  }
}

TEST(MakeLinearSolver, UnknownNameListsValidNames) {
  test::expect_error_containing([] { make_linear_solver("pardiso"); },
                                {"'pardiso'", "umfpack", "sparselu"});
}

}  // namespace
}  // namespace vesicle
