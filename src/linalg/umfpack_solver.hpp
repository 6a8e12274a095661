#pragma once
// Sparse LU by UMFPACK (SuiteSparse), through Eigen::UmfPackLU: one symbolic analysis (column
// ordering) reused for every numeric factorization while the sparsity pattern is unchanged.
#include <memory>
#include <string>

#include "linalg/direct_solver.hpp"

namespace vesicle {

/// \note Owns a compressed copy of the last factorized matrix (12 bytes per nonzero), because
/// UMFPACK's iterative refinement in solve() reads A; so the caller may reassemble or free its
/// matrix after factorize(). apply_inverse() skips the refinement (plain LU solve).
/// \note Control parameters are UMFPACK's defaults except the ordering, METIS (Control
/// [UMFPACK_ORDERING] = UMFPACK_ORDERING_METIS), measured faster on the step systems.
/// Failure messages quote the UMFPACK status (e.g. UMFPACK_WARNING_singular_matrix).
class UmfpackSolver final : public DirectSolver {
 public:
  UmfpackSolver();
  ~UmfpackSolver() override;
  std::string name() const override { return "umfpack"; }

 protected:
  void analyze_pattern() override;
  void factorize_values() override;
  void solve_factorized(const VecX& b, VecX& x, bool for_preconditioner) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vesicle
