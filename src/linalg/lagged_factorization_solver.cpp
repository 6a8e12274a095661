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
  VESICLE_CHECK(options_.refactor_iterations >= 1 &&
                    options_.refactor_iterations <= options_.max_iterations,
                "lagged factorization solver: refactor_iterations must be in [1, max_iterations = "
                    << options_.max_iterations << "], got " << options_.refactor_iterations);
}

void LaggedFactorizationSolver::analyze(const SparseMatrix& A) {
  direct_->analyze(A);
  factors_current_ = false;
}

void LaggedFactorizationSolver::refactorize() {
  gmres_.refactor_preconditioner();
  factors_current_ = true;
  ++factorizations_;
}

void LaggedFactorizationSolver::factorize(const SparseMatrix& A) {
  gmres_.factorize(A);
  if (!factors_current_) refactorize();
}

SolveStats LaggedFactorizationSolver::solve(const VecX& b, VecX& x) {
  VESICLE_CHECK(factorizations_ > 0, name() << ": solve called before factorize");
  const auto start = std::chrono::steady_clock::now();
  SolveStats stats;
  int failed_iterations = 0;
  try {
    stats = gmres_.solve(b, x);
  } catch (const Error&) {
    // Too many iterations with the old factors (or a breakdown): refactorize with the current
    // matrix and continue from the last iterate (restart from zero if it is not finite).
    failed_iterations = options_.max_iterations;
    if (!x.allFinite()) x.resize(0);
    refactorize();
    stats = gmres_.solve(b, x);
  }
  if (stats.iterations > options_.refactor_iterations) factors_current_ = false;
  stats.iterations += failed_iterations;
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

std::string LaggedFactorizationSolver::name() const { return "lagged_" + direct_->name(); }

}  // namespace vesicle
