#pragma once
// Turns the vertices and triangles parsed from a mesh file into a checked SurfaceMeshData.
// Shared by the readers in this folder.
#include <array>
#include <cstddef>
#include <functional>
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

/// How build_p2_surface's messages name the input's triangles and nodes.
struct P2SurfaceNames {
  /// The start of a message about triangle t: "file.msh:12" (its line) or "vesicle.Mesh".
  std::function<std::string(std::size_t t)> location;
  /// Triangle t: "element 7" or "triangle 7".
  std::function<std::string(std::size_t t)> triangle;
  /// Triangle t when a message about another one refers to it: "element 7 (line 40)".
  std::function<std::string(std::size_t t)> other_triangle;
  /// The node in row `row` of the node list: its Gmsh tag or its row.
  std::function<std::string(std::size_t row)> node;
};

/// Formats that give triangles by node rows: each triangle's 3 corners, then (when
/// `quadratic`) the nodes of its local edges 0, 1, 2 (the VTK / Gmsh 6-node order). The corners
/// become the vertices, in row order; rows no triangle uses are dropped. Each edge gets the edge
/// node its triangles give (the same from both), or without `quadratic` its midpoint. Throws
/// vesicle::Error (named by `names`) when a node is a corner of one triangle and an edge node
/// of another, when one node is given to two edges, or when the two triangles of an edge give
/// it different nodes; then runs both load checks like build_linear_surface.
SurfaceMeshData build_p2_surface(const std::string& source, const std::string& numbering_note,
                                 const std::vector<Vec3>& nodes,
                                 const std::vector<std::array<std::size_t, 6>>& triangles,
                                 bool quadratic, const P2SurfaceNames& names);

}  // namespace vesicle
