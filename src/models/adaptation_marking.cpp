#include "models/adaptation_marking.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/error.hpp"
#include "mesh/edge_swap.hpp"

namespace vesicle {

std::vector<bool> interface_band(const TriangleMesh& mesh, const VecX& phi, Real delta,
                                 int buffer_layers) {
  VESICLE_CHECK(phi.size() == mesh.n_p2_nodes(),
                "interface_band: phi has " << phi.size() << " values, expected one per P2 node ("
                                           << mesh.n_p2_nodes() << ")");
  std::vector<bool> band(mesh.n_triangles(), false);
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    for (Index i : mesh.p2_nodes(t)) band[t] = band[t] || std::abs(phi[i]) < 1.0 - delta;
  }
  for (int layer = 0; layer < buffer_layers; ++layer) {
    std::vector<bool> touched(mesh.n_vertices(), false);
    for (Index t = 0; t < mesh.n_triangles(); ++t) {
      if (band[t]) {
        for (Index v : mesh.triangle(t)) touched[v] = true;
      }
    }
    for (Index t = 0; t < mesh.n_triangles(); ++t) {
      for (Index v : mesh.triangle(t)) band[t] = band[t] || touched[v];
    }
  }
  return band;
}

std::vector<Real> element_sizes(const TriangleMesh& mesh, const Points& nodes) {
  std::vector<Real> h(mesh.n_triangles(), 0.0);
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const auto& v = mesh.triangle(t);
    for (int j = 0; j < 3; ++j) {
      h[t] = std::max(h[t], (nodes.row(v[(j + 1) % 3]) - nodes.row(v[j])).norm());
    }
  }
  return h;
}

AdaptationMarks mark_adaptation(const DiscreteSurface& surface, const VecX& phi,
                                const std::vector<int>& generation,
                                const MarkingParameters& par) {
  const TriangleMesh& mesh = surface.mesh();
  VESICLE_CHECK(par.delta > 0 && par.delta < 1,
                "adaptation marking: delta must lie in (0, 1), got " << par.delta);
  VESICLE_CHECK(par.buffer_layers >= 0,
                "adaptation marking: buffer_layers must be >= 0, got " << par.buffer_layers);
  VESICLE_CHECK(par.interface_h > 0,
                "adaptation marking: interface_h must be positive, got " << par.interface_h);
  VESICLE_CHECK(par.curvature_bound > 0, "adaptation marking: curvature_bound must be positive, got "
                                             << par.curvature_bound);
  VESICLE_CHECK(par.max_generation > par.base_generation,
                "adaptation marking: max_generation (" << par.max_generation
                                                        << ") must exceed base_generation ("
                                                        << par.base_generation << ")");
  VESICLE_CHECK(static_cast<Index>(generation.size()) == mesh.n_triangles(),
                "adaptation marking: " << generation.size() << " generations for "
                                       << mesh.n_triangles() << " triangles");
  const SurfaceGeometry& geometry = surface.geometry();
  const std::vector<bool> band = interface_band(mesh, phi, par.delta, par.buffer_layers);
  const std::vector<Real> h = element_sizes(mesh, geometry.nodes());

  AdaptationMarks marks;
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    // The P2 map's B, not the model terms' B_h: a bisection keeps the P2 surface and its B, so
    // refining lowers h_T |B|_T, while the projected normal's B_h resolves the kinks of the
    // normal at the old edges as curvature and grows on finer elements (docs/model.md
    // "Mesh modification and adaptation").
    Real curvature = 0.0;
    for (Index q = 0; q < geometry.n_quadrature_points(); ++q) {
      curvature = std::max(curvature, geometry.at(t, q).B.norm());
    }
    const bool coarse =
        (band[t] && h[t] > par.interface_h) || h[t] * curvature > par.curvature_bound;
    if (coarse && generation[t] < par.max_generation) {
      marks.refine.push_back(t);
    } else if (!band[t] && generation[t] > par.base_generation &&
               2.0 * h[t] * curvature <= par.curvature_bound) {
      // A parent's longest edge is at most twice its child's: coarsening must not undo what the
      // curvature rule would refine again at the next marking.
      marks.coarsen.push_back(t);
    }
  }

  const std::vector<SwapQuality> quality = edge_swap_qualities(mesh, geometry.nodes());
  std::vector<Index> candidates;
  for (Index e = 0; e < mesh.n_edges(); ++e) {
    const SwapQuality& s = quality[e];
    if (s.swappable && s.min_angle_before < par.min_angle_degrees &&
        s.min_angle_after > s.min_angle_before && s.bend_degrees <= par.max_swap_bend_degrees) {
      candidates.push_back(e);
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(), [&](Index a, Index b) {
    return quality[a].min_angle_before < quality[b].min_angle_before;
  });
  std::vector<bool> used(mesh.n_triangles(), false);
  for (Index e : candidates) {
    const auto& pair = mesh.edge_triangles(e);
    if (!used[pair[0]] && !used[pair[1]]) {
      used[pair[0]] = used[pair[1]] = true;
      marks.swap.push_back(e);
    }
  }
  return marks;
}

}  // namespace vesicle
