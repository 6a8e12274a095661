#pragma once
// Sparse LU by Eigen::SparseLU (supernodal, partial pivoting) with COLAMD column ordering; the
// ordering and elimination tree are computed once and reused while the pattern is unchanged.
// No external dependency: the reference against which UmfpackSolver is checked.
#include <memory>
#include <string>

#include "linalg/direct_solver.hpp"

namespace vesicle {

/// Failure messages quote Eigen::SparseLU's lastErrorMessage() (e.g. the zero pivot column).
class SparseLuSolver final : public DirectSolver {
 public:
  SparseLuSolver();
  ~SparseLuSolver() override;
  std::string name() const override { return "sparselu"; }

 protected:
  void analyze_pattern() override;
  void factorize_values() override;
  void solve_factorized(const VecX& b, VecX& x, bool for_preconditioner) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vesicle
