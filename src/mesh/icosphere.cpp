#include "mesh/icosphere.hpp"

#include <cmath>
#include <algorithm>
#include <array>

#include "common/error.hpp"

namespace vesicle {

SurfaceMeshData make_icosphere(int level, Real radius) {
  VESICLE_CHECK(level >= 0, "icosphere level must be >= 0, got " << level);
  // Level 13 has 20 * 4^13 > 2^31 triangles: its counts would overflow the 32-bit Index.
  VESICLE_CHECK(level <= 12, "icosphere level must be <= 12 (beyond, the 20 * 4^L triangles "
                             "overflow the 32-bit Index), got " << level);
  VESICLE_CHECK(radius > 0.0, "icosphere radius must be > 0, got " << radius);
  const Real phi = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> vertices = {{-1, phi, 0}, {1, phi, 0},  {-1, -phi, 0}, {1, -phi, 0},
                                {0, -1, phi}, {0, 1, phi},  {0, -1, -phi}, {0, 1, -phi},
                                {phi, 0, -1}, {phi, 0, 1},  {-phi, 0, -1}, {-phi, 0, 1}};
  for (Vec3& v : vertices) v.normalize();
  std::vector<TriangleMesh::Triangle> triangles = {
      {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  // 10 * 4^L + 2 vertices at level L.
  vertices.reserve(10 * (std::size_t{1} << (2 * level)) + 2);
  for (int l = 0; l < level; ++l) {
    // Midpoint of each edge, found among the edges of its smaller vertex: every icosphere
    // vertex has 5 or 6 neighbours, so six slots per vertex hold them (no map of edges).
    struct Slot {
      Index other = -1, midpoint = -1;
    };
    std::vector<std::array<Slot, 6>> slots(vertices.size());
    auto mid = [&](Index a, Index b) {
      for (Slot& s : slots[std::min(a, b)]) {
        if (s.other == std::max(a, b)) return s.midpoint;
        if (s.other < 0) {
          vertices.push_back((vertices[a] + vertices[b]).normalized());
          s = {std::max(a, b), static_cast<Index>(vertices.size()) - 1};
          return s.midpoint;
        }
      }
      VESICLE_THROW("icosphere: vertex " << std::min(a, b) << " has more than 6 neighbours");
    };
    std::vector<TriangleMesh::Triangle> refined;
    refined.reserve(4 * triangles.size());
    for (const auto& t : triangles) {
      const Index a = mid(t[0], t[1]);
      const Index b = mid(t[1], t[2]);
      const Index c = mid(t[2], t[0]);
      refined.push_back({t[0], a, c});
      refined.push_back({t[1], b, a});
      refined.push_back({t[2], c, b});
      refined.push_back({a, b, c});
    }
    triangles = std::move(refined);
  }
  SurfaceMeshData data{TriangleMesh(static_cast<Index>(vertices.size()), std::move(triangles)),
                       Points()};
  const TriangleMesh& mesh = data.mesh;
  data.nodes.resize(mesh.n_p2_nodes(), 3);
  for (Index v = 0; v < mesh.n_vertices(); ++v) data.nodes.row(v) = radius * vertices[v];
  for (Index e = 0; e < mesh.n_edges(); ++e) {
    const auto& ed = mesh.edge(e);
    data.nodes.row(mesh.n_vertices() + e) =
        radius * (vertices[ed[0]] + vertices[ed[1]]).normalized();
  }
  return data;
}

}  // namespace vesicle
