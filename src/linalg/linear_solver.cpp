#include "linalg/linear_solver.hpp"

#include <utility>

namespace vesicle {

void LinearSolver::apply_inverse(const VecX& r, VecX& z) {
  VecX x;  // size 0: zero initial guess; a separate vector so that r and z may alias
  solve(r, x);
  z = std::move(x);
}

}  // namespace vesicle
