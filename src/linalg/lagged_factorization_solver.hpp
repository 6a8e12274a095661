#pragma once
// GMRES preconditioned by the LU factorization of an earlier matrix with the same pattern: the
// time-step systems change slowly, so an old factorization is an excellent preconditioner and
// a fresh one is computed only when GMRES stops converging fast.
#include <memory>

#include "linalg/gmres_solver.hpp"

namespace vesicle {

struct LaggedFactorizationOptions {
  /// GMRES stops at ||b - A x|| / ||b|| <= tolerance.
  double tolerance = 1e-10;
  /// A solve that needs more GMRES iterations than this marks the factors as stale: the next
  /// factorize(A) refactorizes with that A (the solve itself keeps its converged result).
  int refactor_iterations = 10;
  /// GMRES gives up after this many iterations; the solve then refactorizes with the current
  /// matrix and solves again from the last iterate.
  int max_iterations = 40;
  int restart = 40;
};

/// factorize(A) stores A as the operator; the first call, and the first call after a solve that
/// took more than refactor_iterations iterations, also factorize it. solve() runs GMRES from
/// the given initial guess (x on input, size 0 for zero), preconditioned by the last
/// factorization; when GMRES fails (max_iterations, breakdown) it refactorizes with the current
/// A and solves again. Every decision depends on iteration counts only, never on timings: two
/// runs of the same inputs factorize at the same steps and give the same results.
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
  const LaggedFactorizationOptions& options() const { return options_; }

 private:
  void refactorize();

  std::shared_ptr<LinearSolver> direct_;
  LaggedFactorizationOptions options_;
  GmresSolver gmres_;
  bool factors_current_ = false;  ///< false: the next factorize() refactorizes
  int factorizations_ = 0;
};

}  // namespace vesicle
