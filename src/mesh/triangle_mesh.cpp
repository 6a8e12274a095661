#include "mesh/triangle_mesh.hpp"

#include <algorithm>
#include <map>

#include "common/error.hpp"

namespace vesicle {

TriangleMesh::TriangleMesh(Index n_vertices, std::vector<Triangle> triangles)
    : n_vertices_(n_vertices), triangles_(std::move(triangles)) {
  VESICLE_CHECK(n_vertices_ > 0, "mesh has no vertices");
  VESICLE_CHECK(!triangles_.empty(), "mesh has no triangles");
  // Edges numbered in order of first appearance, looked up among the edges of their smaller
  // vertex: buckets sized by the half-edges starting there (one allocation, no tree of edges).
  std::vector<Index> bucket_start(n_vertices_ + 1, 0);
  for (Index t = 0; t < n_triangles(); ++t) {
    const Triangle& tri = triangles_[t];
    for (int j = 0; j < 3; ++j) {
      VESICLE_CHECK(tri[j] >= 0 && tri[j] < n_vertices_,
                    "triangle " << t << " has vertex index " << tri[j] << " outside [0, "
                                << n_vertices_ << ")");
    }
    VESICLE_CHECK(tri[0] != tri[1] && tri[1] != tri[2] && tri[2] != tri[0],
                  "degenerate triangle " << t << ": repeated vertex (" << tri[0] << ", "
                                         << tri[1] << ", " << tri[2] << ")");
    for (int j = 0; j < 3; ++j) ++bucket_start[std::min(tri[j], tri[(j + 1) % 3]) + 1];
  }
  for (Index v = 0; v < n_vertices_; ++v) bucket_start[v + 1] += bucket_start[v];
  std::vector<Index> bucket_edges(bucket_start.back());
  std::vector<Index> bucket_size(n_vertices_, 0);
  edges_.reserve(triangles_.size() * 3 / 2 + 1);
  edge_triangles_.reserve(edges_.capacity());
  triangle_edges_.resize(triangles_.size());
  for (Index t = 0; t < n_triangles(); ++t) {
    const Triangle& tri = triangles_[t];
    for (int j = 0; j < 3; ++j) {
      const Index a = tri[j];
      const Index b = tri[(j + 1) % 3];
      const Edge key{std::min(a, b), std::max(a, b)};
      Index* bucket = bucket_edges.data() + bucket_start[key[0]];
      Index& size = bucket_size[key[0]];
      Index e = -1;
      for (Index k = 0; k < size && e < 0; ++k) {
        if (edges_[bucket[k]][1] == key[1]) e = bucket[k];
      }
      if (e < 0) {
        e = static_cast<Index>(edges_.size());
        bucket[size++] = e;
        edges_.push_back(key);
        edge_triangles_.emplace_back();
      }
      triangle_edges_[t][j] = e;
      edge_triangles_[e].push_back(t);
    }
  }
}

std::array<Index, 6> TriangleMesh::p2_nodes(Index t) const {
  const Triangle& tri = triangles_[t];
  const auto& te = triangle_edges_[t];
  return {tri[0], tri[1], tri[2], n_vertices_ + te[0], n_vertices_ + te[1], n_vertices_ + te[2]};
}

namespace {
// +1 if triangle t traverses edge (a, b) from a to b, -1 if from b to a.
int traversal(const TriangleMesh::Triangle& tri, Index a, Index b) {
  for (int j = 0; j < 3; ++j) {
    if (tri[j] == a && tri[(j + 1) % 3] == b) return +1;
    if (tri[j] == b && tri[(j + 1) % 3] == a) return -1;
  }
  return 0;
}
}  // namespace

void TriangleMesh::check_closed_surface(const std::string& source) const {
  const std::string where = source.empty() ? std::string("mesh") : source;
  // Duplicate triangles (same vertex set, any order).
  {
    std::map<Triangle, Index> seen;
    for (Index t = 0; t < n_triangles(); ++t) {
      Triangle key = triangles_[t];
      std::sort(key.begin(), key.end());
      auto [it, inserted] = seen.try_emplace(key, t);
      VESICLE_CHECK(inserted, where << ": duplicate triangle " << t << " (same vertices as triangle "
                                    << it->second << ")");
    }
  }
  for (Index e = 0; e < n_edges(); ++e) {
    const auto& tris = edge_triangles_[e];
    VESICLE_CHECK(tris.size() != 1, where << ": surface is not closed: edge (" << edges_[e][0]
                                          << ", " << edges_[e][1]
                                          << ") belongs to only triangle " << tris[0]);
    VESICLE_CHECK(tris.size() == 2, where << ": non-manifold edge (" << edges_[e][0] << ", "
                                          << edges_[e][1] << ") shared by " << tris.size()
                                          << " triangles (first " << tris[0] << ")");
    const int s0 = traversal(triangles_[tris[0]], edges_[e][0], edges_[e][1]);
    const int s1 = traversal(triangles_[tris[1]], edges_[e][0], edges_[e][1]);
    VESICLE_CHECK(s0 == -s1, where << ": inconsistent orientation: triangles " << tris[0]
                                   << " and " << tris[1] << " traverse their shared edge ("
                                   << edges_[e][0] << ", " << edges_[e][1]
                                   << ") in the same direction");
  }
  // Isolated vertices and non-manifold vertices (fan of triangles around v is not one disc).
  std::vector<std::vector<Index>> vertex_triangles(n_vertices_);
  for (Index t = 0; t < n_triangles(); ++t) {
    for (Index v : triangles_[t]) vertex_triangles[v].push_back(t);
  }
  for (Index v = 0; v < n_vertices_; ++v) {
    const auto& fan = vertex_triangles[v];
    VESICLE_CHECK(!fan.empty(), where << ": isolated vertex " << v << " (in no triangle)");
    // Walk around v across edges; on a manifold the walk visits the whole fan.
    std::size_t visited = 0;
    Index t = fan[0];
    const Index start = t;
    do {
      ++visited;
      const Triangle& tri = triangles_[t];
      int j = 0;
      while (tri[j] != v) ++j;
      // The edge from v to its successor; step to the other triangle of that edge.
      const Index e = triangle_edges_[t][j];
      const auto& pair = edge_triangles_[e];
      t = pair[0] == t ? pair[1] : pair[0];
    } while (t != start && visited <= fan.size());
    VESICLE_CHECK(visited == fan.size(), where << ": non-manifold vertex " << v << ": its "
                                               << fan.size()
                                               << " triangles do not form a single fan");
  }
}

}  // namespace vesicle
