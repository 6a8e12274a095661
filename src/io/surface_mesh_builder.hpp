#pragma once
// Turns the vertices and triangles parsed from a mesh file into a checked SurfaceMeshData.
// Shared by the readers in this folder.
#include <string>
#include <vector>

#include "common/types.hpp"
#include "mesh/triangle_mesh.hpp"

namespace vesicle {

/// Builds the connectivity and runs TriangleMesh::check_closed_surface(source). Errors are
/// prefixed by `source`; `numbering_note` (e.g. " (triangles numbered from 0 in file order)")
/// is appended to them so the indices in the message can be found in the file.
TriangleMesh build_closed_surface_mesh(const std::string& source, const std::string& numbering_note,
                                       Index n_vertices,
                                       std::vector<TriangleMesh::Triangle> triangles);

/// Appends `numbering_note` to any error of check_surface_geometry(mesh, nodes, source).
void check_surface_geometry_noted(const TriangleMesh& mesh, const Points& nodes,
                                  const std::string& source, const std::string& numbering_note);

/// Linear (vertex-only) file formats: the P2 edge nodes are placed at the edge midpoints.
/// `vertices` are in file order. Runs both load checks (closed surface, then geometry).
SurfaceMeshData build_linear_surface(const std::string& source, const std::string& numbering_note,
                                     const std::vector<Vec3>& vertices,
                                     std::vector<TriangleMesh::Triangle> triangles);

}  // namespace vesicle
