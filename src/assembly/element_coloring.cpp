#include "assembly/element_coloring.hpp"

#include <algorithm>

namespace vesicle {

ElementColoring::ElementColoring(const TriangleMesh& mesh) {
  std::vector<std::vector<Index>> vertex_triangles(mesh.n_vertices());
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    for (Index v : mesh.triangle(t)) vertex_triangles[v].push_back(t);
  }
  std::vector<Index> color_of(mesh.n_triangles(), -1);
  std::vector<char> used;
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    used.assign(used.size(), 0);
    for (Index v : mesh.triangle(t)) {
      for (Index s : vertex_triangles[v]) {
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
