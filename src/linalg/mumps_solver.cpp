#include "linalg/mumps_solver.hpp"

#include <dmumps_c.h>
#include <smumps_c.h>

#include <type_traits>
#include <vector>

#include "common/error.hpp"

namespace vesicle {

namespace {

constexpr MUMPS_INT kJobInit = -1, kJobEnd = -2, kJobAnalyze = 1, kJobFactorize = 2, kJobSolve = 3;
constexpr MUMPS_INT kUseCommWorld = -987654;  // MPI_COMM_WORLD of the sequential MPI stub
constexpr int kMaxWorkspaceRetries = 4;
/// ICNTL(14), the workspace beyond the analysis estimate in percent (MUMPS's default is 20).
/// Pivots delayed by the threshold pivoting enlarge the fronts: the flow system at tau ~1e-4
/// delays up to 24k of its 89k pivots and overflowed 20 % (a retry, which repeats the whole
/// factorization); 60 % needed no retry in the adapted eps = 0.02 runs (docs/benchmarks.md).
/// The factors are the same either way: only the memory reserved for them changes.
constexpr MUMPS_INT kWorkspacePercent = 60;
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

/// The MUMPS instance of one arithmetic: the structure and entry point of dmumps (double) or
/// smumps (single).
template <class Scalar>
struct Arithmetic;
template <>
struct Arithmetic<double> {
  using Struc = DMUMPS_STRUC_C;
  static void call(Struc* id) { dmumps_c(id); }
};
template <>
struct Arithmetic<float> {
  using Struc = SMUMPS_STRUC_C;
  static void call(Struc* id) { smumps_c(id); }
};

}  // namespace

/// The precision-independent interface of the MUMPS instance (see Instance below).
class MumpsInstance {
 public:
  virtual ~MumpsInstance() = default;
  /// A fresh instance for the n unknowns of A, then the analysis of the pattern irn, jcn; the
  /// values of A feed the scaling and maximum-transversal preprocessing.
  virtual void analyze(const SparseMatrix& A) = 0;
  virtual void factorize(const SparseMatrix& A) = 0;
  virtual void retry_factorization_with_more_workspace() = 0;
  /// x = b overwritten with A^{-1} b.
  virtual void solve(VecX& x) = 0;
  virtual int infog(int i) const = 0;  ///< INFOG(i), 1-based like the users' guide
  virtual bool initialized() const = 0;

  std::vector<MUMPS_INT> irn, jcn;  // 1-based coordinates of the analyzed pattern
};

namespace {

template <class Scalar>
class Instance final : public MumpsInstance {
 public:
  explicit Instance(MumpsSolver::Ordering ordering) : ordering_(ordering) {}
  ~Instance() override { end(); }

  void analyze(const SparseMatrix& A) override {
    const Index n = static_cast<Index>(A.rows());
    init(n);
    id_.n = n;
    id_.nnz = static_cast<MUMPS_INT8>(irn.size());
    id_.irn = const_cast<MUMPS_INT*>(irn.data());  // MUMPS only reads them
    id_.jcn = const_cast<MUMPS_INT*>(jcn.data());
    id_.a = values(A);
    call(kJobAnalyze);
  }
  void factorize(const SparseMatrix& A) override {
    id_.a = values(A);  // the pattern is the analyzed one
    call(kJobFactorize);
  }
  void retry_factorization_with_more_workspace() override {
    id_.icntl[13] *= 2;  // ICNTL(14): percentage increase of the estimated workspace
    call(kJobFactorize);
  }
  void solve(VecX& x) override {
    Scalar* rhs = nullptr;
    if constexpr (std::is_same_v<Scalar, double>) {
      rhs = x.data();
    } else {
      rhs_ = x.cast<float>();
      rhs = rhs_.data();
    }
    id_.rhs = rhs;
    id_.nrhs = 1;
    id_.lrhs = static_cast<MUMPS_INT>(x.size());
    call(kJobSolve);
    id_.rhs = nullptr;
    if constexpr (!std::is_same_v<Scalar, double>) x = rhs_.template cast<double>();
  }
  int infog(int i) const override { return id_.infog[i - 1]; }
  bool initialized() const override { return initialized_; }

 private:
  using Struc = typename Arithmetic<Scalar>::Struc;

