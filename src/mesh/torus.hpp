#pragma once
#include "mesh/triangle_mesh.hpp"

namespace vesicle {

/// Torus of revolution about the z axis, genus 1 (Euler characteristic 0), parametrized by
///   X(theta, phi) = ((R + r cos phi) cos theta, (R + r cos phi) sin theta, r sin phi),
/// theta in [0, 2 pi) the major (around z) angle, phi in [0, 2 pi) the minor (around the tube)
/// angle. Implicit form: (sqrt(x^2 + y^2) - R)^2 + z^2 = r^2.
///
/// The (theta, phi) grid of n_major x n_minor cells is periodic in both directions; each cell
/// (i, j) is split along its diagonal into two triangles. Vertex (i, j) = X(2 pi i / n_major,
/// 2 pi j / n_minor) has index i * n_minor + j. Every edge node is X at the parametric midpoint
/// of its edge (including diagonals), so every P2 node lies on the exact torus. The vertex order
/// follows (d_theta X) x (d_phi X), which points outward (away from the tube's core circle).
/// Counts: V = n_major * n_minor, E = 3 V, F = 2 V.
/// Throws vesicle::Error unless 0 < r < R (finite; r < R keeps the surface embedded),
/// n_major >= 3 and n_minor >= 3 (and 4 n_major n_minor < 2^31, the Index range).
SurfaceMeshData make_torus(Real R, Real r, int n_major, int n_minor);

}  // namespace vesicle
