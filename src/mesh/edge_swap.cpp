#include "mesh/edge_swap.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "common/error.hpp"
#include "mesh/edge_lookup.hpp"
#include "mesh/mesh_quality.hpp"

namespace vesicle {

namespace {

using Triangle = TriangleMesh::Triangle;

// The pair of triangles on an edge: t1 traverses it from p to q, t2 from q to p; c and d are their
// third vertices. Swapped, they become (p, d, c) and (d, q, c).
struct Quadrilateral {
  Index t1, t2, p, q, c, d;
};

Quadrilateral quadrilateral(const TriangleMesh& mesh, Index edge) {
  VESICLE_CHECK(edge >= 0 && edge < mesh.n_edges(),
                "edge swap: edge " << edge << " outside [0, " << mesh.n_edges() << ")");
  const auto& tris = mesh.edge_triangles(edge);
  VESICLE_CHECK(tris.size() == 2, "edge swap: edge " << edge << " is not shared by two triangles");
  Quadrilateral quad{tris[0], tris[1], -1, -1, -1, -1};
  for (int j = 0; j < 3; ++j) {
    if (mesh.triangle_edge(quad.t1, j) == edge) {
      const Triangle& tri = mesh.triangle(quad.t1);
      quad.p = tri[j];
      quad.q = tri[(j + 1) % 3];
      quad.c = tri[(j + 2) % 3];
    }
  }
  for (Index v : mesh.triangle(quad.t2)) {
    if (v != quad.p && v != quad.q) quad.d = v;
  }
  return quad;
}

// The unfolded quadrilateral: p at the origin, q on the positive first axis, c above, d below.
struct Unfolded {
  Real length;
  Vec2 c, d;
};

Unfolded unfold(const Quadrilateral& quad, const Points& vertices) {
  const Vec3 p = vertices.row(quad.p).transpose();
  const Vec3 axis = vertices.row(quad.q).transpose() - p;
  const Real length = axis.norm();
  const Vec3 u = axis / length;
  auto plane = [&](Index v, Real side) {
    const Vec3 x = vertices.row(v).transpose() - p;
    const Real along = x.dot(u);
    return Vec2(along, side * (x - along * u).norm());
  };
  return {length, plane(quad.c, 1.0), plane(quad.d, -1.0)};
}

// Convex with room to spare: the diagonal cd crosses pq strictly between p and q.
bool strictly_convex(const Unfolded& f) {
  if (!(f.c.y() > 0.0) || !(f.d.y() < 0.0)) return false;
  const Real s = f.c.y() / (f.c.y() - f.d.y());
  const Real crossing = f.c.x() + s * (f.d.x() - f.c.x());
  const Real margin = 1e-8 * f.length;
  return crossing > margin && crossing < f.length - margin;
}

// Barycentric coordinates of x in the plane triangle (a, b, c).
Vec3 barycentric(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& x) {
  Mat2 m;
  m.col(0) = b - a;
  m.col(1) = c - a;
  const Vec2 l = m.inverse() * (x - a);
  return {1.0 - l.x() - l.y(), l.x(), l.y()};
}

// Reference coordinates of the point with barycentric coordinates `l` of vertices (u0, u1, u2) in
// triangle `tri` (fe/lagrange.hpp: xi = weight of local vertex 1, eta = of local vertex 2).
Vec2 reference_point(const Triangle& tri, const std::array<Index, 3>& u, const Vec3& l) {
  Vec2 xi = Vec2::Zero();
  for (int k = 0; k < 3; ++k) {
    if (u[k] == tri[1]) xi.x() = l[k];
    if (u[k] == tri[2]) xi.y() = l[k];
  }
  return xi;
}

}  // namespace

std::vector<SwapQuality> edge_swap_qualities(const TriangleMesh& mesh, const Points& vertices) {
  VESICLE_CHECK(
      vertices.rows() >= mesh.n_vertices(),
      "edge swap: " << mesh.n_vertices() << " vertex positions needed, got " << vertices.rows());
  const EdgeLookup edges(mesh);
  auto x = [&](Index v) -> Vec3 { return vertices.row(v).transpose(); };
  std::vector<SwapQuality> qualities(mesh.n_edges());
  for (Index e = 0; e < mesh.n_edges(); ++e) {
    const Quadrilateral quad = quadrilateral(mesh, e);
    SwapQuality& quality = qualities[e];
    quality.min_angle_before = std::min(min_angle_degrees(x(quad.p), x(quad.q), x(quad.c)),
                                        min_angle_degrees(x(quad.q), x(quad.p), x(quad.d)));
    quality.min_angle_after = std::min(min_angle_degrees(x(quad.p), x(quad.d), x(quad.c)),
                                       min_angle_degrees(x(quad.d), x(quad.q), x(quad.c)));
    const Vec3 n1 = (x(quad.q) - x(quad.p)).cross(x(quad.c) - x(quad.p));
    const Vec3 n2 = (x(quad.p) - x(quad.q)).cross(x(quad.d) - x(quad.q));
    quality.bend_degrees = angle_degrees(n1, n2);
    quality.swappable = edges.find(quad.c, quad.d) < 0 && strictly_convex(unfold(quad, vertices));
  }
  return qualities;
}

MeshChange swap_edges(const TriangleMesh& mesh, const Points& vertices,
                      const std::vector<Index>& edges) {
  VESICLE_CHECK(
      vertices.rows() >= mesh.n_vertices(),
      "edge swap: " << mesh.n_vertices() << " vertex positions needed, got " << vertices.rows());
  const EdgeLookup old_edges(mesh);
  std::vector<Triangle> triangles = mesh.triangles();
  std::vector<bool> touched(mesh.n_triangles(), false);
  // The new edges' nodes, keyed by vertex pair until the new mesh numbers the edges.
  std::unordered_map<std::uint64_t, NodeOrigin> new_edge_nodes;
  for (Index edge : edges) {
    const Quadrilateral quad = quadrilateral(mesh, edge);
    VESICLE_CHECK(!touched[quad.t1] && !touched[quad.t2],
                  "edge swap: edge " << edge << " shares a triangle with another swapped edge");
    touched[quad.t1] = touched[quad.t2] = true;
    const Unfolded f = unfold(quad, vertices);
    VESICLE_CHECK(strictly_convex(f) && old_edges.find(quad.c, quad.d) < 0,
                  "edge swap: edge " << edge << " (" << quad.p << ", " << quad.q
                                     << ") cannot be swapped: its quadrilateral is not strictly "
                                        "convex or the other diagonal is an edge already");
    const Vec2 p(0.0, 0.0);
    const Vec2 q(f.length, 0.0);
    const Vec2 midpoint = 0.5 * (f.c + f.d);
    NodeOrigin node;
    if (midpoint.y() >= 0.0) {
      node.old_triangle = quad.t1;
      node.xi = reference_point(mesh.triangle(quad.t1), {quad.p, quad.q, quad.c},
                                barycentric(p, q, f.c, midpoint));
    } else {
      node.old_triangle = quad.t2;
      node.xi = reference_point(mesh.triangle(quad.t2), {quad.p, quad.q, quad.d},
                                barycentric(p, q, f.d, midpoint));
    }
    new_edge_nodes[edge_key(quad.c, quad.d)] = node;
    triangles[quad.t1] = {quad.p, quad.d, quad.c};
    triangles[quad.t2] = {quad.d, quad.q, quad.c};
  }
  MeshChange change{TriangleMesh(mesh.n_vertices(), std::move(triangles)), {}, {}};
  const TriangleMesh& swapped = change.mesh;
  change.nodes.resize(swapped.n_p2_nodes());
  for (Index v = 0; v < swapped.n_vertices(); ++v) change.nodes[v].old_node = v;
  for (Index e = 0; e < swapped.n_edges(); ++e) {
    const auto [a, b] = swapped.edge(e);
    const Index old_edge = old_edges.find(a, b);
    NodeOrigin& node = change.nodes[swapped.n_vertices() + e];
    if (old_edge >= 0) {
      node.old_node = mesh.n_vertices() + old_edge;
    } else {
      node = new_edge_nodes.at(edge_key(a, b));
    }
  }
  return change;
}

}  // namespace vesicle
