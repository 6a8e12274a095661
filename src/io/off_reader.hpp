#pragma once
#include <istream>
#include <string>

#include "mesh/triangle_mesh.hpp"

namespace vesicle {

/// Reads an ASCII OFF surface (Object File Format, plain "OFF" variant):
///   OFF
///   n_vertices n_faces [n_edges]      (may also follow "OFF" on the first line)
///   x y z                             n_vertices lines
///   3 i j k [colour ...]              n_faces lines, 0-based vertex indices
/// '#' starts a comment. Faces must be triangles; polygons and the COFF/NOFF/binary variants are
/// rejected. P2 edge nodes are placed at the edge midpoints (a linear format). Runs
/// check_closed_surface and check_surface_geometry; every vertex must belong to a triangle.
/// Errors name the file and, where applicable, the line; vertices and triangles are numbered
/// from 0 in file order, as in the file.
SurfaceMeshData read_off(const std::string& path);
/// The same for a mesh held in `stream` (e.g. a std::istringstream); `source` names it in
/// messages where a path would be.
SurfaceMeshData read_off(std::istream& stream, const std::string& source);

}  // namespace vesicle
