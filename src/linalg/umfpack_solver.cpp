#include "linalg/umfpack_solver.hpp"

#include <Eigen/UmfPackSupport>

#include "common/error.hpp"

namespace vesicle {

namespace {

std::string umfpack_status_name(int status) {
  switch (status) {
    case UMFPACK_OK: return "UMFPACK_OK";
    case UMFPACK_WARNING_singular_matrix: return "UMFPACK_WARNING_singular_matrix";
    case UMFPACK_WARNING_determinant_underflow: return "UMFPACK_WARNING_determinant_underflow";
    case UMFPACK_WARNING_determinant_overflow: return "UMFPACK_WARNING_determinant_overflow";
    case UMFPACK_ERROR_out_of_memory: return "UMFPACK_ERROR_out_of_memory";
    case UMFPACK_ERROR_invalid_Numeric_object: return "UMFPACK_ERROR_invalid_Numeric_object";
    case UMFPACK_ERROR_invalid_Symbolic_object: return "UMFPACK_ERROR_invalid_Symbolic_object";
    case UMFPACK_ERROR_argument_missing: return "UMFPACK_ERROR_argument_missing";
    case UMFPACK_ERROR_n_nonpositive: return "UMFPACK_ERROR_n_nonpositive";
    case UMFPACK_ERROR_invalid_matrix: return "UMFPACK_ERROR_invalid_matrix";
    case UMFPACK_ERROR_different_pattern: return "UMFPACK_ERROR_different_pattern";
    case UMFPACK_ERROR_invalid_system: return "UMFPACK_ERROR_invalid_system";
    case UMFPACK_ERROR_invalid_permutation: return "UMFPACK_ERROR_invalid_permutation";
    case UMFPACK_ERROR_internal_error: return "UMFPACK_ERROR_internal_error";
    case UMFPACK_ERROR_file_IO: return "UMFPACK_ERROR_file_IO";
    case UMFPACK_ERROR_ordering_failed: return "UMFPACK_ERROR_ordering_failed";
    default: return "unknown UMFPACK status";
  }
}

/// Eigen::UmfPackLU with read access to the status code of the last UMFPACK call, which Eigen
/// keeps in a protected member (its own accessor asserts that a numeric object exists).
class UmfPackLu : public Eigen::UmfPackLU<SparseMatrix> {
 public:
  int last_status() const { return static_cast<int>(m_fact_errorCode); }
  /// Eigen's solve() ignores UMFPACK's return code; this returns it (true on success).
  bool solve_into(const VecX& b, VecX& x) const { return _solve_impl(b, x); }
};

}  // namespace

struct UmfpackSolver::Impl {
  UmfPackLu lu;
};

UmfpackSolver::UmfpackSolver() : impl_(std::make_unique<Impl>()) {
  // METIS nested dissection (through CHOLMOD) instead of the default AMD/COLAMD: on the flow
  // system it factorizes 1.1x (level 2) to 1.5x (level 4) faster with 20 % fewer entries in the
  // factors (docs/benchmarks.md, "Direct factorization of the step systems"). The strategy stays
  // automatic (unsymmetric for the flow system, symmetric for Cahn-Hilliard).
  impl_->lu.umfpackControl()(UMFPACK_ORDERING) = UMFPACK_ORDERING_METIS;
}
UmfpackSolver::~UmfpackSolver() = default;

void UmfpackSolver::analyze_pattern() {
  impl_->lu.analyzePattern(matrix());
  const int status = impl_->lu.last_status();
  VESICLE_CHECK(impl_->lu.info() == Eigen::Success,
                name() << ": symbolic analysis of the " << matrix().rows() << " x "
                       << matrix().cols() << " matrix (" << matrix().nonZeros()
                       << " nonzeros) failed: " << umfpack_status_name(status) << " (" << status
                       << ")");
}

void UmfpackSolver::factorize_values() {
  impl_->lu.factorize(matrix());
  const int status = impl_->lu.last_status();
  VESICLE_CHECK(impl_->lu.info() == Eigen::Success,
                name() << ": numeric factorization of the " << matrix().rows() << " x "
                       << matrix().cols() << " matrix failed: " << umfpack_status_name(status)
                       << " (" << status << ")"
                       << (status == UMFPACK_WARNING_singular_matrix ? ": the matrix is singular"
                                                                     : ""));
}

void UmfpackSolver::solve_factorized(const VecX& b, VecX& x, bool for_preconditioner) {
  auto& control = impl_->lu.umfpackControl();
  const double refinement_steps = control(UMFPACK_IRSTEP);
  if (for_preconditioner) control(UMFPACK_IRSTEP) = 0.0;
  const bool ok = impl_->lu.solve_into(b, x);
  control(UMFPACK_IRSTEP) = refinement_steps;
  VESICLE_CHECK(ok, name() << ": umfpack_solve failed");
}

}  // namespace vesicle
