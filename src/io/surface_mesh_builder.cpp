#include "io/surface_mesh_builder.hpp"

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

}  // namespace vesicle
