#include "linalg/lagged_factorization_solver.hpp"

#include <chrono>

#include "common/error.hpp"

namespace vesicle {

LaggedFactorizationSolver::LaggedFactorizationSolver(std::shared_ptr<LinearSolver> direct,
                                                     LaggedFactorizationOptions options)
    : direct_(std::move(direct)),
      options_(options),
      gmres_(direct_, GmresOptions{options.tolerance, options.max_iterations, options.restart}) {
  VESICLE_CHECK(direct_ != nullptr, "lagged factorization solver needs a direct solver");
}

void LaggedFactorizationSolver::analyze(const SparseMatrix& A) {
  direct_->analyze(A);
  factorized_ = false;
}

void LaggedFactorizationSolver::factorize(const SparseMatrix& A) {
  gmres_.factorize(A);
  if (!factorized_) {
    direct_->factorize(A);
    factorized_ = true;
    ++factorizations_;
  }
}

SolveStats LaggedFactorizationSolver::solve(const VecX& b, VecX& x) {
  VESICLE_CHECK(factorized_, name() << ": solve called before factorize");
  const auto start = std::chrono::steady_clock::now();
  SolveStats stats;
  bool converged = false;
  try {
    stats = gmres_.solve(b, x);
    converged = true;
  } catch (const Error&) {
    // Too many iterations with the old factors (or a breakdown): refactorize below.
  }
  if (!converged) {
    direct_->factorize(gmres_.matrix());
    ++factorizations_;
    const int lagged_iterations = options_.max_iterations;
    stats = gmres_.solve(b, x);
    stats.iterations += lagged_iterations;
  }
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

std::string LaggedFactorizationSolver::name() const { return "lagged_" + direct_->name(); }

}  // namespace vesicle
