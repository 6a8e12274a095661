#pragma once
// Detection of a folded (locally inverted) triangulation: the failure a moving mesh shows when a
// time step is too large for its node updates.
#include <optional>

#include "mesh/triangle_mesh.hpp"

namespace vesicle {

/// An edge whose two flat vertex triangles face opposite ways.
struct SurfaceFold {
  Index edge = -1;
  Index triangles[2] = {-1, -1};
  Real normal_cosine = 0;  ///< cosine of the angle between the two triangle normals (< 0)
};

/// The edge with the most negative cosine between the normals of its two triangles, if any is
/// negative: neighbouring triangles of a smooth consistently oriented surface meet at small
/// dihedral angles, a fold turns one of them over. `nodes`: the P2 nodes (vertices first).
std::optional<SurfaceFold> find_fold(const TriangleMesh& mesh, const Points& nodes);

}  // namespace vesicle
