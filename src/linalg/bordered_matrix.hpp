#pragma once
// Linear constraints C^T x = g on the solution of A x = b, imposed by Lagrange multipliers
// lambda: the bordered system
//   [ A    C ] [ x      ]   [ b ]
//   [ C^T  0 ] [ lambda ] = [ g ].
// C is dense but lives on a fixed range of rows (the rows of one block field), so the bordered
// matrix has a fixed pattern for a fixed A pattern, and goes to any LinearSolver as it is.
#include "common/types.hpp"

namespace vesicle {

/// The bordered matrix above, (n + k) x (n + k) for A n x n (compressed storage) and C of k
/// columns whose m rows are rows [first_row, first_row + m) of the full n-row C (the other rows
/// are zero). Every entry of C is stored, zero or not, so the pattern depends only on A's
/// pattern, first_row, m and k. Throws vesicle::Error on inconsistent sizes.
SparseMatrix bordered_matrix(const SparseMatrix& A, Index first_row, const Eigen::MatrixXd& C);

}  // namespace vesicle
