#include "io/surface_mesh_builder.hpp"

#include <unordered_map>

#include "common/error.hpp"
#include "mesh/mesh_quality.hpp"

namespace vesicle {

TriangleMesh build_closed_surface_mesh(const std::string& source, const std::string& numbering_note,
                                       Index n_vertices,
                                       std::vector<TriangleMesh::Triangle> triangles) {
  try {
    TriangleMesh mesh(n_vertices, std::move(triangles));
    mesh.check_closed_surface(source);
    return mesh;
  } catch (const Error& e) {
    const std::string message = e.what();
    // The constructor's messages do not carry the source yet.
    const bool has_source = message.rfind(source + ":", 0) == 0;
    throw Error((has_source ? "" : source + ": ") + message + numbering_note);
  }
}

void check_surface_geometry_noted(const TriangleMesh& mesh, const Points& nodes,
                                  const std::string& source, const std::string& numbering_note) {
  try {
    check_surface_geometry(mesh, nodes, source);
  } catch (const Error& e) {
    throw Error(std::string(e.what()) + numbering_note);
  }
}

SurfaceMeshData build_linear_surface(const std::string& source, const std::string& numbering_note,
                                     const std::vector<Vec3>& vertices,
                                     std::vector<TriangleMesh::Triangle> triangles) {
  SurfaceMeshData data{
      build_closed_surface_mesh(source, numbering_note, static_cast<Index>(vertices.size()),
                                std::move(triangles)),
      Points()};
  const TriangleMesh& mesh = data.mesh;
  data.nodes.resize(mesh.n_p2_nodes(), 3);
  for (Index v = 0; v < mesh.n_vertices(); ++v) data.nodes.row(v) = vertices[v].transpose();
  for (Index e = 0; e < mesh.n_edges(); ++e) {
    const auto& edge = mesh.edge(e);
    data.nodes.row(mesh.n_vertices() + e) =
        0.5 * (vertices[edge[0]] + vertices[edge[1]]).transpose();
  }
  check_surface_geometry_noted(mesh, data.nodes, source, numbering_note);
  return data;
}

SurfaceMeshData build_p2_surface(const std::string& source, const std::string& numbering_note,
                                 const std::vector<Vec3>& nodes,
                                 const std::vector<std::array<std::size_t, 6>>& triangles,
                                 bool quadratic, const P2SurfaceNames& names) {
  const int per_triangle = quadratic ? 6 : 3;
  // Roles: 0 unused, 1 corner, 2 edge node; and the first triangle that gave each.
  std::vector<int> role(nodes.size(), 0);
  std::vector<std::size_t> role_triangle(nodes.size(), 0);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < per_triangle; ++k) {
      const std::size_t row = triangles[t][k];
      const int wanted = k < 3 ? 1 : 2;
      int& r = role[row];
      if (r != 0 && r != wanted) {
        VESICLE_THROW(names.location(t)
                      << ": node " << names.node(row) << " is "
                      << (k < 3 ? "a corner" : "an edge node") << " of " << names.triangle(t)
                      << " but " << (k < 3 ? "an edge node" : "a corner") << " of "
                      << names.other_triangle(role_triangle[row]));
      }
      if (r == 0) role_triangle[row] = t;
      r = wanted;
    }
  }
  std::vector<Index> vertex_of(nodes.size(), -1);
  Index n_vertices = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (role[i] == 1) vertex_of[i] = n_vertices++;
  }
  std::vector<TriangleMesh::Triangle> mesh_triangles(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) mesh_triangles[t][k] = vertex_of[triangles[t][k]];
  }
  SurfaceMeshData data{
      build_closed_surface_mesh(source, numbering_note, n_vertices, std::move(mesh_triangles)),
      Points()};
  const TriangleMesh& mesh = data.mesh;
  data.nodes.resize(mesh.n_p2_nodes(), 3);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (vertex_of[i] >= 0) data.nodes.row(vertex_of[i]) = nodes[i].transpose();
  }
  if (!quadratic) {
    for (Index e = 0; e < mesh.n_edges(); ++e) {
      const auto& edge = mesh.edge(e);
      data.nodes.row(n_vertices + e) = 0.5 * (data.nodes.row(edge[0]) + data.nodes.row(edge[1]));
    }
  } else {
    // Each edge gets the edge node named by its first triangle; the second must agree, and
    // no node may serve two edges.
    constexpr std::size_t unset = static_cast<std::size_t>(-1);
    std::vector<std::size_t> edge_row(mesh.n_edges(), unset);
    std::vector<std::size_t> edge_first(mesh.n_edges(), 0);
    std::unordered_map<std::size_t, Index> row_edge;
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      const auto& tri = triangles[t];
      for (int j = 0; j < 3; ++j) {
        const Index e = mesh.triangle_edge(static_cast<Index>(t), j);
        const std::size_t row = tri[3 + j];
        if (edge_row[e] == unset) {
          const auto [it, inserted] = row_edge.try_emplace(row, e);
          VESICLE_CHECK(inserted,
                        names.location(t)
                            << ": node " << names.node(row) << " is the edge node of edge ("
                            << names.node(tri[j]) << ", " << names.node(tri[(j + 1) % 3])
                            << ") of " << names.triangle(t)
                            << " and of another edge; expected one edge node per edge");
          edge_row[e] = row;
          edge_first[e] = t;
          data.nodes.row(n_vertices + e) = nodes[row].transpose();
        } else if (edge_row[e] != row) {
          VESICLE_THROW(names.location(t)
                        << ": inconsistent edge nodes: " << names.triangle(t) << " gives edge ("
                        << names.node(tri[j]) << ", " << names.node(tri[(j + 1) % 3])
                        << ") the edge node " << names.node(row) << " but "
                        << names.other_triangle(edge_first[e]) << " gives it node "
                        << names.node(edge_row[e]) << "; expected shared edge nodes");
        }
      }
    }
  }
  check_surface_geometry_noted(mesh, data.nodes, source, numbering_note);
  return data;
}

}  // namespace vesicle
