#pragma once
#include <string>
#include <vector>

#include "mesh/triangle_mesh.hpp"

namespace vesicle {

/// Reads a closed surface mesh, choosing the reader by the (case-insensitive) file extension:
///   .msh  Gmsh ASCII 2.2 / 4.1, 3- or 6-node triangles (read_gmsh)
///   .off  ASCII OFF (read_off)
///   .obj  Wavefront OBJ (read_obj)
///   .ply  ASCII PLY (read_ply)
/// Every reader runs TriangleMesh::check_closed_surface and check_surface_geometry, so the
/// result is a closed, manifold, outward-oriented surface with finite, non-degenerate triangles.
/// Throws vesicle::Error with a one-line message naming the file (and line): e.g. for an
/// unknown extension (listing the supported ones) or a missing file
/// ("cannot open mesh file 'x': No such file or directory").
SurfaceMeshData read_mesh(const std::string& path);

/// The extensions read_mesh accepts, with their leading dot: .msh, .obj, .off, .ply.
std::vector<std::string> supported_mesh_extensions();

}  // namespace vesicle
