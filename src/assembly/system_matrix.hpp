#pragma once
// A block sparse matrix whose pattern is built once per mesh from the block couplings of a
// BlockLayout; afterwards only values change (connectivity never changes while the surface moves).
#include <vector>

#include "common/error.hpp"
#include "fe/block_layout.hpp"

namespace vesicle {

/// Which (row field, row component) x (column field, column component) block is non-zero.
struct BlockCoupling {
  Index row_field;
  int row_component;
  Index col_field;
  int col_component;
};

/// All component pairs of fields (row_field, col_field): 9 blocks for two 3-vectors.
std::vector<BlockCoupling> all_components(const BlockLayout& layout, Index row_field,
                                          Index col_field);
/// Component-diagonal blocks (c, c) of two fields with equal component counts: a scalar
/// operator times the identity.
std::vector<BlockCoupling> diagonal_components(const BlockLayout& layout, Index row_field,
                                               Index col_field);

/// Square sparse matrix (layout.size() x layout.size()) with a fixed pattern: the union over
/// all elements of the element couplings of the given blocks.
class SystemMatrix {
 public:
  SystemMatrix(const BlockLayout& layout, const std::vector<BlockCoupling>& couplings);

  const BlockLayout& layout() const { return *layout_; }
  const SparseMatrix& matrix() const { return matrix_; }
  SparseMatrix& matrix() { return matrix_; }
  /// Zeroes all values, keeping the pattern.
  void set_zero();

  /// Adds the element matrix `local` (rows: local DoFs of the row field's space on element t,
  /// columns: those of the column field's space) into block (row_field, rc) x (col_field, cc).
  /// The block must be one of the couplings given on construction (checked in debug builds).
  template <class LocalMatrix>
  void add(Index t, Index row_field, int rc, Index col_field, int cc, const LocalMatrix& local);

  /// Position of entry (row, col) in the value array; -1 if it is not in the pattern.
  Index find(Index row, Index col) const;

 private:
  const BlockLayout* layout_;
  SparseMatrix matrix_;
};

template <class LocalMatrix>
void SystemMatrix::add(Index t, Index row_field, int rc, Index col_field, int cc,
                       const LocalMatrix& local) {
  const ScalarSpace& rs = *layout_->field(row_field).space;
  const ScalarSpace& cs = *layout_->field(col_field).space;
  const auto rd = rs.element_dofs(t);
  const auto cd = cs.element_dofs(t);
  const Index r0 = layout_->offset(row_field, rc);
  const Index c0 = layout_->offset(col_field, cc);
  double* values = matrix_.valuePtr();
  for (int j = 0; j < cs.dofs_per_element(); ++j) {
    for (int i = 0; i < rs.dofs_per_element(); ++i) {
      const Index k = find(r0 + rd[i], c0 + cd[j]);
      VESICLE_ASSERT(k >= 0);
      values[k] += local(i, j);
    }
  }
}

}  // namespace vesicle
