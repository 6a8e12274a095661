#pragma once
// Multi-field block layouts composed from scalar spaces (dune-functions' composite/power):
// e.g. Taylor-Hood = {u: P2 x 3 components, p: P1}; Cahn-Hilliard = {phi: P2, mu: P2}.
#include <string>
#include <vector>

#include "fe/scalar_space.hpp"

namespace vesicle {

/// One field of a block system: a scalar space taken `components` times (power space).
struct FieldBlock {
  std::string name;
  const ScalarSpace* space;
  int components = 1;
};

/// Global numbering of a multi-field system. Fields are stacked in the order given; inside a
/// vector field the components are stacked blockwise (all x DoFs, then all y, then all z), so a
/// scalar operator times the identity is three copies of one scalar block. The element matrix
/// of the system is numbered the same way with the element's local DoFs: for {u: P2 x 3,
/// p: P1} component c of u takes rows 6 c .. 6 c + 5 and p rows 18 .. 20.
class BlockLayout {
 public:
  explicit BlockLayout(std::vector<FieldBlock> fields);

  Index n_fields() const { return static_cast<Index>(fields_.size()); }
  const FieldBlock& field(Index f) const { return fields_[f]; }
  /// Index of the field called `name`; throws vesicle::Error if there is none.
  Index field_index(const std::string& name) const;
  /// First global DoF of component c of field f.
  Index offset(Index f, int c = 0) const {
    return offsets_[f] + c * fields_[f].space->n_dofs();
  }
  /// Global DoF of scalar DoF `dof` of component c of field f.
  Index global(Index f, int c, Index dof) const { return offset(f, c) + dof; }
  /// Number of DoFs of field f (all components).
  Index field_size(Index f) const { return fields_[f].components * fields_[f].space->n_dofs(); }
  Index size() const { return offsets_.back(); }

  /// First row of component c of field f in the element matrix (local DoF a of that component
  /// is row element_offset(f, c) + a).
  int element_offset(Index f, int c = 0) const {
    return element_offsets_[f] + c * fields_[f].space->dofs_per_element();
  }
  /// Rows of the element matrix: the local DoFs of every field and component.
  int element_size() const { return element_offsets_.back(); }

 private:
  std::vector<FieldBlock> fields_;
  std::vector<Index> offsets_;          // n_fields + 1 entries
  std::vector<int> element_offsets_;    // n_fields + 1 entries
};

}  // namespace vesicle
