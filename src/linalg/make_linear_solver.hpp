#pragma once
// Linear solvers by configuration name.
#include <memory>
#include <string>
#include <vector>

#include "linalg/linear_solver.hpp"

namespace vesicle {

/// The names make_linear_solver accepts: "umfpack" (UmfpackSolver), "sparselu" (SparseLuSolver),
/// "mumps" (MumpsSolver), "lagged_umfpack", "lagged_sparselu", "lagged_mumps"
/// (LaggedFactorizationSolver: GMRES preconditioned by an earlier factorization of that direct
/// solver), "lagged_mumps_single" (the same with single-precision MUMPS factors), "cholmod".
std::vector<std::string> linear_solver_names();

/// A new, unanalyzed solver. With border = k > 0 it is meant for bordered matrices with k
/// trailing constraint rows and a nonsingular leading block (bordered_matrix.hpp): its direct
/// factorizations are BorderedSolver's, which eliminate the border instead of factorizing its
/// dense rows. Throws vesicle::Error for an unknown name, listing the valid ones.
std::unique_ptr<LinearSolver> make_linear_solver(const std::string& name, int border = 0);

}  // namespace vesicle
