#include "assembly/system_matrix.hpp"

#include <algorithm>

#include "common/error.hpp"

namespace vesicle {

std::vector<BlockCoupling> all_components(const BlockLayout& layout, Index row_field,
                                          Index col_field) {
  std::vector<BlockCoupling> blocks;
  for (int rc = 0; rc < layout.field(row_field).components; ++rc) {
    for (int cc = 0; cc < layout.field(col_field).components; ++cc) {
      blocks.push_back({row_field, rc, col_field, cc});
    }
  }
  return blocks;
}

std::vector<BlockCoupling> diagonal_components(const BlockLayout& layout, Index row_field,
                                               Index col_field) {
  VESICLE_CHECK(layout.field(row_field).components == layout.field(col_field).components,
                "diagonal coupling of fields '" << layout.field(row_field).name << "' and '"
                                                << layout.field(col_field).name
                                                << "' with different component counts");
  std::vector<BlockCoupling> blocks;
  for (int c = 0; c < layout.field(row_field).components; ++c) {
    blocks.push_back({row_field, c, col_field, c});
  }
  return blocks;
}

namespace {

// Elements around each DoF of a scalar space, in increasing element order (CSR).
struct DofElements {
  std::vector<Index> offsets;  // n_dofs + 1
  std::vector<Index> elements;
};

DofElements dof_elements(const ScalarSpace& space) {
  const Index n_elements = space.mesh().n_triangles();
  DofElements d;
  d.offsets.assign(space.n_dofs() + 1, 0);
  for (Index t = 0; t < n_elements; ++t) {
    const auto dofs = space.element_dofs(t);
    for (int a = 0; a < space.dofs_per_element(); ++a) ++d.offsets[dofs[a] + 1];
  }
  for (Index i = 0; i < space.n_dofs(); ++i) d.offsets[i + 1] += d.offsets[i];
  d.elements.resize(d.offsets.back());
  std::vector<Index> next(d.offsets.begin(), d.offsets.end() - 1);
  for (Index t = 0; t < n_elements; ++t) {
    const auto dofs = space.element_dofs(t);
    for (int a = 0; a < space.dofs_per_element(); ++a) d.elements[next[dofs[a]]++] = t;
  }
  return d;
}

}  // namespace

SystemMatrix::SystemMatrix(const BlockLayout& layout, std::vector<BlockCoupling> couplings,
                           ValuePositions positions)
    : layout_(&layout), couplings_(std::move(couplings)), matrix_(layout.size(), layout.size()) {
  VESICLE_CHECK(layout.n_fields() > 0, "system matrix needs at least one field");
  for (const BlockCoupling& b : couplings_) {
    VESICLE_CHECK(b.row_field >= 0 && b.row_field < layout.n_fields() && b.col_field >= 0 &&
                      b.col_field < layout.n_fields() && b.row_component >= 0 &&
                      b.row_component < layout.field(b.row_field).components &&
                      b.col_component >= 0 &&
                      b.col_component < layout.field(b.col_field).components,
                  "block coupling refers to a field or component outside the layout");
    block_start_.push_back(entries_per_element_);
    entries_per_element_ += layout.field(b.row_field).space->dofs_per_element() *
                            layout.field(b.col_field).space->dofs_per_element();
  }
  // The pattern is built column by column straight into the compressed arrays (no triplet list:
  // at 163,842 P2 DoFs that would be 3 M triplets and two more copies of the matrix): the rows
  // of global column (col_field, cc, dof) are the row DoFs of the elements around dof, over
  // all couplings of that column block. Two passes: count, then fill; with
  // ValuePositions::cached the fill also records the value position of every element entry of
  // the column (from the sorted rows, no search).
  const bool cache_positions = positions == ValuePositions::cached;
  std::vector<const ScalarSpace*> spaces;
  std::vector<DofElements> around;
  auto elements_around = [&](const ScalarSpace* space) -> const DofElements& {
    for (std::size_t k = 0; k < spaces.size(); ++k) {
      if (spaces[k] == space) return around[k];
    }
    spaces.push_back(space);
    around.push_back(dof_elements(*space));
    return around.back();
  };
  std::vector<Index> last_column(layout.size(), -1);  // column in which a row was last seen
  std::vector<Index> rank(cache_positions ? layout.size() : 0);  // of a row in the column
  Index* outer = matrix_.outerIndexPtr();
  for (int pass = 0; pass < 2; ++pass) {
    Index* inner = pass == 1 ? matrix_.innerIndexPtr() : nullptr;
    if (pass == 1 && cache_positions) {
      positions_.assign(static_cast<std::size_t>(layout.field(0).space->mesh().n_triangles()) *
                            entries_per_element_,
                        -1);
    }
    std::fill(last_column.begin(), last_column.end(), -1);
    for (Index cf = 0; cf < layout.n_fields(); ++cf) {
      const ScalarSpace& cs = *layout.field(cf).space;
      for (int cc = 0; cc < layout.field(cf).components; ++cc) {
        std::vector<std::size_t> column_block;
        for (std::size_t b = 0; b < couplings_.size(); ++b) {
          if (couplings_[b].col_field == cf && couplings_[b].col_component == cc) {
            column_block.push_back(b);
          }
        }
        const Index c0 = layout.offset(cf, cc);
        const DofElements* elements = column_block.empty() ? nullptr : &elements_around(&cs);
        for (Index dof = 0; dof < cs.n_dofs(); ++dof) {
          const Index column = c0 + dof;
          Index count = 0;
          Index* first = inner != nullptr ? inner + outer[column] : nullptr;
          for (std::size_t b : column_block) {
            const ScalarSpace& rs = *layout.field(couplings_[b].row_field).space;
            const Index r0 = layout.offset(couplings_[b].row_field, couplings_[b].row_component);
            for (Index k = elements->offsets[dof]; k < elements->offsets[dof + 1]; ++k) {
              const auto rd = rs.element_dofs(elements->elements[k]);
              for (int i = 0; i < rs.dofs_per_element(); ++i) {
                const Index row = r0 + rd[i];
                if (last_column[row] == column) continue;
                last_column[row] = column;
                if (first != nullptr) first[count] = row;
                ++count;
              }
            }
          }
          if (first == nullptr) {
            outer[column + 1] = count;
            continue;
          }
          std::sort(first, first + count);
          if (!cache_positions) continue;
          for (Index k = 0; k < count; ++k) rank[first[k]] = k;
          for (std::size_t b : column_block) {
            const ScalarSpace& rs = *layout.field(couplings_[b].row_field).space;
            const Index r0 = layout.offset(couplings_[b].row_field, couplings_[b].row_component);
            const int nr = rs.dofs_per_element();
            for (Index k = elements->offsets[dof]; k < elements->offsets[dof + 1]; ++k) {
              const Index t = elements->elements[k];
              const auto cd = cs.element_dofs(t);
              const auto rd = rs.element_dofs(t);
              int j = 0;
              while (cd[j] != dof) ++j;
              Index* position = positions_.data() +
                                static_cast<std::size_t>(t) * entries_per_element_ +
                                block_start_[b] + j * nr;
              for (int i = 0; i < nr; ++i) position[i] = outer[column] + rank[r0 + rd[i]];
            }
          }
        }
      }
    }
    if (pass == 0) {
      outer[0] = 0;
      for (Index j = 0; j < layout.size(); ++j) outer[j + 1] += outer[j];
      matrix_.resizeNonZeros(outer[layout.size()]);
    }
  }
  set_zero();
}

void SystemMatrix::set_zero() {
  std::fill(matrix_.valuePtr(), matrix_.valuePtr() + matrix_.nonZeros(), 0.0);
}

void SystemMatrix::add_element(Index t, const ElementMatrix& L) {
  VESICLE_ASSERT(L.rows() == layout_->element_size() && L.cols() == layout_->element_size());
  for (std::size_t b = 0; b < couplings_.size(); ++b) {
    const BlockCoupling& c = couplings_[b];
    const int nr = layout_->field(c.row_field).space->dofs_per_element();
    const int nc = layout_->field(c.col_field).space->dofs_per_element();
    add_block(t, b,
              L.block(layout_->element_offset(c.row_field, c.row_component),
                      layout_->element_offset(c.col_field, c.col_component), nr, nc));
  }
}

Index SystemMatrix::coupling_index(Index row_field, int rc, Index col_field, int cc) const {
  for (std::size_t b = 0; b < couplings_.size(); ++b) {
    const BlockCoupling& c = couplings_[b];
    if (c.row_field == row_field && c.row_component == rc && c.col_field == col_field &&
        c.col_component == cc) {
      return static_cast<Index>(b);
    }
  }
  VESICLE_THROW("system matrix has no block (" << layout_->field(row_field).name << " " << rc
                                               << ", " << layout_->field(col_field).name << " "
                                               << cc << ")");
}

void add_element_vector(VecX& b, const BlockLayout& layout, Index t, const ElementVector& r) {
  VESICLE_ASSERT(r.size() == layout.element_size());
  for (Index f = 0; f < layout.n_fields(); ++f) {
    const ScalarSpace& space = *layout.field(f).space;
    const auto dofs = space.element_dofs(t);
    for (int c = 0; c < layout.field(f).components; ++c) {
      const Index global0 = layout.offset(f, c);
      const int local0 = layout.element_offset(f, c);
      for (int a = 0; a < space.dofs_per_element(); ++a) b[global0 + dofs[a]] += r[local0 + a];
    }
  }
}

Index SystemMatrix::find(Index row, Index col) const {
  const Index* outer = matrix_.outerIndexPtr();
  const Index* inner = matrix_.innerIndexPtr();
  const Index* begin = inner + outer[col];
  const Index* end = inner + outer[col + 1];
  const Index* it = std::lower_bound(begin, end, row);
  return (it != end && *it == row) ? static_cast<Index>(it - inner) : -1;
}

}  // namespace vesicle
