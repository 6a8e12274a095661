#include "linalg/cholmod_solver.hpp"

#include <cholmod.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.hpp"

namespace vesicle {

struct CholmodSolver::Impl {
  cholmod_common common;
  cholmod_factor* factor = nullptr;
  cholmod_dense* solution = nullptr;  // cholmod_solve2 workspaces, reused between solves
  cholmod_dense* work_y = nullptr;
  cholmod_dense* work_e = nullptr;

  Impl() {
    cholmod_start(&common);
    common.supernodal = CHOLMOD_SUPERNODAL;
    // AMD only: CHOLMOD's default also tries METIS when AMD fills much, which on the level-6
    // Laplace-Beltrami matrix (163,842 unknowns) cuts the factorization from 6.0 to 3.1 GFlop
    // but costs 1.5 s of ordering against 0.25 s: AMD is faster in total (docs/benchmarks.md).
    common.nmethods = 1;
    common.method[0].ordering = CHOLMOD_AMD;
    common.postorder = 1;
  }
  ~Impl() {
    cholmod_free_dense(&solution, &common);
    cholmod_free_dense(&work_y, &common);
    cholmod_free_dense(&work_e, &common);
    cholmod_free_factor(&factor, &common);
    cholmod_finish(&common);
  }
};

namespace {

// The lower triangle of A (compressed, column-major) as a CHOLMOD matrix, without copying.
cholmod_sparse lower_view(const SparseMatrix& A) {
  cholmod_sparse view{};
  view.nrow = static_cast<std::size_t>(A.rows());
  view.ncol = static_cast<std::size_t>(A.cols());
  view.nzmax = static_cast<std::size_t>(A.nonZeros());
  view.p = const_cast<Index*>(A.outerIndexPtr());
  view.i = const_cast<Index*>(A.innerIndexPtr());
  view.x = const_cast<double*>(A.valuePtr());
  view.stype = -1;  // symmetric, lower triangle used, upper ignored
  view.itype = CHOLMOD_INT;
  view.xtype = CHOLMOD_REAL;
  view.dtype = CHOLMOD_DOUBLE;
  view.sorted = 1;
  view.packed = 1;
  return view;
}

// |A v - A^T v| <= 1e-12 |A|_max |v|_1-ish for a fixed v with distinct entries: an asymmetric A
// fails except for a measure-zero set of perturbations. Costs two products, no allocation of
// a transpose.
bool is_symmetric(const SparseMatrix& A) {
  const Index n = static_cast<Index>(A.cols());
  VecX v(n);
  for (Index i = 0; i < n; ++i) v[i] = std::sin(1.0 + i);
  Real scale = 0.0;
  Real difference = 0.0;
  const VecX Av = A * v;
  for (Index j = 0; j < n; ++j) {
    Real column_dot = 0.0;  // (A^T v)_j
    Real column_abs = 0.0;
    for (SparseMatrix::InnerIterator it(A, j); it; ++it) {
      column_dot += it.value() * v[it.row()];
      column_abs += std::abs(it.value());
    }
    difference = std::max(difference, std::abs(column_dot - Av[j]));
    scale = std::max(scale, column_abs);
  }
  return difference <= 1e-12 * scale;
}

}  // namespace

CholmodSolver::CholmodSolver() : impl_(std::make_unique<Impl>()) {}
CholmodSolver::~CholmodSolver() = default;

void CholmodSolver::analyze_pattern() {
  cholmod_free_factor(&impl_->factor, &impl_->common);
  cholmod_sparse A = lower_view(matrix());
  impl_->factor = cholmod_analyze(&A, &impl_->common);
  VESICLE_CHECK(impl_->factor != nullptr && impl_->common.status == CHOLMOD_OK,
                name() << ": symbolic analysis of the " << matrix().rows() << " x "
                       << matrix().cols() << " matrix failed: CHOLMOD status "
                       << impl_->common.status);
}

void CholmodSolver::factorize_values() {
  VESICLE_CHECK(is_symmetric(matrix()), name() << ": factorize: the " << matrix().rows() << " x "
                                               << matrix().cols()
                                               << " matrix is not symmetric (use an LU solver)");
  cholmod_sparse A = lower_view(matrix());
  const int ok = cholmod_factorize(&A, impl_->factor, &impl_->common);
  VESICLE_CHECK(ok && impl_->common.status != CHOLMOD_NOT_POSDEF,
                name() << ": numeric factorization of the " << matrix().rows() << " x "
                       << matrix().cols() << " matrix failed: "
                       << (impl_->common.status == CHOLMOD_NOT_POSDEF
                               ? "the matrix is not positive definite (pivot " +
                                     std::to_string(impl_->factor->minor) + ")"
                               : "CHOLMOD status " + std::to_string(impl_->common.status)));
}

void CholmodSolver::solve_factorized(const VecX& b, VecX& x, bool /*for_preconditioner*/) {
  cholmod_dense rhs{};
  rhs.nrow = static_cast<std::size_t>(b.size());
  rhs.ncol = 1;
  rhs.nzmax = rhs.nrow;
  rhs.d = rhs.nrow;
  rhs.x = const_cast<double*>(b.data());
  rhs.xtype = CHOLMOD_REAL;
  rhs.dtype = CHOLMOD_DOUBLE;
  const int ok = cholmod_solve2(CHOLMOD_A, impl_->factor, &rhs, nullptr, &impl_->solution, nullptr,
                                &impl_->work_y, &impl_->work_e, &impl_->common);
  VESICLE_CHECK(ok, name() << ": cholmod_solve2 failed: CHOLMOD status " << impl_->common.status);
  const double* values = static_cast<const double*>(impl_->solution->x);
  std::copy(values, values + b.size(), x.data());
}

}  // namespace vesicle
