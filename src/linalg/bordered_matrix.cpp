#include "linalg/bordered_matrix.hpp"

#include "common/error.hpp"

namespace vesicle {

SparseMatrix bordered_matrix(const SparseMatrix& A, Index first_row, const Eigen::MatrixXd& C) {
  const Index n = A.rows();
  const Index m = static_cast<Index>(C.rows());
  const Index k = static_cast<Index>(C.cols());
  VESICLE_CHECK(A.cols() == n && A.isCompressed(),
                "bordered matrix: A must be square and compressed, got " << A.rows() << " x "
                                                                         << A.cols());
  VESICLE_CHECK(first_row >= 0 && first_row + m <= n && k > 0,
                "bordered matrix: constraint rows [" << first_row << ", " << first_row + m
                                                     << ") with " << k
                                                     << " columns do not fit a matrix of "
                                                     << n << " rows");
  SparseMatrix M(n + k, n + k);
  M.resizeNonZeros(A.nonZeros() + 2 * m * k);
  Index* outer = M.outerIndexPtr();
  Index* inner = M.innerIndexPtr();
  double* values = M.valuePtr();
  Index pos = 0;
  // Column j of [A; C^T]: A's entries, then row n + c holds C(j, c) (rows stay sorted).
  for (Index j = 0; j < n; ++j) {
    outer[j] = pos;
    for (Index p = A.outerIndexPtr()[j]; p < A.outerIndexPtr()[j + 1]; ++p) {
      inner[pos] = A.innerIndexPtr()[p];
      values[pos++] = A.valuePtr()[p];
    }
    if (j >= first_row && j < first_row + m) {
      for (Index c = 0; c < k; ++c) {
        inner[pos] = n + c;
        values[pos++] = C(j - first_row, c);
      }
    }
  }
  // Column n + c: C's column c on its rows; the zero block below is not stored.
  for (Index c = 0; c < k; ++c) {
    outer[n + c] = pos;
    for (Index i = 0; i < m; ++i) {
      inner[pos] = first_row + i;
      values[pos++] = C(i, c);
    }
  }
  outer[n + k] = pos;
  return M;
}

}  // namespace vesicle
