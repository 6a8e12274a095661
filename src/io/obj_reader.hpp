#pragma once
#include <istream>
#include <string>

#include "mesh/triangle_mesh.hpp"

namespace vesicle {

/// Reads a Wavefront OBJ surface: `v x y z [w]` or `v x y z r g b` vertex lines (w and
/// colours ignored) and `f a b c` faces,
/// where each corner may be `a`, `a/t`, `a/t/n` or `a//n` (texture and normal indices are
/// ignored). Vertex indices are 1-based; negative ones count back from the latest vertex.
/// Faces must be triangles: polygons are rejected. `vt`, `vn`, `vp`, `g`, `o`, `s`, `l`, `p`,
/// `usemtl` and `mtllib` lines are ignored; any other statement is an error. '#' starts a
/// comment. P2 edge nodes are placed at the edge midpoints (a linear format). Runs
/// check_closed_surface and check_surface_geometry; every vertex must belong to a triangle.
/// \note Messages from those checks number vertices and triangles from 0 in file order (they say
/// so); line-level messages quote the file's own 1-based indices.
SurfaceMeshData read_obj(const std::string& path);
/// The same for a mesh held in `stream` (e.g. a std::istringstream); `source` names it in
/// messages where a path would be.
SurfaceMeshData read_obj(std::istream& stream, const std::string& source);

}  // namespace vesicle
