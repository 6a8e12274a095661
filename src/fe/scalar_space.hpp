#pragma once
// A scalar Lagrange finite element space (P1 or P2) on a TriangleMesh: its DoF map.
#include <array>

#include "fe/lagrange.hpp"
#include "mesh/triangle_mesh.hpp"

namespace vesicle {

/// DoF map of a continuous scalar Lagrange space. P1 DoFs are the vertices; P2 DoFs are the P2
/// nodes (vertices, then edges) in TriangleMesh's numbering, so a P2 field and the node
/// positions share indices. The space keeps a reference to the mesh (which must outlive it).
class ScalarSpace {
 public:
  ScalarSpace(const TriangleMesh& mesh, LagrangeOrder order) : mesh_(&mesh), order_(order) {}

  LagrangeOrder order() const { return order_; }
  const TriangleMesh& mesh() const { return *mesh_; }
  Index n_dofs() const {
    return order_ == LagrangeOrder::P1 ? mesh_->n_vertices() : mesh_->n_p2_nodes();
  }
  int dofs_per_element() const { return n_shape_functions(order_); }
  /// Global DoFs of triangle t in local shape-function order (first dofs_per_element() entries).
  std::array<Index, 6> element_dofs(Index t) const {
    if (order_ == LagrangeOrder::P2) return mesh_->p2_nodes(t);
    const auto& tri = mesh_->triangle(t);
    return {tri[0], tri[1], tri[2], -1, -1, -1};
  }

 private:
  const TriangleMesh* mesh_;
  LagrangeOrder order_;
};

}  // namespace vesicle
