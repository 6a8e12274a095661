#pragma once
// A direct solver for bordered matrices M = [[A, C], [C^T, 0]] (bordered_matrix.hpp) with k
// border rows and a nonsingular A: it factorizes A alone and eliminates the border through the
// Schur complement S = C^T A^{-1} C. A sparse direct solver given M itself orders the k dense
// rows and columns badly (at icosphere level 3 the flow system with the six momentum
// constraints took 77 s to factorize with MUMPS instead of under 1 s); here they cost k
// substitutions and a k x k LU per factorization, and 2 k n flops per solve.
#include <memory>

#include "linalg/linear_solver.hpp"

namespace vesicle {

class BorderedSolver final : public LinearSolver {
 public:
  /// direct: the solver of A (owned, shared so a LaggedFactorizationSolver can hold this one);
  /// border: k >= 1, the number of trailing constraint rows and columns of every M.
  BorderedSolver(std::shared_ptr<LinearSolver> direct, int border);

  void analyze(const SparseMatrix& M) override;
  /// Factorizes the leading block A of M, solves A Z = C and factorizes S = C^T Z. Throws if S
  /// is singular (the constraints are dependent or A maps C's range onto their null space).
  void factorize(const SparseMatrix& M) override;
  SolveStats solve(const VecX& b, VecX& x) override;
  void apply_inverse(const VecX& r, VecX& z) override;
  /// "bordered[<direct name>]"
  std::string name() const override;

 private:
  std::shared_ptr<LinearSolver> direct_;
  int border_;
  SparseMatrix A_;          // leading block of the last factorized M
  Eigen::MatrixXd C_, Z_;   // its border columns and A^{-1} C
  Eigen::PartialPivLU<Eigen::MatrixXd> S_;
  bool factorized_ = false;
};

}  // namespace vesicle
