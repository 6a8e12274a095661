#pragma once
// Sparse Cholesky A = L L^T by CHOLMOD (SuiteSparse), supernodal (dense BLAS-3 blocks): for
// symmetric positive definite systems such as the Laplace-Beltrami verification, half the
// arithmetic and memory of an LU of the same matrix.
#include <memory>
#include <string>

#include "linalg/direct_solver.hpp"

namespace vesicle {

/// \note A must be symmetric positive definite. factorize() checks symmetry (A v = A^T v for a
/// fixed v, to 1e-12 relative) and throws on an asymmetric A; only the lower triangle reaches
/// CHOLMOD. A matrix that is not positive definite throws "not positive definite".
/// \note Ordering AMD (measured faster in total than METIS or CHOLMOD's automatic choice at
/// 163,842 unknowns); always supernodal.
class CholmodSolver final : public DirectSolver {
 public:
  CholmodSolver();
  ~CholmodSolver() override;
  std::string name() const override { return "cholmod"; }

 protected:
  void analyze_pattern() override;
  void factorize_values() override;
  void solve_factorized(const VecX& b, VecX& x, bool for_preconditioner) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vesicle
