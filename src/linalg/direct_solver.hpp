#pragma once
// Common part of the sparse LU solvers: input checks, reuse of the symbolic analysis while the
// sparsity pattern is unchanged, timing and residual reporting. Subclasses (UmfpackSolver,
// SparseLuSolver) implement the three phases on a matrix this class owns.
#include "linalg/linear_solver.hpp"

namespace vesicle {

class DirectSolver : public LinearSolver {
 public:
  /// Symbolic analysis of the pattern of A (n x n, n > 0). Always re-analyzes.
  void analyze(const SparseMatrix& A) final;
  /// Numeric LU of A. Re-analyzes only if never analyzed or if the pattern (dimensions, outer and
  /// inner index arrays of the compressed matrix, explicit zeros included) differs from the last
  /// analyzed one; checking costs one O(nnz) comparison. Throws on non-finite values and on a
  /// (numerically or structurally) singular A.
  void factorize(const SparseMatrix& A) final;
  /// x = A^{-1} b; x on input is ignored. Stats: iterations = 1, the residual costs one
  /// product with A.
  SolveStats solve(const VecX& b, VecX& x) final;
  /// z = A^{-1} r with no residual computation (what GmresSolver calls).
  void apply_inverse(const VecX& r, VecX& z) final;

  /// Number of symbolic analyses so far (explicit analyze() calls and those factorize() made).
  int analyze_count() const { return analyze_count_; }
  /// Number of numeric factorizations so far.
  int factorize_count() const { return factorize_count_; }
  bool is_factorized() const { return factorized_; }
  /// Number of rows of the analyzed matrix (0 before analyze).
  Index rows() const { return static_cast<Index>(matrix_.rows()); }

 protected:
  DirectSolver() = default;

  /// Symbolic phase on matrix() (compressed, square, non-empty). Throws on failure.
  virtual void analyze_pattern() = 0;
  /// Numeric phase on matrix(), which has the pattern last given to analyze_pattern().
  /// Throws on failure (singular matrix ...).
  virtual void factorize_values() = 0;
  /// x = A^{-1} b (b and x distinct, x already of size n). `for_preconditioner` lets the solver
  /// skip accuracy extras (iterative refinement) that a preconditioner does not need.
  virtual void solve_factorized(const VecX& b, VecX& x, bool for_preconditioner) = 0;

  /// The matrix being analyzed/factorized: a compressed copy owned by this object, so subclasses
  /// may keep pointers into it between factorize() and solve().
  const SparseMatrix& matrix() const { return matrix_; }

 private:
  void check_matrix(const SparseMatrix& A, const char* phase) const;
  void check_ready(const VecX& b, const char* phase) const;
  /// Copies A into matrix_ (compressed); returns whether the pattern was the analyzed one.
  bool adopt(const SparseMatrix& A);

  SparseMatrix matrix_;
  bool analyzed_ = false;
  bool factorized_ = false;
  int analyze_count_ = 0;
  int factorize_count_ = 0;
};

}  // namespace vesicle
