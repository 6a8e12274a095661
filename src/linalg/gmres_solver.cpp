#include "linalg/gmres_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

#include "common/error.hpp"

namespace vesicle {

namespace {

void check_options(const GmresOptions& options) {
  VESICLE_CHECK(options.tolerance > 0.0,
                "gmres: tolerance must be positive, got " << options.tolerance);
  VESICLE_CHECK(options.max_iterations >= 1,
                "gmres: max_iterations must be at least 1, got " << options.max_iterations);
  VESICLE_CHECK(options.restart >= 1, "gmres: restart must be at least 1, got " << options.restart);
}

void check_square(const SparseMatrix& A, const std::string& who, const char* phase) {
  VESICLE_CHECK(A.rows() == A.cols() && A.rows() > 0,
                who << ": " << phase << ": matrix must be square and non-empty, got " << A.rows()
                    << " x " << A.cols());
}

}  // namespace

GmresSolver::GmresSolver(GmresOptions options) : GmresSolver(nullptr, options) {}

GmresSolver::GmresSolver(std::shared_ptr<LinearSolver> preconditioner, GmresOptions options)
    : preconditioner_(std::move(preconditioner)), options_(options) {
  check_options(options_);
}

std::string GmresSolver::name() const {
  return "gmres[" + (preconditioner_ ? preconditioner_->name() : std::string("identity")) + "]";
}

void GmresSolver::set_preconditioner(std::shared_ptr<LinearSolver> preconditioner) {
  preconditioner_ = std::move(preconditioner);
}

void GmresSolver::analyze(const SparseMatrix& A) { check_square(A, name(), "analyze"); }

void GmresSolver::factorize(const SparseMatrix& A) {
  check_square(A, name(), "factorize");
  for (Index j = 0; j < A.outerSize(); ++j) {
    for (SparseMatrix::InnerIterator it(A, j); it; ++it) {
      VESICLE_CHECK(std::isfinite(it.value()), name() << ": factorize: matrix entry (" << it.row()
                                                      << ", " << it.col() << ") is " << it.value());
    }
  }
  matrix_ = A;
  matrix_.makeCompressed();
  has_operator_ = true;
}

void GmresSolver::refactor_preconditioner() {
  VESICLE_CHECK(preconditioner_, name() << ": refactor_preconditioner: there is no preconditioner");
  VESICLE_CHECK(has_operator_, name() << ": refactor_preconditioner called before factorize");
  preconditioner_->factorize(matrix_);
}

void GmresSolver::apply_preconditioner(const VecX& r, VecX& z) {
  try {
    preconditioner_->apply_inverse(r, z);
  } catch (const Error& error) {
    VESICLE_THROW(name() << ": preconditioner failed: " << error.what());
  }
  VESICLE_CHECK(z.size() == r.size(), name() << ": preconditioner returned a vector of size "
                                             << z.size() << " for a residual of size "
                                             << r.size());
}

SolveStats GmresSolver::solve(const VecX& b, VecX& x) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&start] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  VESICLE_CHECK(has_operator_, name() << ": solve called before factorize");
  const Index n = static_cast<Index>(matrix_.rows());
  VESICLE_CHECK(b.size() == n, name() << ": solve: right-hand side has size " << b.size()
                                      << ", matrix is " << n << " x " << n);
  VESICLE_CHECK(x.size() == 0 || x.size() == n,
                name() << ": solve: initial guess has size " << x.size() << ", expected " << n
                       << " (or 0 for a zero guess)");
  VESICLE_CHECK(b.allFinite(), name() << ": solve: right-hand side has a non-finite entry");
  if (x.size() == 0) x = VecX::Zero(n);
  VESICLE_CHECK(x.allFinite(), name() << ": solve: initial guess has a non-finite entry");

  SolveStats stats;
  const double b_norm = b.norm();
  if (b_norm == 0.0) {
    x.setZero();
    stats.seconds = elapsed();
    return stats;
  }
  const double tolerance = options_.tolerance;
  VecX r = b - matrix_ * x;
  double beta = r.norm();
  stats.relative_residual = beta / b_norm;
  if (stats.relative_residual <= tolerance) {
    stats.seconds = elapsed();
    return stats;
  }

  const Index m = std::min<Index>(options_.restart, n);
  const bool preconditioned = static_cast<bool>(preconditioner_);
  Eigen::MatrixXd V(n, m + 1);                    // orthonormal Arnoldi basis v_0 .. v_m
  Eigen::MatrixXd Z(preconditioned ? n : 0, m);   // z_j = M^{-1} v_j (V itself without M)
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(m + 1, m);  // Hessenberg, rotated to upper triangular
  VecX cosines(m), sines(m), g(m + 1);            // rotations and rotated residual vector
  VecX v(n), z(n), w(n);
  int iterations = 0;

  while (true) {
    V.col(0) = r / beta;
    g.setZero();
    g(0) = beta;
    Index k = 0;  // Krylov dimension of this cycle
    while (k < m && iterations < options_.max_iterations) {
      if (preconditioned) {
        v = V.col(k);
        apply_preconditioner(v, z);
        Z.col(k) = z;
        w.noalias() = matrix_ * z;
      } else {
        w.noalias() = matrix_ * V.col(k);
      }
      const double w_norm = w.norm();
      for (Index i = 0; i <= k; ++i) {  // modified Gram-Schmidt
        H(i, k) = V.col(i).dot(w);
        w.noalias() -= H(i, k) * V.col(i);
      }
      const double h_next = w.norm();
      H(k + 1, k) = h_next;
      for (Index i = 0; i < k; ++i) {  // previous rotations on the new column
        const double upper = cosines(i) * H(i, k) + sines(i) * H(i + 1, k);
        H(i + 1, k) = -sines(i) * H(i, k) + cosines(i) * H(i + 1, k);
        H(i, k) = upper;
      }
      const double radius = std::hypot(H(k, k), H(k + 1, k));  // new rotation zeroes H(k+1, k)
      cosines(k) = radius > 0.0 ? H(k, k) / radius : 1.0;
      sines(k) = radius > 0.0 ? H(k + 1, k) / radius : 0.0;
      H(k, k) = radius;
      H(k + 1, k) = 0.0;
      g(k + 1) = -sines(k) * g(k);
      g(k) = cosines(k) * g(k);
      ++k;
      ++iterations;
      VESICLE_CHECK(std::isfinite(g(k)), name() << ": residual became non-finite at iteration "
                                                << iterations);
      // |g(k)| is the residual norm of the current least-squares iterate (exact arithmetic).
      if (std::abs(g(k)) <= tolerance * b_norm) break;
      // Happy breakdown: the Krylov space is invariant, its solution is exact.
      if (h_next <= 10.0 * std::numeric_limits<double>::epsilon() * w_norm) break;
      V.col(k) = w / h_next;
    }

    // x += Z_k y with H_k y = g_k (H_k upper triangular after the rotations).
    const VecX y = H.topLeftCorner(k, k).triangularView<Eigen::Upper>().solve(g.head(k));
    VESICLE_CHECK(y.allFinite(), name() << ": breakdown at iteration " << iterations
                                        << ": the preconditioned operator is singular on the "
                                           "Krylov space");
    if (preconditioned) {
      x.noalias() += Z.leftCols(k) * y;
    } else {
      x.noalias() += V.leftCols(k) * y;
    }
    r = b - matrix_ * x;  // true residual: the restart vector and the convergence test
    beta = r.norm();
    stats.relative_residual = beta / b_norm;
    VESICLE_CHECK(std::isfinite(beta), name() << ": residual became non-finite at iteration "
                                              << iterations);
    if (stats.relative_residual <= tolerance) break;
    VESICLE_CHECK(iterations < options_.max_iterations,
                  name() << ": no convergence after " << iterations << " iterations (restart "
                         << options_.restart << "): relative residual " << stats.relative_residual
                         << " > tolerance " << tolerance);
  }
  stats.iterations = iterations;
  stats.seconds = elapsed();
  return stats;
}

}  // namespace vesicle
