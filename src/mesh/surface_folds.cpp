#include "mesh/surface_folds.hpp"

#include <vector>

namespace vesicle {

std::optional<SurfaceFold> find_fold(const TriangleMesh& mesh, const Points& nodes) {
  std::vector<Vec3> normal(mesh.n_triangles());
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const auto& v = mesh.triangle(t);
    const Vec3 a = nodes.row(v[0]).transpose();
    const Vec3 b = nodes.row(v[1]).transpose();
    const Vec3 c = nodes.row(v[2]).transpose();
    normal[t] = (b - a).cross(c - a).normalized();
  }
  std::optional<SurfaceFold> worst;
  for (Index e = 0; e < mesh.n_edges(); ++e) {
    const std::vector<Index>& ts = mesh.edge_triangles(e);
    const Real cosine = normal[ts[0]].dot(normal[ts[1]]);
    if (cosine < 0 && (!worst || cosine < worst->normal_cosine)) {
      worst = SurfaceFold{e, {ts[0], ts[1]}, cosine};
    }
  }
  return worst;
}

}  // namespace vesicle
