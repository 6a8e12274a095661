#pragma once
#include <istream>
#include <string>

#include "mesh/triangle_mesh.hpp"

namespace vesicle {

/// Reads a Gmsh mesh file, ASCII format version 2.2 (also 2.0, 2.1) or 4.1.
///
/// Uses the triangles: element type 2 (3-node) or type 9 (6-node, all triangles of one type).
/// Elements of dimension 0, 1 and 3 (points, lines, volume elements) are ignored; any other
/// 2-D element type (quadrangles, higher-order triangles) is an error. Unknown sections
/// ($PhysicalNames, $Entities, $NodeData ...) are skipped. Binary files and version 4.0 are
/// rejected.
///
/// Node tags may be arbitrary (non-contiguous, unordered): the corner nodes of the triangles
/// become vertices 0, 1, ... in their $Nodes order; nodes used by no triangle are dropped.
/// Triangles keep their $Elements order. For 6-node triangles the edge-node positions come
/// from the file: Gmsh's node order (vertices, then edges (0-1), (1-2), (2-0)) is ours, and the
/// two triangles of an edge must name the same edge node, else an error. For 3-node triangles
/// the edge nodes are the edge midpoints.
///
/// Runs check_closed_surface and check_surface_geometry. Every error is one line naming the
/// file, the line where applicable, and what was expected.
SurfaceMeshData read_gmsh(const std::string& path);
/// The same for a mesh held in `stream` (e.g. a std::istringstream); `source` names it in
/// messages where a path would be.
SurfaceMeshData read_gmsh(std::istream& stream, const std::string& source);

}  // namespace vesicle
