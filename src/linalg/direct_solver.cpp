#include "linalg/direct_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "common/error.hpp"

namespace vesicle {

namespace {

bool same_pattern(const SparseMatrix& a, const SparseMatrix& b) {
  // Both compressed.
  if (a.rows() != b.rows() || a.cols() != b.cols() || a.nonZeros() != b.nonZeros()) return false;
  return std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1, b.outerIndexPtr()) &&
         std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr());
}

}  // namespace

void DirectSolver::check_matrix(const SparseMatrix& A, const char* phase) const {
  VESICLE_CHECK(A.rows() == A.cols() && A.rows() > 0,
                name() << ": " << phase << ": matrix must be square and non-empty, got " << A.rows()
                       << " x " << A.cols());
}

void DirectSolver::check_ready(const VecX& b, const char* phase) const {
  VESICLE_CHECK(factorized_, name() << ": " << phase << " called before a successful factorize");
  VESICLE_CHECK(b.size() == matrix_.rows(), name() << ": " << phase << ": right-hand side has size "
                                                   << b.size() << ", matrix is " << matrix_.rows()
                                                   << " x " << matrix_.cols());
}

bool DirectSolver::adopt(const SparseMatrix& A) {
  if (A.isCompressed()) {
    if (analyzed_ && same_pattern(A, matrix_)) {
      std::copy(A.valuePtr(), A.valuePtr() + A.nonZeros(), matrix_.valuePtr());
      return true;
    }
    matrix_ = A;
    return false;
  }
  SparseMatrix compressed = A;
  compressed.makeCompressed();
  if (analyzed_ && same_pattern(compressed, matrix_)) {
    std::copy(compressed.valuePtr(), compressed.valuePtr() + compressed.nonZeros(),
              matrix_.valuePtr());
    return true;
  }
  matrix_ = std::move(compressed);
  return false;
}

void DirectSolver::analyze(const SparseMatrix& A) {
  check_matrix(A, "analyze");
  analyzed_ = false;
  factorized_ = false;
  matrix_ = A;
  matrix_.makeCompressed();
  analyze_pattern();
  analyzed_ = true;
  ++analyze_count_;
}

void DirectSolver::factorize(const SparseMatrix& A) {
  check_matrix(A, "factorize");
  for (Index j = 0; j < A.outerSize(); ++j) {
    for (SparseMatrix::InnerIterator it(A, j); it; ++it) {
      VESICLE_CHECK(std::isfinite(it.value()), name() << ": factorize: matrix entry (" << it.row()
                                                      << ", " << it.col() << ") is " << it.value());
    }
  }
  factorized_ = false;
  if (!adopt(A)) {
    analyzed_ = false;
    analyze_pattern();
    analyzed_ = true;
    ++analyze_count_;
  }
  const auto start = std::chrono::steady_clock::now();
  factorize_values();
  factorized_ = true;
  ++factorize_count_;
  count_factorization(rows(), std::chrono::duration<double>(std::chrono::steady_clock::now() -
                                                            start).count());
}

SolveStats DirectSolver::solve(const VecX& b, VecX& x) {
  const auto start = std::chrono::steady_clock::now();
  check_ready(b, "solve");
  VESICLE_CHECK(b.allFinite(), name() << ": solve: right-hand side has a non-finite entry");
  VecX solution(b.size());
  solve_factorized(b, solution, /*for_preconditioner=*/false);
  VESICLE_CHECK(solution.allFinite(),
                name() << ": solve: solution has a non-finite entry (matrix numerically singular?)");
  const double b_norm = b.norm();
  const double r_norm = (b - matrix_ * solution).norm();
  x = std::move(solution);  // only now: b and x may be the same vector
  SolveStats stats;
  stats.iterations = 1;
  stats.relative_residual = b_norm > 0.0 ? r_norm / b_norm : r_norm;
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

void DirectSolver::apply_inverse(const VecX& r, VecX& z) {
  check_ready(r, "apply_inverse");
  if (&r == &z) {
    VecX result(r.size());
    solve_factorized(r, result, /*for_preconditioner=*/true);
    z = std::move(result);
    return;
  }
  z.resize(r.size());
  solve_factorized(r, z, /*for_preconditioner=*/true);
}

}  // namespace vesicle
