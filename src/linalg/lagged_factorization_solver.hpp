#pragma once
// GMRES preconditioned by the LU factorization of an earlier matrix with the same pattern: the
// time-step systems change slowly, so an old factorization is an excellent preconditioner and
// a fresh one is computed only when GMRES stops converging fast.
#include <memory>

#include "linalg/gmres_solver.hpp"

namespace vesicle {

struct LaggedFactorizationOptions {
  double tolerance = 1e-10;     ///< GMRES relative residual
  int max_iterations = 25;      ///< more GMRES iterations than this: refactorize
  int restart = 30;
};

/// factorize(A) stores A as the operator; the first call also factorizes it. solve() runs
/// GMRES preconditioned by the last factorization and refactorizes with the current A when GMRES
/// needs more than max_iterations iterations or fails; it then solves with the fresh factors.
class LaggedFactorizationSolver final : public LinearSolver {
 public:
  LaggedFactorizationSolver(std::shared_ptr<LinearSolver> direct,
                            LaggedFactorizationOptions options = {});

  void analyze(const SparseMatrix& A) override;
  void factorize(const SparseMatrix& A) override;
  SolveStats solve(const VecX& b, VecX& x) override;
  std::string name() const override;

  /// Number of numeric factorizations so far (the first one included).
  int factorizations() const { return factorizations_; }

 private:
  std::shared_ptr<LinearSolver> direct_;
  LaggedFactorizationOptions options_;
  GmresSolver gmres_;
  bool factorized_ = false;
  int factorizations_ = 0;
};

}  // namespace vesicle
