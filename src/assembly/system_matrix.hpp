#pragma once
// A block sparse matrix whose pattern is built once per mesh connectivity from the block
// couplings of a BlockLayout; afterwards only values change (moving the surface keeps the
// connectivity; a topology change needs a new matrix).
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

/// Dense element matrix and vector in the element numbering of a BlockLayout
/// (BlockLayout::element_offset): element_size() rows (and columns).
using ElementMatrix = Eigen::MatrixXd;
using ElementVector = Eigen::VectorXd;

/// How an element's entries find their place in the value array of a SystemMatrix.
enum class ValuePositions {
  /// Computed with the pattern, one Index per entry of every element's coupled blocks (972
  /// per element for the flow system): for a matrix assembled again and again (every step).
  cached,
  /// A binary search in the column per entry: for a matrix assembled once, which would pay
  /// more for computing and storing the positions than it saves.
  searched
};

/// Square sparse matrix (layout.size() x layout.size()) with a fixed pattern: the union over
/// all elements of the element couplings of the given blocks. Pattern and value positions
/// belong to the connectivity of the mesh: after a topology change build a new SystemMatrix
/// (the steps rebuild theirs with their layout when the surface's topology revision changes).
class SystemMatrix {
 public:
  SystemMatrix(const BlockLayout& layout, std::vector<BlockCoupling> couplings,
               ValuePositions positions = ValuePositions::cached);

  const BlockLayout& layout() const { return *layout_; }
  const std::vector<BlockCoupling>& couplings() const { return couplings_; }
  const SparseMatrix& matrix() const { return matrix_; }
  SparseMatrix& matrix() { return matrix_; }
  /// Zeroes all values, keeping the pattern.
  void set_zero();

  /// Adds the coupled blocks of the element matrix L of element t (layout().element_size()
  /// square, element numbering of the layout); entries of L outside the couplings are ignored.
  /// Elements that share no DoF may be added concurrently.
  void add_element(Index t, const ElementMatrix& L);

  /// Adds the element matrix `local` (rows: local DoFs of the row field's space on element t,
  /// columns: those of the column field's space) into block (row_field, rc) x (col_field, cc),
  /// which must be one of the couplings (throws vesicle::Error otherwise).
  template <class LocalMatrix>
  void add(Index t, Index row_field, int rc, Index col_field, int cc, const LocalMatrix& local);

  /// Position of entry (row, col) in the value array; -1 if it is not in the pattern.
  Index find(Index row, Index col) const;

 private:
  Index coupling_index(Index row_field, int rc, Index col_field, int cc) const;
  // Adds local(i, j) for the local DoFs (i, j) of coupling b on element t.
  template <class LocalMatrix>
  void add_block(Index t, std::size_t b, const LocalMatrix& local);

  const BlockLayout* layout_;
  std::vector<BlockCoupling> couplings_;
  SparseMatrix matrix_;
  // ValuePositions::cached: element t, coupling b, local (i, j) at
  // positions_[t * entries_per_element_ + block_start_[b] + j * rows + i]; else empty.
  std::vector<int> block_start_;
  Index entries_per_element_ = 0;
  std::vector<Index> positions_;
};

/// Adds the element vector r of element t (layout.element_size() entries, element numbering)
/// into the global vector b (layout.size() entries).
void add_element_vector(VecX& b, const BlockLayout& layout, Index t, const ElementVector& r);

template <class LocalMatrix>
void SystemMatrix::add_block(Index t, std::size_t b, const LocalMatrix& local) {
  const BlockCoupling& c = couplings_[b];
  const ScalarSpace& rs = *layout_->field(c.row_field).space;
  const ScalarSpace& cs = *layout_->field(c.col_field).space;
  double* values = matrix_.valuePtr();
  if (!positions_.empty()) {
    const Index* position = positions_.data() +
                            static_cast<std::size_t>(t) * entries_per_element_ + block_start_[b];
    for (int j = 0; j < cs.dofs_per_element(); ++j) {
      for (int i = 0; i < rs.dofs_per_element(); ++i) values[*position++] += local(i, j);
    }
    return;
  }
  const auto rd = rs.element_dofs(t);
  const auto cd = cs.element_dofs(t);
  const Index r0 = layout_->offset(c.row_field, c.row_component);
  const Index c0 = layout_->offset(c.col_field, c.col_component);
  for (int j = 0; j < cs.dofs_per_element(); ++j) {
    for (int i = 0; i < rs.dofs_per_element(); ++i) {
      const Index k = find(r0 + rd[i], c0 + cd[j]);
      VESICLE_ASSERT(k >= 0);
      values[k] += local(i, j);
    }
  }
}

template <class LocalMatrix>
void SystemMatrix::add(Index t, Index row_field, int rc, Index col_field, int cc,
                       const LocalMatrix& local) {
  add_block(t, static_cast<std::size_t>(coupling_index(row_field, rc, col_field, cc)), local);
}

}  // namespace vesicle
