#pragma once
// Sparse LU by MUMPS 5 (multifrontal, sequential build of Debian's libmumps-seq): one analysis
// (fill-reducing ordering, elimination tree, memory estimates) reused for every numeric
// factorization while the sparsity pattern is unchanged. On the step systems of this project it
// factorizes several times faster than UMFPACK (docs/benchmarks.md, "Direct factorization of the
// step systems").
#include <memory>
#include <string>

#include "linalg/direct_solver.hpp"

namespace vesicle {

class MumpsInstance;  // the MUMPS library instance of one arithmetic (mumps_solver.cpp)

/// \note Single-threaded: the sequential MUMPS library calls the serial OpenBLAS.
/// \note Double precision (dmumps) by default; single precision (smumps) as a preconditioner.
/// \note MUMPS reads the matrix in coordinate form: analysis keeps 1-based row and column index
/// arrays (8 bytes per nonzero) besides the compressed copy DirectSolver owns; the values are
/// read from that copy, so the caller may reassemble or free its matrix after factorize().
/// \note The partial pivoting threshold is MUMPS's default (CNTL(1) = 0.01, with the automatic
/// scaling and maximum-transversal preprocessing), no iterative refinement: solve() and
/// apply_inverse() are the same plain forward and backward substitution.
/// Failure messages quote INFOG(1) and INFOG(2) with their meaning (e.g. -6: structurally
/// singular matrix). A numerically singular matrix is one with a pivot below MUMPS's null-pivot
/// threshold (ICNTL(24) = 1, CNTL(3) = 0: about machine precision times the norm of the scaled
/// matrix); factorize() then throws, naming the number of such pivots (INFOG(28)). When the
/// factorization runs out of its estimated workspace (INFOG(1) = -9 and relatives) it is
/// retried with twice the relaxation ICNTL(14) (60 % to begin with, so that delayed pivots
/// rarely need it), at most four times.
/// \note Not used: the block low-rank factorization (ICNTL(35)); its clustering crashes in
/// Debian 12's SCOTCH 7.0.3 (docs/benchmarks.md).
class MumpsSolver final : public DirectSolver {
 public:
  /// The fill-reducing orderings of this MUMPS build (ICNTL(7); METIS is not compiled in).
  enum class Ordering {
    amd = 0,    ///< approximate minimum degree
    amf = 2,    ///< approximate minimum fill (`automatic` picks it for small matrices)
    scotch = 3, ///< SCOTCH nested dissection
    pord = 4,   ///< PORD nested dissection; AMF for n < 1000 (PORD aborts the process on
                ///< graphs of one or two vertices)
    qamd = 6,   ///< AMD with quasi-dense row detection
    automatic = 7  ///< MUMPS's choice: SCOTCH for our systems from 18k unknowns on
  };

  /// The arithmetic of the factors. `single` (smumps) rounds the matrix and each right-hand side
  /// to float: half the memory and about half the time of factorization and substitution, with
  /// solutions accurate to about 1e-7 times the condition number: a preconditioner (under
  /// GMRES, which computes the residual in double), not a direct solver.
  enum class Precision { double_precision, single };

  /// The default, PORD, factorizes the flow system as fast as SCOTCH (and 1.7x faster than
  /// AMF, 5x faster than AMD) at a third of SCOTCH's analysis time.
  explicit MumpsSolver(Ordering ordering = Ordering::pord,
                       Precision precision = Precision::double_precision);
  ~MumpsSolver() override;
  /// "mumps", or "mumps_single" for single precision.
  std::string name() const override;

  /// Megabytes MUMPS allocated during the last factorization (INFOG(18)); 0 before one.
  double factorization_megabytes() const;
  /// Entries in the L and U factors of the last factorization (INFOG(29)); 0 before one.
  double factor_entries() const;
  /// Pivots the last factorization delayed by the threshold pivoting (INFOG(13)); 0 before one.
  int delayed_pivots() const;
  /// Times the last factorization ran out of its workspace and was repeated with more (the
  /// estimate of the analysis plus 60 %: kWorkspacePercent in mumps_solver.cpp).
  int workspace_retries() const { return workspace_retries_; }

 protected:
  void analyze_pattern() override;
  void factorize_values() override;
  void solve_factorized(const VecX& b, VecX& x, bool for_preconditioner) override;

 private:
  Precision precision_;
  std::unique_ptr<MumpsInstance> instance_;
  int workspace_retries_ = 0;
};

}  // namespace vesicle
