#include "linalg/mumps_solver.hpp"

#include <dmumps_c.h>

#include <vector>

#include "common/error.hpp"

namespace vesicle {

namespace {

constexpr MUMPS_INT kJobInit = -1, kJobEnd = -2, kJobAnalyze = 1, kJobFactorize = 2, kJobSolve = 3;
constexpr MUMPS_INT kUseCommWorld = -987654;  // MPI_COMM_WORLD of the sequential MPI stub
constexpr int kMaxWorkspaceRetries = 4;
/// Below this size PORD is replaced by AMF: PORD calls exit() on graphs of one or two vertices
/// ("Error in function orderMinPriority: no valid number of stages in multisector"), and for
/// small matrices the ordering hardly matters.
constexpr Index kMinPordSize = 1000;

/// Meaning of the negative INFOG(1) values a sequential, centralized, in-core run can give.
std::string mumps_error_meaning(int infog1) {
  switch (infog1) {
    case -5: case -7: case -13: return "memory allocation failed";
    case -6: return "the matrix is structurally singular";
    case -8: case -9: case -14: case -15: case -17: case -20: return "workspace too small";
    case -10: return "the matrix is numerically singular";
    case -11: case -12: return "internal real workspace too small";
    case -16: return "N out of range";
    case -19: return "the maximum memory allowed (ICNTL(23)) is too small";
    default: return "see the MUMPS users' guide";
  }
}

bool is_workspace_error(int infog1) {
  return infog1 == -8 || infog1 == -9 || infog1 == -14 || infog1 == -15 || infog1 == -17 ||
         infog1 == -20;
}

}  // namespace

struct MumpsSolver::Impl {
  DMUMPS_STRUC_C id{};
  bool initialized = false;
  Ordering ordering;
  std::vector<MUMPS_INT> irn, jcn;  // 1-based coordinates of the analyzed pattern

  explicit Impl(Ordering o) : ordering(o) {}
  ~Impl() { end(); }

  void call(MUMPS_INT job) {
    id.job = job;
    dmumps_c(&id);
  }
  void end() {
    if (!initialized) return;
    call(kJobEnd);
    initialized = false;
  }
  /// A fresh instance: JOB = -1 resets every control parameter, so set ours afterwards.
  void init(Index n) {
    end();
    id = DMUMPS_STRUC_C{};
    id.par = 1;  // the host takes part in the work
    id.sym = 0;  // unsymmetric
    id.comm_fortran = kUseCommWorld;
    call(kJobInit);
    VESICLE_CHECK(id.infog[0] >= 0, "mumps: initialization failed: INFOG(1) = " << id.infog[0]);
    initialized = true;
    id.icntl[0] = -1;  // ICNTL(1..4): no error, diagnostic or statistics output
    id.icntl[1] = -1;
    id.icntl[2] = -1;
    id.icntl[3] = 0;
    const Ordering used = ordering == Ordering::pord && n < kMinPordSize ? Ordering::amf : ordering;
    id.icntl[6] = static_cast<MUMPS_INT>(used);  // ICNTL(7)
    // ICNTL(24) = 1: count the pivots below the null-pivot threshold (CNTL(3) = 0: MUMPS's
    // machine-precision default) instead of factorizing through them. Without it a singular
    // matrix is caught only if a pivot comes out exactly zero, which after scaling it rarely does.
    id.icntl[23] = 1;
  }
  int infog1() const { return id.infog[0]; }
  int infog2() const { return id.infog[1]; }
};

MumpsSolver::MumpsSolver(Ordering ordering) : impl_(std::make_unique<Impl>(ordering)) {}
MumpsSolver::~MumpsSolver() = default;

double MumpsSolver::factorization_megabytes() const {
  return impl_->initialized && is_factorized() ? impl_->id.infog[17] : 0.0;
}

double MumpsSolver::factor_entries() const {
  if (!impl_->initialized || !is_factorized()) return 0.0;
  const MUMPS_INT entries = impl_->id.infog[28];  // negative: in millions
  return entries >= 0 ? static_cast<double>(entries) : -1e6 * static_cast<double>(entries);
}

void MumpsSolver::analyze_pattern() {
  const SparseMatrix& A = matrix();
  Impl& m = *impl_;
  const Index n = static_cast<Index>(A.rows());
  m.init(n);
  m.irn.resize(static_cast<std::size_t>(A.nonZeros()));
  m.jcn.resize(m.irn.size());
  for (Index j = 0; j < n; ++j) {
    for (Index k = A.outerIndexPtr()[j]; k < A.outerIndexPtr()[j + 1]; ++k) {
      m.irn[k] = A.innerIndexPtr()[k] + 1;
      m.jcn[k] = j + 1;
    }
  }
  m.id.n = n;
  m.id.nnz = A.nonZeros();
  m.id.irn = m.irn.data();
  m.id.jcn = m.jcn.data();
  // The analysis uses the values for the maximum-transversal and scaling preprocessing.
  m.id.a = const_cast<double*>(A.valuePtr());  // MUMPS only reads A
  m.call(kJobAnalyze);
  VESICLE_CHECK(m.infog1() >= 0, name() << ": analysis of the " << n << " x " << n << " matrix ("
                                        << A.nonZeros() << " nonzeros) failed: INFOG(1) = "
                                        << m.infog1() << ", INFOG(2) = " << m.infog2() << ": "
                                        << mumps_error_meaning(m.infog1()));
}

void MumpsSolver::factorize_values() {
  const SparseMatrix& A = matrix();
  Impl& m = *impl_;
  m.id.a = const_cast<double*>(A.valuePtr());  // the pattern is the analyzed one
  m.call(kJobFactorize);
  for (int retry = 0; retry < kMaxWorkspaceRetries && is_workspace_error(m.infog1()); ++retry) {
    m.id.icntl[13] *= 2;  // ICNTL(14): percentage increase of the estimated workspace
    m.call(kJobFactorize);
  }
  VESICLE_CHECK(m.infog1() >= 0, name() << ": numeric factorization of the " << A.rows() << " x "
                                        << A.cols() << " matrix failed: INFOG(1) = "
                                        << m.infog1() << ", INFOG(2) = " << m.infog2() << ": "
                                        << mumps_error_meaning(m.infog1()));
  VESICLE_CHECK(m.id.infog[27] == 0, name() << ": numeric factorization of the " << A.rows()
                                            << " x " << A.cols() << " matrix found "
                                            << m.id.infog[27]
                                            << " null pivots (INFOG(28)): the matrix is "
                                               "numerically singular");
}

void MumpsSolver::solve_factorized(const VecX& b, VecX& x, bool /*for_preconditioner*/) {
  Impl& m = *impl_;
  x = b;  // MUMPS overwrites the right-hand side with the solution
  m.id.rhs = x.data();
  m.id.nrhs = 1;
  m.id.lrhs = static_cast<MUMPS_INT>(x.size());
  m.call(kJobSolve);
  m.id.rhs = nullptr;
  VESICLE_CHECK(m.infog1() >= 0, name() << ": solve failed: INFOG(1) = " << m.infog1()
                                        << ", INFOG(2) = " << m.infog2() << ": "
                                        << mumps_error_meaning(m.infog1()));
}

}  // namespace vesicle
