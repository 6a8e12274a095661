#pragma once
// The one interface every linear solver implements: direct (UmfpackSolver, SparseLuSolver) and
// iterative (GmresSolver, which takes any factorized LinearSolver as its preconditioner).
//
// Life cycle, matching our time stepping (the sparsity pattern is fixed, the values change):
//   analyze(A)    symbolic phase: uses the pattern of A only (ordering, elimination tree).
//   factorize(A)  numeric phase for the values of A; runs analyze(A) first when the solver was
//                 never analyzed or the pattern of A differs from the analyzed one.
//   solve(b, x)   solves A x = b for the last factorized A.
// Every failure (wrong sizes, singular matrix, non-convergence, calling solve before factorize)
// throws vesicle::Error with a message that starts with name().
#include <string>

#include "common/types.hpp"

namespace vesicle {

/// What one solve did.
struct SolveStats {
  /// Krylov iterations (preconditioner applications); 1 for a direct solve, 0 when the initial
  /// guess already met the tolerance.
  int iterations = 0;
  /// ||b - A x||_2 / ||b||_2 of the returned x, computed explicitly (0 when b = 0).
  double relative_residual = 0.0;
  /// Wall-clock time of the solve call, in seconds.
  double seconds = 0.0;
};

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  LinearSolver() = default;
  LinearSolver(const LinearSolver&) = delete;
  LinearSolver& operator=(const LinearSolver&) = delete;

  /// Symbolic phase. A: n x n, its values are ignored. Invalidates a previous factorization.
  virtual void analyze(const SparseMatrix& A) = 0;
  /// Numeric phase (see the file comment). A: n x n with finite values. The solver keeps what it
  /// needs: A may be changed or destroyed afterwards.
  virtual void factorize(const SparseMatrix& A) = 0;
  /// Solves A x = b for the last factorized A. b: n. x: on input the initial guess of iterative
  /// solvers (size n, or size 0 for a zero guess; direct solvers ignore it); on output the solution.
  virtual SolveStats solve(const VecX& b, VecX& x) = 0;
  /// Applies the solver as a preconditioner: z ~ A^{-1} r for the last factorized A, without
  /// statistics or residual check (direct solvers skip all work that solve() adds for reporting).
  /// z is overwritten. The default calls solve() with a zero initial guess.
  virtual void apply_inverse(const VecX& r, VecX& z);
  /// Short name used in messages and logs ("umfpack", "sparselu", "gmres[umfpack]").
  virtual std::string name() const = 0;
};

/// Numeric factorizations of one matrix size, counted over the whole process.
struct FactorizationCount {
  long count = 0;
  double seconds = 0;  ///< wall time of the numeric phases (symbolic analyses excluded)
};

/// Every DirectSolver::factorize reports here, by the number of rows of its matrix: lets a
/// benchmark count the (re)factorizations of systems whose solvers it cannot reach (those
/// owned by a Simulation); each system of a step has its own size. Thread-safe.
void count_factorization(Index rows, double seconds);
/// The count so far for matrices of `rows` rows (zero if there was none).
FactorizationCount factorization_count(Index rows);

}  // namespace vesicle
