#pragma once
// A change of the triangulation carrying the P2 surface (MODEL.md 8: refinement, coarsening, edge
// swap), described by where every P2 node of the new mesh lies on the old one. The new node
// positions and every field follow from that description alone (fe/field_transfer.hpp), so the mesh
// layer never touches a coordinate beyond the flat vertex positions some operations need to decide
// (which edge to bisect first, whether a swap folds).
#include <array>
#include <vector>

#include "mesh/triangle_mesh.hpp"

namespace vesicle {

/// Where one P2 node of the new mesh lies on the old surface.
///  - old_node >= 0: it is that P2 node of the old mesh (a P2 field takes the old value, bitwise);
///  - old_triangle >= 0: the point xi (reference coordinates, fe/lagrange.hpp) of that old
///    triangle. Given for every node that is not an old node, and also for new vertices that are
///    old edge nodes (a P1 field, whose nodes are the vertices only, is evaluated there).
/// A node that is neither (old_node < 0 and old_triangle < 0) does not occur.
struct NodeOrigin {
  Index old_node = -1;
  Index old_triangle = -1;
  Vec2 xi = Vec2::Zero();
};

/// The old triangle a new triangle lies in, and the reference coordinates in it of the new
/// triangle's three corners (in the new triangle's vertex order). Only a refinement has them.
struct TriangleOrigin {
  Index old_triangle = -1;
  std::array<Vec2, 3> corners;
};

/// The new triangulation and the origin of each of its P2 nodes (TriangleMesh numbering).
struct MeshChange {
  TriangleMesh mesh;
  std::vector<NodeOrigin> nodes;
  /// One per new triangle if the change is a refinement (every new triangle lies in one old
  /// triangle, so the P2 surface and every P2 and P1 field restrict exactly); empty otherwise (the
  /// new surface interpolates the old one).
  std::vector<TriangleOrigin> triangles;

  bool is_refinement() const { return !triangles.empty(); }
};

}  // namespace vesicle