  void call(MUMPS_INT job) {
    id_.job = job;
    Arithmetic<Scalar>::call(&id_);
  }
  void end() {
    if (!initialized_) return;
    call(kJobEnd);
    initialized_ = false;
  }
  /// A fresh instance: JOB = -1 resets every control parameter, so set ours afterwards.
  void init(Index n) {
    end();
    id_ = Struc{};
    id_.par = 1;  // the host takes part in the work
    id_.sym = 0;  // unsymmetric
    id_.comm_fortran = kUseCommWorld;
    call(kJobInit);
    VESICLE_CHECK(id_.infog[0] >= 0, "mumps: initialization failed: INFOG(1) = " << id_.infog[0]);
    initialized_ = true;
    id_.icntl[0] = -1;  // ICNTL(1..4): no error, diagnostic or statistics output
    id_.icntl[1] = -1;
    id_.icntl[2] = -1;
    id_.icntl[3] = 0;
    using Ordering = MumpsSolver::Ordering;
    const Ordering used =
        ordering_ == Ordering::pord && n < kMinPordSize ? Ordering::amf : ordering_;
    id_.icntl[6] = static_cast<MUMPS_INT>(used);  // ICNTL(7)
    // ICNTL(24) = 1: count the pivots below the null-pivot threshold (CNTL(3) = 0: MUMPS's
    // machine-precision default) instead of factorizing through them. Without it a singular
    // matrix is caught only if a pivot comes out exactly zero, which after scaling it rarely does.
    id_.icntl[23] = 1;
    id_.icntl[13] = kWorkspacePercent;  // ICNTL(14)
  }
  /// The values of A in this arithmetic: A's own array for double, a rounded copy for single.
  Scalar* values(const SparseMatrix& A) {
    if constexpr (std::is_same_v<Scalar, double>) {
      return const_cast<double*>(A.valuePtr());  // MUMPS only reads A
    } else {
      a_.assign(A.valuePtr(), A.valuePtr() + A.nonZeros());
      return a_.data();
    }
  }

  Struc id_{};
  bool initialized_ = false;
  MumpsSolver::Ordering ordering_;
  std::vector<Scalar> a_;                          // single: the rounded values
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> rhs_;   // single: the rounded right-hand side
};

std::unique_ptr<MumpsInstance> make_instance(MumpsSolver::Ordering ordering,
                                                 MumpsSolver::Precision precision) {
  if (precision == MumpsSolver::Precision::single) {
    return std::make_unique<Instance<float>>(ordering);
  }
  return std::make_unique<Instance<double>>(ordering);
}

}  // namespace

MumpsSolver::MumpsSolver(Ordering ordering, Precision precision)
    : precision_(precision), instance_(make_instance(ordering, precision)) {}
MumpsSolver::~MumpsSolver() = default;

std::string MumpsSolver::name() const {
  return precision_ == Precision::single ? "mumps_single" : "mumps";
}

double MumpsSolver::factorization_megabytes() const {
  return instance_->initialized() && is_factorized() ? instance_->infog(18) : 0.0;
}

int MumpsSolver::delayed_pivots() const {
  return instance_->initialized() && is_factorized() ? instance_->infog(13) : 0;
}

double MumpsSolver::factor_entries() const {
  if (!instance_->initialized() || !is_factorized()) return 0.0;
  const MUMPS_INT entries = instance_->infog(29);  // negative: in millions
  return entries >= 0 ? static_cast<double>(entries) : -1e6 * static_cast<double>(entries);
}

void MumpsSolver::analyze_pattern() {
  const SparseMatrix& A = matrix();
  MumpsInstance& m = *instance_;
  const Index n = static_cast<Index>(A.rows());
  m.irn.resize(static_cast<std::size_t>(A.nonZeros()));
  m.jcn.resize(m.irn.size());
  for (Index j = 0; j < n; ++j) {
    for (Index k = A.outerIndexPtr()[j]; k < A.outerIndexPtr()[j + 1]; ++k) {
      m.irn[k] = A.innerIndexPtr()[k] + 1;
      m.jcn[k] = j + 1;
    }
  }
  m.analyze(A);
  VESICLE_CHECK(m.infog(1) >= 0, name() << ": analysis of the " << n << " x " << n << " matrix ("
                                        << A.nonZeros() << " nonzeros) failed: INFOG(1) = "
                                        << m.infog(1) << ", INFOG(2) = " << m.infog(2) << ": "
                                        << mumps_error_meaning(m.infog(1)));
}

void MumpsSolver::factorize_values() {
  const SparseMatrix& A = matrix();
  MumpsInstance& m = *instance_;
  m.factorize(A);
  workspace_retries_ = 0;
  while (workspace_retries_ < kMaxWorkspaceRetries && is_workspace_error(m.infog(1))) {
    m.retry_factorization_with_more_workspace();
    ++workspace_retries_;
  }
  VESICLE_CHECK(m.infog(1) >= 0, name() << ": numeric factorization of the " << A.rows() << " x "
                                        << A.cols() << " matrix failed: INFOG(1) = "
                                        << m.infog(1) << ", INFOG(2) = " << m.infog(2) << ": "
                                        << mumps_error_meaning(m.infog(1)));
  VESICLE_CHECK(m.infog(28) == 0, name() << ": numeric factorization of the " << A.rows()
                                         << " x " << A.cols() << " matrix found " << m.infog(28)
                                         << " null pivots (INFOG(28)): the matrix is "
                                            "numerically singular");
}

void MumpsSolver::solve_factorized(const VecX& b, VecX& x, bool /*for_preconditioner*/) {
  MumpsInstance& m = *instance_;
  x = b;  // MUMPS overwrites the right-hand side with the solution
  m.solve(x);
  VESICLE_CHECK(m.infog(1) >= 0, name() << ": solve failed: INFOG(1) = " << m.infog(1)
                                        << ", INFOG(2) = " << m.infog(2) << ": "
                                        << mumps_error_meaning(m.infog(1)));
}

}  // namespace vesicle
