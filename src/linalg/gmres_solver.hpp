#pragma once
// Restarted, right-preconditioned GMRES(m) (flexible variant, Saad's FGMRES): modified
// Gram-Schmidt Arnoldi, Givens rotations on the Hessenberg matrix.
//
// Intended use: the preconditioner is a DirectSolver factorized on an earlier time step's matrix;
// each step calls factorize(A_new) (stores the operator only, cheap) and solve(); when the
// iteration count grows, refactor_preconditioner() refactors the preconditioner on the current A.
//
// Right preconditioning means the residual GMRES minimizes is the true residual b - A x, so the
// tolerance is on ||b - A x|| / ||b|| (re-checked explicitly at every restart and at the end),
// independent of the preconditioner. The flexible variant keeps the m preconditioned vectors
// M^{-1} v_j, so the preconditioner may change between iterations (an inexact or iterative
// preconditioner is fine), at the cost of m extra vectors of size n.
#include <memory>
#include <string>

#include "linalg/linear_solver.hpp"

namespace vesicle {

struct GmresOptions {
  /// Stop when ||b - A x||_2 / ||b||_2 <= tolerance.
  double tolerance = 1e-10;
  /// Total iterations (preconditioner applications), over all restart cycles.
  int max_iterations = 500;
  /// Krylov dimension m before a restart. Memory: about 2 m + 3 vectors of size n.
  int restart = 30;
};

class GmresSolver final : public LinearSolver {
 public:
  /// No preconditioner (identity).
  explicit GmresSolver(GmresOptions options = {});
  /// preconditioner: shared, may be null (identity). It is used as it is: it must have been
  /// factorized (on any matrix of the same size) before solve(); this class factorizes it only in
  /// refactor_preconditioner().
  GmresSolver(std::shared_ptr<LinearSolver> preconditioner, GmresOptions options = {});

  /// Checks that A is square; GMRES has no symbolic phase, and the preconditioner is untouched.
  void analyze(const SparseMatrix& A) override;
  /// Stores a copy of A as the operator (the caller may then change or free A). Does NOT
  /// refactor the preconditioner.
  void factorize(const SparseMatrix& A) override;
  /// Solves A x = b from the initial guess x (size n, or size 0 for zero). Throws vesicle::Error
  /// when max_iterations is reached (message: iterations, residual reached, tolerance) or the
  /// residual becomes non-finite; x then holds the last iterate.
  SolveStats solve(const VecX& b, VecX& x) override;
  /// "gmres[identity]", "gmres[umfpack]" ...
  std::string name() const override;

  /// preconditioner->factorize(operator): refactors the preconditioner on the current operator
  /// (pattern reuse is the preconditioner's business). Throws if there is no preconditioner or
  /// no operator yet.
  void refactor_preconditioner();
  /// Replaces the preconditioner (null: identity).
  void set_preconditioner(std::shared_ptr<LinearSolver> preconditioner);
  const std::shared_ptr<LinearSolver>& preconditioner() const { return preconditioner_; }
  const GmresOptions& options() const { return options_; }
  /// The operator stored by the last factorize() (0 x 0 before).
  const SparseMatrix& matrix() const { return matrix_; }

 private:
  void apply_preconditioner(const VecX& r, VecX& z);

  std::shared_ptr<LinearSolver> preconditioner_;
  GmresOptions options_;
  SparseMatrix matrix_;
  bool has_operator_ = false;
};

}  // namespace vesicle
