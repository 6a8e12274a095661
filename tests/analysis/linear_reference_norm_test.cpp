#include "analysis/linear_reference_norm.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "mesh/icosphere.hpp"

namespace vesicle {
namespace {

// The icosahedron inscribed in the unit sphere: 20 equilateral triangles of edge
// a = 4 / sqrt(10 + 2 sqrt 5); neighbouring vertices have y_i . y_j = 1 / sqrt 5.
const Real edge = 4 / std::sqrt(10 + 2 * std::sqrt(5.0));
const Real triangle_area = std::sqrt(3.0) / 4 * edge * edge;

TEST(LinearReferenceNorm, IcosahedronClosedForms) {
  const SurfaceMeshData ico = make_icosphere(0);
  const LinearReferenceNorm norm(ico.mesh, ico.nodes);
  EXPECT_NEAR(norm.area(), 20 * triangle_area, 1e-14);
  const Index n = ico.mesh.n_p2_nodes();
  // ||1|| = sqrt(area).
  EXPECT_NEAR(norm.l2_norm(VecX::Ones(n), 1), std::sqrt(20 * triangle_area), 1e-14);
  // The position y on the flat triangles (a linear field as P2: flat edge midpoints):
  // int_T |y|^2 = |T| (sum |y_i|^2 + sum_{i<j} y_i . y_j) / 6 = |T| (3 + 3 / sqrt 5) / 6.
  Points y = ico.nodes;
  for (Index e = 0; e < ico.mesh.n_edges(); ++e) {
    const auto& ed = ico.mesh.edge(e);
    y.row(ico.mesh.n_vertices() + e) = (ico.nodes.row(ed[0]) + ico.nodes.row(ed[1])) / 2;
  }
  VecX blocked(3 * n);
  for (int c = 0; c < 3; ++c) blocked.segment(c * n, n) = y.col(c);
  const Real expected = 20 * triangle_area * (3 + 3 / std::sqrt(5.0)) / 6;
  EXPECT_NEAR(norm.l2_norm(blocked, 3), std::sqrt(expected), 1e-14);
}

}  // namespace
}  // namespace vesicle
