#include "mesh/mesh_quality.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "common/error.hpp"

namespace vesicle {

namespace {

Vec3 vertex_position(const Points& nodes, Index v) { return nodes.row(v).transpose(); }

}  // namespace

Real angle_degrees(const Vec3& u, const Vec3& w) {
  return std::atan2(u.cross(w).norm(), u.dot(w)) * 180.0 / std::numbers::pi;
}

Real min_angle_degrees(const Vec3& a, const Vec3& b, const Vec3& c) {
  return std::min({angle_degrees(b - a, c - a), angle_degrees(c - b, a - b),
                   angle_degrees(a - c, b - c)});
}

MeshQuality mesh_quality(const TriangleMesh& mesh, const Points& nodes) {
  VESICLE_CHECK(nodes.rows() >= mesh.n_vertices(),
                "mesh_quality: " << nodes.rows() << " node positions for " << mesh.n_vertices()
                                 << " vertices");
  MeshQuality q;
  q.n_triangles = mesh.n_triangles();
  q.n_vertices = mesh.n_vertices();
  q.n_edges = mesh.n_edges();
  q.euler_characteristic = mesh.euler_characteristic();
  q.min_angle_degrees = std::numeric_limits<Real>::infinity();
  q.max_angle_degrees = -std::numeric_limits<Real>::infinity();
  q.min_edge_length = std::numeric_limits<Real>::infinity();
  q.max_edge_length = 0.0;
  for (const auto& e : mesh.edges()) {
    const Real length = (vertex_position(nodes, e[1]) - vertex_position(nodes, e[0])).norm();
    q.min_edge_length = std::min(q.min_edge_length, length);
    q.max_edge_length = std::max(q.max_edge_length, length);
  }
  for (const auto& tri : mesh.triangles()) {
    const Vec3 x0 = vertex_position(nodes, tri[0]);
    const Vec3 x1 = vertex_position(nodes, tri[1]);
    const Vec3 x2 = vertex_position(nodes, tri[2]);
    for (const Real angle :
         {angle_degrees(x1 - x0, x2 - x0), angle_degrees(x2 - x1, x0 - x1),
          angle_degrees(x0 - x2, x1 - x2)}) {
      q.min_angle_degrees = std::min(q.min_angle_degrees, angle);
      q.max_angle_degrees = std::max(q.max_angle_degrees, angle);
    }
    q.area += 0.5 * (x1 - x0).cross(x2 - x0).norm();
    q.volume += x0.dot(x1.cross(x2)) / 6.0;
  }
  return q;
}

void check_surface_geometry(const TriangleMesh& mesh, const Points& nodes,
                            const std::string& source) {
  const std::string where = source.empty() ? std::string("mesh") : source;
  VESICLE_CHECK(nodes.rows() == mesh.n_p2_nodes() && nodes.cols() == 3,
                where << ": expected " << mesh.n_p2_nodes() << " P2 node positions ("
                      << mesh.n_vertices() << " vertices + " << mesh.n_edges()
                      << " edge nodes), got " << nodes.rows());
  for (Index i = 0; i < nodes.rows(); ++i) {
    if (nodes.row(i).allFinite()) continue;
    std::ostringstream node;
    if (i < mesh.n_vertices()) {
      node << "vertex " << i;
    } else {
      const auto& e = mesh.edge(i - mesh.n_vertices());
      node << "edge node " << i << " (of edge (" << e[0] << ", " << e[1] << "))";
    }
    VESICLE_THROW(where << ": " << node.str() << " has a non-finite coordinate (" << nodes(i, 0)
                        << ", " << nodes(i, 1) << ", " << nodes(i, 2) << ")");
  }
  Real area = 0.0;
  Real volume = 0.0;
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const auto& tri = mesh.triangle(t);
    const Vec3 x0 = vertex_position(nodes, tri[0]);
    const Vec3 x1 = vertex_position(nodes, tri[1]);
    const Vec3 x2 = vertex_position(nodes, tri[2]);
    const Real longest =
        std::max({(x1 - x0).squaredNorm(), (x2 - x1).squaredNorm(), (x0 - x2).squaredNorm()});
    const Real triangle_area = 0.5 * (x1 - x0).cross(x2 - x0).norm();
    VESICLE_CHECK(triangle_area > 1e-12 * longest,
                  where << ": degenerate triangle " << t << " (vertices " << tri[0] << ", "
                        << tri[1] << ", " << tri[2] << ") has (near) zero area " << triangle_area
                        << " for its longest edge " << std::sqrt(longest)
                        << " (collinear or coincident vertices)");
    area += triangle_area;
    volume += x0.dot(x1.cross(x2)) / 6.0;
  }
  VESICLE_CHECK(volume >= 0.0, where << ": enclosed volume " << volume
                                     << " is negative: normals point inward; reverse the vertex "
                                        "order of every triangle");
  VESICLE_CHECK(volume > 1e-12 * std::pow(area, 1.5),
                where << ": surface of area " << area << " encloses no volume (" << volume << ")");
}

}  // namespace vesicle
