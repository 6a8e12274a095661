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

SystemMatrix::SystemMatrix(const BlockLayout& layout, const std::vector<BlockCoupling>& couplings)
    : layout_(&layout), matrix_(layout.size(), layout.size()) {
  VESICLE_CHECK(layout.n_fields() > 0, "system matrix needs at least one field");
  for (const BlockCoupling& b : couplings) {
    VESICLE_CHECK(b.row_field >= 0 && b.row_field < layout.n_fields() && b.col_field >= 0 &&
                      b.col_field < layout.n_fields(),
                  "block coupling refers to a field outside the layout");
  }
  // The pattern is built column by column straight into the compressed arrays (no triplet list:
  // at 163,842 P2 DoFs that would be 3 M triplets and two more copies of the matrix): the rows
  // of global column (col_field, cc, dof) are the row DoFs of the elements around dof, over
  // all couplings of that column block. Two passes: count, then fill.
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
  Index* outer = matrix_.outerIndexPtr();
  for (int pass = 0; pass < 2; ++pass) {
    Index* inner = pass == 1 ? matrix_.innerIndexPtr() : nullptr;
    std::fill(last_column.begin(), last_column.end(), -1);
    for (Index cf = 0; cf < layout.n_fields(); ++cf) {
      const ScalarSpace& cs = *layout.field(cf).space;
      for (int cc = 0; cc < layout.field(cf).components; ++cc) {
        std::vector<const BlockCoupling*> column_block;
        for (const BlockCoupling& b : couplings) {
          if (b.col_field == cf && b.col_component == cc) column_block.push_back(&b);
        }
        const Index c0 = layout.offset(cf, cc);
        const DofElements* elements = column_block.empty() ? nullptr : &elements_around(&cs);
        for (Index dof = 0; dof < cs.n_dofs(); ++dof) {
          const Index column = c0 + dof;
          Index count = 0;
          Index* first = inner != nullptr ? inner + outer[column] : nullptr;
          for (const BlockCoupling* b : column_block) {
            const ScalarSpace& rs = *layout.field(b->row_field).space;
            const Index r0 = layout.offset(b->row_field, b->row_component);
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
          if (first != nullptr) {
            std::sort(first, first + count);
          } else {
            outer[column + 1] = count;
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

Index SystemMatrix::find(Index row, Index col) const {
  const Index* outer = matrix_.outerIndexPtr();
  const Index* inner = matrix_.innerIndexPtr();
  const Index* begin = inner + outer[col];
  const Index* end = inner + outer[col + 1];
  const Index* it = std::lower_bound(begin, end, row);
  return (it != end && *it == row) ? static_cast<Index>(it - inner) : -1;
}

}  // namespace vesicle
