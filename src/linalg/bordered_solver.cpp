#include "linalg/bordered_solver.hpp"

#include <chrono>
#include <cmath>

#include "common/error.hpp"

namespace vesicle {

BorderedSolver::BorderedSolver(std::shared_ptr<LinearSolver> direct, int border)
    : direct_(std::move(direct)), border_(border) {
  VESICLE_CHECK(direct_ != nullptr, "bordered solver needs a solver for the leading block");
  VESICLE_CHECK(border_ >= 1, "bordered solver: the border must have at least one row, got "
                                  << border_);
}

void BorderedSolver::analyze(const SparseMatrix& M) {
  VESICLE_CHECK(M.rows() == M.cols() && M.rows() > border_,
                name() << ": expected a square matrix of more than " << border_ << " rows, got "
                       << M.rows() << " x " << M.cols());
  const Index n = M.rows() - border_;
  direct_->analyze(M.topLeftCorner(n, n));
  factorized_ = false;
}

void BorderedSolver::factorize(const SparseMatrix& M) {
  VESICLE_CHECK(M.rows() == M.cols() && M.rows() > border_,
                name() << ": expected a square matrix of more than " << border_ << " rows, got "
                       << M.rows() << " x " << M.cols());
  const Index n = M.rows() - border_;
  A_ = M.topLeftCorner(n, n);
  C_ = Eigen::MatrixXd(M.topRightCorner(n, border_));
  direct_->factorize(A_);
  Z_.resize(n, border_);
  VecX z;
  for (int c = 0; c < border_; ++c) {
    direct_->apply_inverse(C_.col(c), z);
    Z_.col(c) = z;
  }
  const Eigen::MatrixXd S = C_.transpose() * Z_;
  S_.compute(S);
  // rcond: the reciprocal condition number estimate of the LU (1 for orthonormal columns)
  VESICLE_CHECK(S.allFinite() && S_.rcond() > 1e-13,
                name() << ": the Schur complement C^T A^{-1} C of the border is singular "
                          "(reciprocal condition number "
                       << S_.rcond() << "): dependent constraints");
  factorized_ = true;
}

void BorderedSolver::apply_inverse(const VecX& r, VecX& z) {
  VESICLE_CHECK(factorized_, name() << ": solve called before factorize");
  VESICLE_CHECK(r.size() == A_.rows() + border_, name() << ": right-hand side of size "
                                                        << r.size() << ", expected "
                                                        << A_.rows() + border_);
  const Index n = A_.rows();
  VecX y;
  direct_->apply_inverse(r.head(n), y);
  // A y + C lambda = r_1 with C^T (y - Z lambda) = r_2: S lambda = C^T y - r_2.
  const VecX lambda = S_.solve(C_.transpose() * y - r.tail(border_));
  z.resize(n + border_);
  z.head(n) = y - Z_ * lambda;
  z.tail(border_) = lambda;
}

SolveStats BorderedSolver::solve(const VecX& b, VecX& x) {
  const auto start = std::chrono::steady_clock::now();
  apply_inverse(b, x);
  const Index n = A_.rows();
  VecX residual(n + border_);
  residual.head(n) = b.head(n) - A_ * x.head(n) - C_ * x.tail(border_);
  residual.tail(border_) = b.tail(border_) - C_.transpose() * x.head(n);
  SolveStats stats;
  stats.iterations = 1;
  const double b_norm = b.norm();
  stats.relative_residual = b_norm > 0 ? residual.norm() / b_norm : 0.0;
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

std::string BorderedSolver::name() const { return "bordered[" + direct_->name() + "]"; }

}  // namespace vesicle
