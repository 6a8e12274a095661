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

SystemMatrix::SystemMatrix(const BlockLayout& layout, const std::vector<BlockCoupling>& couplings)
    : layout_(&layout), matrix_(layout.size(), layout.size()) {
  VESICLE_CHECK(layout.n_fields() > 0, "system matrix needs at least one field");
  const TriangleMesh& mesh = layout.field(0).space->mesh();
  std::vector<Eigen::Triplet<double, Index>> entries;
  for (const BlockCoupling& b : couplings) {
    VESICLE_CHECK(b.row_field >= 0 && b.row_field < layout.n_fields() && b.col_field >= 0 &&
                      b.col_field < layout.n_fields(),
                  "block coupling refers to a field outside the layout");
    const ScalarSpace& rs = *layout.field(b.row_field).space;
    const ScalarSpace& cs = *layout.field(b.col_field).space;
    const Index r0 = layout.offset(b.row_field, b.row_component);
    const Index c0 = layout.offset(b.col_field, b.col_component);
    for (Index t = 0; t < mesh.n_triangles(); ++t) {
      const auto rd = rs.element_dofs(t);
      const auto cd = cs.element_dofs(t);
      for (int i = 0; i < rs.dofs_per_element(); ++i) {
        for (int j = 0; j < cs.dofs_per_element(); ++j) {
          entries.emplace_back(r0 + rd[i], c0 + cd[j], 0.0);
        }
      }
    }
  }
  matrix_.setFromTriplets(entries.begin(), entries.end());
  matrix_.makeCompressed();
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
