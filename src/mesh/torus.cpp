#include "mesh/torus.hpp"

#include <cmath>
#include <numbers>

#include "common/error.hpp"

namespace vesicle {

SurfaceMeshData make_torus(Real R, Real r, int n_major, int n_minor) {
  VESICLE_CHECK(std::isfinite(r) && r > 0.0,
                "torus minor radius r must be finite and > 0, got " << r);
  VESICLE_CHECK(std::isfinite(R) && R > r,
                "torus major radius R must be finite and > minor radius r = "
                    << r << " (else the surface self-intersects), got " << R);
  VESICLE_CHECK(n_major >= 3, "torus needs n_major >= 3 cells around the z axis, got " << n_major);
  VESICLE_CHECK(n_minor >= 3, "torus needs n_minor >= 3 cells around the tube, got " << n_minor);
  // P2 nodes: V + E = 4 n_major n_minor must fit the 32-bit Index.
  VESICLE_CHECK(4LL * n_major * n_minor < (1LL << 31),
                "torus grid " << n_major << " x " << n_minor
                              << " is too large: its P2 nodes would overflow the 32-bit Index");

  const Real d_theta = 2.0 * std::numbers::pi / n_major;
  const Real d_phi = 2.0 * std::numbers::pi / n_minor;
  auto position = [&](Real theta, Real phi) {
    const Real rho = R + r * std::cos(phi);
    return Vec3(rho * std::cos(theta), rho * std::sin(theta), r * std::sin(phi));
  };
  auto vertex = [&](int i, int j) {
    return static_cast<Index>((i % n_major) * n_minor + (j % n_minor));
  };

  // Cell (i, j) has corners (i, j), (i+1, j), (i+1, j+1), (i, j+1) counter-clockwise in the
  // (theta, phi) plane; split along the diagonal (i, j)-(i+1, j+1).
  std::vector<TriangleMesh::Triangle> triangles;
  // Unwrapped parameter (grid) coordinates of each triangle's local vertices, to place edge
  // nodes at parametric midpoints across the periodic seam.
  std::vector<std::array<std::array<int, 2>, 3>> grid;
  triangles.reserve(2 * n_major * n_minor);
  grid.reserve(2 * n_major * n_minor);
  for (int i = 0; i < n_major; ++i) {
    for (int j = 0; j < n_minor; ++j) {
      triangles.push_back({vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1)});
      grid.push_back({{{i, j}, {i + 1, j}, {i + 1, j + 1}}});
      triangles.push_back({vertex(i, j), vertex(i + 1, j + 1), vertex(i, j + 1)});
      grid.push_back({{{i, j}, {i + 1, j + 1}, {i, j + 1}}});
    }
  }

  SurfaceMeshData data{TriangleMesh(n_major * n_minor, std::move(triangles)), Points()};
  const TriangleMesh& mesh = data.mesh;
  data.nodes.resize(mesh.n_p2_nodes(), 3);
  for (int i = 0; i < n_major; ++i) {
    for (int j = 0; j < n_minor; ++j)
      data.nodes.row(vertex(i, j)) = position(i * d_theta, j * d_phi);
  }
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const auto& p = grid[t][k];
      const auto& q = grid[t][(k + 1) % 3];
      // Midpoint in half-cell units, reduced modulo the period so that both triangles of an
      // edge compute bit-identical positions.
      const int half_theta = (p[0] + q[0]) % (2 * n_major);
      const int half_phi = (p[1] + q[1]) % (2 * n_minor);
      data.nodes.row(mesh.n_vertices() + mesh.triangle_edge(t, k)) =
          position(0.5 * half_theta * d_theta, 0.5 * half_phi * d_phi);
    }
  }
  return data;
}

}  // namespace vesicle
