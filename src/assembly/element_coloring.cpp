#include "assembly/element_coloring.hpp"

#include <algorithm>

namespace vesicle {

ElementColoring::ElementColoring(const TriangleMesh& mesh) {
  // Triangles around each vertex (CSR: one allocation instead of one per vertex).
  std::vector<Index> offsets(mesh.n_vertices() + 1, 0);
  for (const auto& tri : mesh.triangles()) {
    for (Index v : tri) ++offsets[v + 1];
  }
  for (Index v = 0; v < mesh.n_vertices(); ++v) offsets[v + 1] += offsets[v];
  std::vector<Index> vertex_triangles(offsets.back());
  std::vector<Index> next(offsets.begin(), offsets.end() - 1);
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    for (Index v : mesh.triangle(t)) vertex_triangles[next[v]++] = t;
  }
  std::vector<Index> color_of(mesh.n_triangles(), -1);
  std::vector<char> used;
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    used.assign(used.size(), 0);
    for (Index v : mesh.triangle(t)) {
      for (Index k = offsets[v]; k < offsets[v + 1]; ++k) {
        const Index s = vertex_triangles[k];
        if (color_of[s] >= 0) {
          if (static_cast<std::size_t>(color_of[s]) >= used.size()) used.resize(color_of[s] + 1, 0);
          used[color_of[s]] = 1;
        }
      }
    }
    Index c = 0;
    while (static_cast<std::size_t>(c) < used.size() && used[c]) ++c;
    color_of[t] = c;
    if (static_cast<std::size_t>(c) >= colors_.size()) colors_.resize(c + 1);
    colors_[c].push_back(t);
  }
}

}  // namespace vesicle
