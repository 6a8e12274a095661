#include "linalg/sparse_lu_solver.hpp"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseLU>
#include <string>

#include "common/error.hpp"

namespace vesicle {

struct SparseLuSolver::Impl {
  Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<Index>> lu;
};

SparseLuSolver::SparseLuSolver() : impl_(std::make_unique<Impl>()) {}
SparseLuSolver::~SparseLuSolver() = default;

void SparseLuSolver::analyze_pattern() {
  impl_->lu.analyzePattern(matrix());
  // SparseLU::analyzePattern has no failure path of its own (COLAMD failures are asserts).
}

void SparseLuSolver::factorize_values() {
  impl_->lu.factorize(matrix());
  if (impl_->lu.info() == Eigen::Success) return;
  std::string message = impl_->lu.lastErrorMessage();
  message.erase(message.find_last_not_of(" \n") + 1);
  // SparseLU says "STRUCTURALLY SINGULAR" for any exactly zero pivot, numerical ones included.
  const bool singular = message.find("SINGULAR") != std::string::npos;
  VESICLE_THROW(name() << ": numeric factorization of the " << matrix().rows() << " x "
                       << matrix().cols() << " matrix failed: " << message
                       << (singular ? " (zero pivot: the matrix is singular)" : ""));
}

void SparseLuSolver::solve_factorized(const VecX& b, VecX& x, bool /*for_preconditioner*/) {
  x = impl_->lu.solve(b);
  VESICLE_CHECK(impl_->lu.info() == Eigen::Success, name() << ": triangular solves failed");
}

}  // namespace vesicle
