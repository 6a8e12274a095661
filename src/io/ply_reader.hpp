#pragma once
#include <istream>
#include <string>

#include "mesh/triangle_mesh.hpp"

namespace vesicle {

/// Reads an ASCII PLY surface ("format ascii 1.0"). The header must declare an element
/// `vertex` with scalar properties x, y, z (other properties such as normals or colours are
/// read and ignored) and an element `face` with a list property `vertex_indices` (or
/// `vertex_index`) of 0-based vertex indices; other elements are skipped. Each element instance
/// is one line. Faces must be triangles; polygons are rejected. Binary PLY is rejected.
/// P2 edge nodes are placed at the edge midpoints (a linear format). Runs check_closed_surface
/// and check_surface_geometry; every vertex must belong to a triangle. Vertices and triangles
/// are numbered from 0 in file order, as in the file.
SurfaceMeshData read_ply(const std::string& path);
/// The same for a mesh held in `stream` (e.g. a std::istringstream); `source` names it in
/// messages where a path would be.
SurfaceMeshData read_ply(std::istream& stream, const std::string& source);

}  // namespace vesicle
